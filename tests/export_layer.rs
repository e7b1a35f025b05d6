//! The export layer's architecture, checked on its source: the engine (`src/fmu`, with the C-ABI
//! scaffold `src/fmu/cabi.rs`) and the two C shells (`src/fmi2`, `src/fmi3`) name no exported
//! model, none of its types and none of its table's variables, not even in their unit tests; the
//! shells do not import each other; the engine's strings name no FMI function; and no file of
//! the layer or of the CLI is over 800 lines.

use shift_robot::fmu::FmuModel;
use shift_robot::fmus::rig_controller::RigControllerFmu;
use shift_robot::model::ShiftRobot;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The Rust files under `dir` (a file or a folder), recursively.
fn rust_files(dir: &str) -> Vec<String> {
    let path = std::path::Path::new(ROOT).join(dir);
    if path.is_file() {
        return vec![dir.to_string()];
    }
    let mut out = Vec::new();
    for e in std::fs::read_dir(&path).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        let rel = format!("{dir}/{name}");
        if std::path::Path::new(ROOT).join(&rel).is_dir() {
            out.extend(rust_files(&rel));
        } else if name.ends_with(".rs") {
            out.push(rel);
        }
    }
    out.sort();
    out
}

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{ROOT}/{path}")).unwrap()
}

/// The code of a source file without comments (tests included).
fn code(path: &str) -> String {
    read(path)
        .lines()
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

const LAYER: [&str; 3] = ["src/fmu", "src/fmi2", "src/fmi3"];

#[test]
fn the_layer_and_its_unit_tests_name_no_rig_model_and_no_rig_model_variable() {
    let mut forbidden: Vec<&str> = vec![
        "ShiftRobot",
        "RigController",
        "RigControllerFmu",
        "shift_robot",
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
    for dir in LAYER {
        for f in rust_files(dir) {
            // the generation tool's name is the crate's, not the model's
            let text = code(&f).replace("concat!(\"shift_robot \"", "");
            let w = words(&text);
            for name in &forbidden {
                assert!(!w.contains(*name), "{f} names `{name}`");
            }
        }
    }
    // the packager's functions are generic; only its registry and the rig's SSP name models
    let w = words(&code("fmu-build/src/lib.rs"));
    for name in [
        "ShiftRobot",
        "RigController",
        "RigControllerFmu",
        "BouncingBall",
    ] {
        assert!(!w.contains(name), "fmu-build/src/lib.rs names `{name}`");
    }
}

#[test]
fn the_fmi2_and_fmi3_shells_do_not_import_each_other() {
    for (dir, other) in [("src/fmi2", "fmi3"), ("src/fmi3", "fmi2")] {
        for f in rust_files(dir) {
            let text = code(&f);
            assert!(
                !text.contains(&format!("crate::{other}"))
                    && !text.contains(&format!("super::super::{other}")),
                "{f} imports the {other} shell"
            );
        }
    }
    for f in rust_files("src/fmu") {
        let text = code(&f);
        for shell in ["crate::fmi2", "crate::fmi3"] {
            assert!(
                !text.contains(shell),
                "{f} imports {shell}: the engine knows no shell"
            );
        }
    }
}

#[test]
fn no_string_of_the_engine_or_the_scaffold_names_an_fmi_function() {
    for f in rust_files("src/fmu") {
        let text = code(&f);
        // every string literal of the file
        for (k, lit) in text.split('"').enumerate().filter(|(k, _)| k % 2 == 1) {
            for prefix in ["fmi2", "fmi3"] {
                let names_function = lit
                    .match_indices(prefix)
                    .any(|(i, _)| lit[i + 4..].starts_with(|c: char| c.is_ascii_uppercase()));
                assert!(
                    !names_function,
                    "{f}: string {k} `{lit}` names an FMI function"
                );
            }
        }
    }
}

#[test]
fn no_file_of_the_layer_or_the_cli_is_over_800_lines() {
    for dir in LAYER.iter().chain(&["src/bin"]) {
        for f in rust_files(dir) {
            let n = read(&f).lines().count();
            assert!(n <= 800, "{f} has {n} lines");
        }
    }
}
