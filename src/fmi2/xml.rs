//! `modelDescription.xml`, generated with quick-xml from the variable table. The GUID is a hash
//! of the interface (the XML with an empty GUID), so it changes exactly when the interface does.

use crate::model::variables::{states, Causality, VarType, Variable, VARIABLES};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

pub const MODEL_IDENTIFIER: &str = "ShiftRobot";
pub const MODEL_NAME: &str = "ShiftRobot";

/// Units in the XML: name, SI base-unit exponents (kg, m, s, rad), display units (name, factor).
struct UnitDef {
    name: &'static str,
    base: &'static [(&'static str, i32)],
    display: Option<(&'static str, f64)>,
}

const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "m",
        base: &[("m", 1)],
        display: Some(("mm", 1000.0)),
    },
    UnitDef {
        name: "rad",
        base: &[("rad", 1)],
        display: Some(("deg", 180.0 / std::f64::consts::PI)),
    },
    UnitDef {
        name: "rad/s",
        base: &[("s", -1), ("rad", 1)],
        display: Some(("deg/s", 180.0 / std::f64::consts::PI)),
    },
    UnitDef {
        name: "s",
        base: &[("s", 1)],
        display: None,
    },
    UnitDef {
        name: "kg",
        base: &[("kg", 1)],
        display: None,
    },
    UnitDef {
        name: "kg.m2",
        base: &[("kg", 1), ("m", 2)],
        display: None,
    },
    UnitDef {
        name: "m/s2",
        base: &[("m", 1), ("s", -2)],
        display: None,
    },
    UnitDef {
        name: "rad/s2",
        base: &[("s", -2), ("rad", 1)],
        display: None,
    },
    UnitDef {
        name: "W",
        base: &[("kg", 1), ("m", 2), ("s", -3)],
        display: None,
    },
    UnitDef {
        name: "N",
        base: &[("kg", 1), ("m", 1), ("s", -2)],
        display: None,
    },
    UnitDef {
        name: "N/m",
        base: &[("kg", 1), ("s", -2)],
        display: None,
    },
    UnitDef {
        name: "N.m",
        base: &[("kg", 1), ("m", 2), ("s", -2)],
        display: None,
    },
    UnitDef {
        name: "J",
        base: &[("kg", 1), ("m", 2), ("s", -2)],
        display: None,
    },
];

/// Log categories the FMU understands (`fmi2SetDebugLogging`).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Phase changes, impacts, sticking and resting"),
    ("logStatusWarning", "Calls that returned fmi2Warning"),
    ("logStatusError", "Calls that returned fmi2Error"),
    ("logStatusFatal", "Calls that returned fmi2Fatal"),
    ("logAll", "Everything"),
];

/// The default experiment: 0 to 2 s, 1 ms communication step.
pub const DEFAULT_STOP_TIME: f64 = 2.0;
pub const DEFAULT_STEP: f64 = 1e-3;
pub const DEFAULT_TOLERANCE: f64 = 1e-8;

fn type_tag(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// 1-based index of each variable in `<ModelVariables>`.
pub fn index_of(v: &Variable) -> usize {
    VARIABLES
        .iter()
        .position(|w| w.vr == v.vr && w.var_type() == v.var_type())
        .expect("variable in table")
        + 1
}

fn guid_from_hash(xml: &str) -> String {
    let h = Sha256::digest(xml.as_bytes());
    let hex: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The GUID of this build's interface.
pub fn guid() -> String {
    guid_from_hash(&render(""))
}

/// The complete model description.
pub fn model_description() -> String {
    render(&guid())
}

fn render(guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let ok = |r: std::io::Result<()>| r.expect("writing XML to memory cannot fail");
    ok(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));
    let mut root = BytesStart::new("fmiModelDescription");
    root.push_attribute(("fmiVersion", "2.0"));
    root.push_attribute(("modelName", MODEL_NAME));
    root.push_attribute(("guid", guid));
    root.push_attribute((
        "description",
        "Gear-shifter test robot with a passive joint and the gear shifter it tests (passive and active shifting, stick-slip friction, limit block)",
    ));
    root.push_attribute(("version", env!("CARGO_PKG_VERSION")));
    root.push_attribute((
        "generationTool",
        concat!("shift_robot ", env!("CARGO_PKG_VERSION")),
    ));
    root.push_attribute(("variableNamingConvention", "flat"));
    let nz = crate::model::EVENT_INDICATORS.to_string();
    root.push_attribute(("numberOfEventIndicators", nz.as_str()));
    ok(w.write_event(Event::Start(root)));

    let mut me = BytesStart::new("ModelExchange");
    for (k, v) in [
        ("modelIdentifier", MODEL_IDENTIFIER),
        ("needsExecutionTool", "false"),
        ("completedIntegratorStepNotNeeded", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ] {
        me.push_attribute((k, v));
    }
    ok(w.write_event(Event::Empty(me)));

    let mut cs = BytesStart::new("CoSimulation");
    for (k, v) in [
        ("modelIdentifier", MODEL_IDENTIFIER),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ] {
        cs.push_attribute((k, v));
    }
    ok(w.write_event(Event::Empty(cs)));

    ok(w.write_event(Event::Start(BytesStart::new("UnitDefinitions"))));
    for u in UNITS {
        let mut e = BytesStart::new("Unit");
        e.push_attribute(("name", u.name));
        ok(w.write_event(Event::Start(e)));
        let mut b = BytesStart::new("BaseUnit");
        for (k, n) in u.base {
            b.push_attribute((*k, n.to_string().as_str()));
        }
        ok(w.write_event(Event::Empty(b)));
        if let Some((name, factor)) = u.display {
            let mut d = BytesStart::new("DisplayUnit");
            d.push_attribute(("name", name));
            d.push_attribute((
                "factor",
                crate::model::variables::format_real(factor).as_str(),
            ));
            ok(w.write_event(Event::Empty(d)));
        }
        ok(w.write_event(Event::End(BytesEnd::new("Unit"))));
    }
    ok(w.write_event(Event::End(BytesEnd::new("UnitDefinitions"))));

    ok(w.write_event(Event::Start(BytesStart::new("LogCategories"))));
    for (name, desc) in LOG_CATEGORIES {
        let mut c = BytesStart::new("Category");
        c.push_attribute(("name", *name));
        c.push_attribute(("description", *desc));
        ok(w.write_event(Event::Empty(c)));
    }
    ok(w.write_event(Event::End(BytesEnd::new("LogCategories"))));

    let mut de = BytesStart::new("DefaultExperiment");
    de.push_attribute(("startTime", "0"));
    de.push_attribute((
        "stopTime",
        crate::model::variables::format_real(DEFAULT_STOP_TIME).as_str(),
    ));
    de.push_attribute((
        "tolerance",
        crate::model::variables::format_real(DEFAULT_TOLERANCE).as_str(),
    ));
    de.push_attribute((
        "stepSize",
        crate::model::variables::format_real(DEFAULT_STEP).as_str(),
    ));
    ok(w.write_event(Event::Empty(de)));

    ok(w.write_event(Event::Start(BytesStart::new("ModelVariables"))));
    for (i, v) in VARIABLES.iter().enumerate() {
        ok(
            w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                " index {} ",
                i + 1
            )))),
        );
        let mut sv = BytesStart::new("ScalarVariable");
        sv.push_attribute(("name", v.name));
        sv.push_attribute(("valueReference", v.vr.to_string().as_str()));
        sv.push_attribute(("description", v.description));
        sv.push_attribute(("causality", v.causality.as_str()));
        sv.push_attribute(("variability", v.variability.as_str()));
        match v.causality {
            Causality::Parameter => sv.push_attribute(("initial", "exact")),
            Causality::Output | Causality::Local => sv.push_attribute(("initial", "calculated")),
            Causality::Input => {}
        }
        ok(w.write_event(Event::Start(sv)));
        let mut t = BytesStart::new(type_tag(v.var_type()));
        if let Some(state) = v.derivative_of {
            let st = VARIABLES
                .iter()
                .find(|x| x.name == state)
                .expect("state in table");
            t.push_attribute(("derivative", index_of(st).to_string().as_str()));
        }
        if let Some(s) = v.start_text() {
            t.push_attribute(("start", s.as_str()));
        }
        if let Some(u) = v.unit {
            t.push_attribute(("unit", u));
        }
        if let Some(d) = v.display_unit {
            t.push_attribute(("displayUnit", d));
        }
        ok(w.write_event(Event::Empty(t)));
        ok(w.write_event(Event::End(BytesEnd::new("ScalarVariable"))));
    }
    ok(w.write_event(Event::End(BytesEnd::new("ModelVariables"))));

    ok(w.write_event(Event::Start(BytesStart::new("ModelStructure"))));
    // Knowns: inputs, continuous states (Model Exchange) and time. Inputs act at the next
    // communication step (Co-Simulation) or the next event (Model Exchange), so nothing depends
    // directly on an input; outputs and derivatives depend on the continuous states.
    let states = states();
    let mut state_idx: Vec<usize> = states.iter().map(|(st, _)| index_of(st)).collect();
    state_idx.sort_unstable();
    let list = |ix: &[usize]| {
        ix.iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let unknown = |w: &mut Writer<Vec<u8>>, v: &Variable, deps: Option<&str>| {
        let mut u = BytesStart::new("Unknown");
        u.push_attribute(("index", index_of(v).to_string().as_str()));
        if let Some(d) = deps {
            u.push_attribute(("dependencies", d));
        }
        ok(w.write_event(Event::Empty(u)));
    };
    ok(w.write_event(Event::Start(BytesStart::new("Outputs"))));
    for v in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        unknown(&mut w, v, Some(&list(&state_idx)));
    }
    ok(w.write_event(Event::End(BytesEnd::new("Outputs"))));
    ok(w.write_event(Event::Start(BytesStart::new("Derivatives"))));
    // d(phi1)/dt is the state phi1_dot itself; the acceleration and the friction power depend
    // on phi1 and phi1_dot (not on the friction work)
    let index_by_name =
        |n: &str| index_of(VARIABLES.iter().find(|v| v.name == n).expect("in table"));
    let mechanical = [index_by_name("phi1"), index_by_name("phi1_dot")];
    for (st, der) in &states {
        let deps: Vec<usize> = if st.name == "phi1" {
            vec![index_of(der)]
        } else {
            mechanical.to_vec()
        };
        unknown(&mut w, der, Some(&list(&deps)));
    }
    ok(w.write_event(Event::End(BytesEnd::new("Derivatives"))));
    // At initialization everything calculated depends on the parameters and inputs (the start
    // state): no dependencies attribute, "depends on all knowns".
    ok(w.write_event(Event::Start(BytesStart::new("InitialUnknowns"))));
    for v in VARIABLES
        .iter()
        .filter(|v| matches!(v.causality, Causality::Output | Causality::Local))
    {
        unknown(&mut w, v, None);
    }
    ok(w.write_event(Event::End(BytesEnd::new("InitialUnknowns"))));
    ok(w.write_event(Event::End(BytesEnd::new("ModelStructure"))));
    ok(w.write_event(Event::End(BytesEnd::new("fmiModelDescription"))));
    let mut s = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use quick_xml::events::Event;
    use quick_xml::Reader;

    #[test]
    fn every_unit_and_display_unit_of_the_table_is_defined() {
        for v in VARIABLES {
            if let Some(u) = v.unit {
                let def = UNITS
                    .iter()
                    .find(|d| d.name == u)
                    .unwrap_or_else(|| panic!("unit {u} of {}", v.name));
                if let Some(d) = v.display_unit {
                    assert_eq!(
                        def.display.map(|x| x.0),
                        Some(d),
                        "display unit {d} of {}",
                        v.name
                    );
                }
            }
        }
    }

    #[test]
    fn guid_changes_with_the_interface_and_is_stable_otherwise() {
        assert_eq!(guid(), guid());
        assert_ne!(
            guid_from_hash(&render("")),
            guid_from_hash(&render("").replace("phi1_dot", "phi1_rate"))
        );
        assert!(model_description().contains(&guid()));
    }

    #[test]
    fn xml_lists_every_table_variable_with_its_value_reference_in_order() {
        let xml = model_description();
        let mut reader = Reader::from_str(&xml);
        let mut seen = Vec::new();
        loop {
            match reader.read_event().unwrap() {
                Event::Start(e) if e.name().as_ref() == b"ScalarVariable" => {
                    let get = |k: &[u8]| {
                        e.attributes()
                            .flatten()
                            .find(|a| a.key.as_ref() == k)
                            .map(|a| String::from_utf8(a.value.to_vec()).unwrap())
                    };
                    seen.push((
                        get(b"name").unwrap(),
                        get(b"valueReference").unwrap().parse::<u32>().unwrap(),
                    ));
                }
                Event::Eof => break,
                _ => {}
            }
        }
        let want: Vec<(String, u32)> = VARIABLES
            .iter()
            .map(|v| (v.name.to_string(), v.vr))
            .collect();
        assert_eq!(seen, want);
    }
}
