//! `modelDescription.xml`, generated with quick-xml from a model's variable table. The GUID is
//! a hash of the interface (the XML with an empty GUID), so it changes exactly when the
//! interface does.

use crate::fmu::schema::{by_name, format_real, states, Causality, Variable};
use crate::fmu::xml::{self as parts, ok};
use crate::fmu::FmuModel;
pub use parts::{log_categories, STATUS_LOG_CATEGORIES};
use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// 1-based index of each variable in `<ModelVariables>`.
pub fn index_of<S, O>(table: &[Variable<S, O>], v: &Variable<S, O>) -> usize {
    table
        .iter()
        .position(|w| w.vr == v.vr && w.var_type() == v.var_type())
        .expect("variable in table")
        + 1
}

/// The GUID of this build's interface of model `M`.
pub fn guid<M: FmuModel>() -> String {
    parts::token_from_hash(&render::<M>(""))
}

/// The complete model description of model `M`.
pub fn model_description<M: FmuModel>() -> String {
    render::<M>(&guid::<M>())
}

/// The `dependencies` and `dependenciesKind` of an unknown on `known` variables: their indices,
/// ascending.
fn dependency_attributes<S, O>(
    table: &[Variable<S, O>],
    known: &[&Variable<S, O>],
) -> (String, String) {
    let mut ix: Vec<usize> = known.iter().map(|v| index_of(table, v)).collect();
    ix.sort_unstable();
    ix.dedup();
    let text = ix.iter().map(|i| i.to_string()).collect::<Vec<_>>();
    (text.join(" "), parts::dependencies_kind(text.len()))
}

/// An unknown of `ModelStructure` and the knowns it depends on.
type UnknownRow<M> = (
    &'static Variable<<M as FmuModel>::Settings, <M as FmuModel>::Outputs>,
    Vec<&'static Variable<<M as FmuModel>::Settings, <M as FmuModel>::Outputs>>,
);

fn render<M: FmuModel>(guid: &str) -> String {
    let table = M::VARIABLES;
    let nz = M::EVENT_INDICATORS.to_string();
    let mut w = parts::begin::<M>(
        "2.0",
        ("guid", guid),
        &[("numberOfEventIndicators", nz.as_str())],
    );

    let mut me = BytesStart::new("ModelExchange");
    for (k, v) in [
        ("modelIdentifier", M::MODEL_IDENTIFIER),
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
    if M::MODEL_EXCHANGE {
        ok(w.write_event(Event::Empty(me)));
    }

    let mut cs = BytesStart::new("CoSimulation");
    for (k, v) in [
        ("modelIdentifier", M::MODEL_IDENTIFIER),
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

    parts::unit_definitions(&mut w, table);
    parts::log_categories_element::<M>(&mut w);
    parts::default_experiment::<M>(&mut w);

    ok(w.write_event(Event::Start(BytesStart::new("ModelVariables"))));
    for (i, v) in table.iter().enumerate() {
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
        if let Some(i) = parts::initial(v) {
            sv.push_attribute(("initial", i));
        }
        ok(w.write_event(Event::Start(sv)));
        let mut t = BytesStart::new(v.var_type().as_str());
        if let Some((state, _)) = v.derivative_of {
            let st = by_name(table, state).expect("state in table");
            t.push_attribute(("derivative", index_of(table, st).to_string().as_str()));
        }
        if let Some(s) = v.start_text() {
            t.push_attribute(("start", s.as_str()));
        }
        for (k, b) in [("min", v.min), ("max", v.max)] {
            if let Some(b) = b {
                t.push_attribute((k, format_real(b).as_str()));
            }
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
    // Each unknown's dependencies come from its row: the knowns are the inputs, the continuous
    // states (Model Exchange) and time; in Initialization Mode the parameters and inputs.
    let section = |w: &mut Writer<Vec<u8>>, name: &str, rows: &[UnknownRow<M>]| {
        // an empty section is left out (the schema wants at least one Unknown)
        if rows.is_empty() {
            return;
        }
        ok(w.write_event(Event::Start(BytesStart::new(name))));
        for (v, known) in rows {
            let (deps, kinds) = dependency_attributes(table, known);
            let mut u = BytesStart::new("Unknown");
            u.push_attribute(("index", index_of(table, v).to_string().as_str()));
            u.push_attribute(("dependencies", deps.as_str()));
            u.push_attribute(("dependenciesKind", kinds.as_str()));
            ok(w.write_event(Event::Empty(u)));
        }
        ok(w.write_event(Event::End(BytesEnd::new(name))));
    };
    let outputs: Vec<_> = table
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v, parts::dependency_variables(table, v.deps)))
        .collect();
    section(&mut w, "Outputs", &outputs);
    let derivatives: Vec<_> = states(table)
        .into_iter()
        .map(|(_, der, deps)| (der, parts::dependency_variables(table, deps)))
        .collect();
    section(&mut w, "Derivatives", &derivatives);
    // the outputs, the states and their derivatives (FMI 2.0's InitialUnknowns)
    let st = states(table);
    let initial: Vec<_> = table
        .iter()
        .filter(|v| {
            v.causality == Causality::Output
                || st.iter().any(|(s, d, _)| s.vr == v.vr || d.vr == v.vr)
        })
        .map(|v| (v, parts::initial_dependency_variables(table, v)))
        .collect();
    section(&mut w, "InitialUnknowns", &initial);
    ok(w.write_event(Event::End(BytesEnd::new("ModelStructure"))));
    parts::finish(w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmus::bouncing_ball::BouncingBall as Ball;
    use quick_xml::events::Event;
    use quick_xml::Reader;

    #[test]
    fn guid_changes_with_the_interface_and_is_stable_otherwise() {
        assert_eq!(guid::<Ball>(), guid::<Ball>());
        assert_ne!(
            parts::token_from_hash(&render::<Ball>("")),
            parts::token_from_hash(&render::<Ball>("").replace("der_h", "der_height"))
        );
        assert!(model_description::<Ball>().contains(&guid::<Ball>()));
    }

    #[test]
    fn xml_lists_every_table_variable_with_its_value_reference_in_order() {
        let xml = model_description::<Ball>();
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
        let want: Vec<(String, u32)> = <Ball as FmuModel>::VARIABLES
            .iter()
            .map(|v| (v.name.to_string(), v.vr))
            .collect();
        assert_eq!(seen, want);
    }
}

#[cfg(test)]
mod constant_tests {
    use super::*;
    use crate::fmus::bouncing_ball::BouncingBall;

    #[test]
    fn a_constant_is_a_local_with_its_value_and_no_initial_unknown() {
        let xml = model_description::<BouncingBall>();
        let line = xml
            .lines()
            .skip_while(|l| !l.contains("name=\"v_min\""))
            .take(2)
            .collect::<String>();
        assert!(
            line.contains("causality=\"local\"") && line.contains("variability=\"constant\""),
            "{line}"
        );
        assert!(
            line.contains("initial=\"exact\"") && line.contains("start=\"0.1\""),
            "{line}"
        );
        let initial = xml.split("<InitialUnknowns>").nth(1).unwrap();
        let index = index_of(BouncingBall::VARIABLES, &BouncingBall::VARIABLES[6]);
        assert!(!initial.contains(&format!("index=\"{index}\"")));
    }
}
