//! The FMI layer and the packager are model-independent: no name of an exported model, of its
//! types or of its table's variables appears in their code (tests excepted).

use shift_robot::fmu::FmuModel;
use shift_robot::fmus::rig_controller::RigControllerFmu;
use shift_robot::model::ShiftRobot;

/// The code of a source file without its test module and comments.
fn code(path: &str) -> String {
    let text = std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let text = text.split("#[cfg(test)]").next().unwrap();
    text.lines()
        .map(|l| l.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

fn words(s: &str) -> std::collections::HashSet<String> {
    s.split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-'))
        .filter(|w| !w.is_empty())
        .map(str::to_string)
        .collect()
}

#[test]
fn fmi_layer_and_packager_name_no_model_and_no_model_variable() {
    let files = [
        "src/fmu/mod.rs",
        "src/fmu/schema.rs",
        "src/fmu/records.rs",
        "src/fmu/xml.rs",
        "src/fmi3/mod.rs",
        "src/fmi3/xml.rs",
        "src/fmi3/ffi.rs",
        "src/fmi2/abi.rs",
        "src/fmi2/ffi.rs",
        "src/fmi2/fmu_state.rs",
        "src/fmi2/get_set.rs",
        "src/fmi2/instance.rs",
        "src/fmi2/machine.rs",
        "src/fmi2/me.rs",
        "src/fmi2/xml.rs",
        "src/fmi2/mod.rs",
    ];
    let mut forbidden: Vec<&str> = vec![
        "ShiftRobot",
        "RigController",
        "RigControllerFmu",
        "Config",
        "Detent",
        "detent",
    ];
    // every variable name longer than two characters (shorter ones such as `x` or `g` are too
    // common as plain identifiers to mean a model variable)
    for v in <ShiftRobot as FmuModel>::VARIABLES
        .iter()
        .map(|v| v.name)
        .chain(
            <RigControllerFmu as FmuModel>::VARIABLES
                .iter()
                .map(|v| v.name),
        )
    {
        if v.len() > 2 {
            forbidden.push(v);
        }
    }
    for f in files {
        let w = words(&code(f));
        for name in &forbidden {
            assert!(!w.contains(*name), "{f} names `{name}`");
        }
    }
    // the packager's functions are generic; only its list of the FMUs to build names models
    let w = words(&code("fmu-build/src/lib.rs"));
    for name in forbidden.iter().skip(4) {
        assert!(!w.contains(*name), "fmu-build/src/lib.rs names `{name}`");
    }
}
