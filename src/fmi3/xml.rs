//! The FMI 3.0 `modelDescription.xml`, generated from the same variable table as the FMI 2.0 one
//! (the shared parts in [`crate::fmu::xml`]). The instantiation token is a hash of the interface.
//! Model Exchange's event indicators are variables in FMI 3.0: they are declared here as locals
//! at [`EVENT_INDICATOR_VR`] + k, and the FMI 3.0 getters serve them.

use crate::fmu::schema::{by_name, format_real, states, Causality, VarType, Variable};
use crate::fmu::xml::{self as parts, ok};
use crate::fmu::FmuModel;
use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// Value reference of the first event indicator variable (`event_indicator_1`).
pub const EVENT_INDICATOR_VR: u32 = 1_000_000;

/// Value reference of `time`, the independent variable FMI 3.0 asks every FMU to declare.
pub const TIME_VR: u32 = 0;

/// The FMI 3.0 element of a value type.
pub fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The instantiation token of this build's interface of model `M`.
pub fn instantiation_token<M: FmuModel>() -> String {
    parts::token_from_hash(&render::<M>(""))
}

/// The complete FMI 3.0 model description of model `M`.
pub fn model_description<M: FmuModel>() -> String {
    render::<M>(&instantiation_token::<M>())
}

/// The `dependencies` and `dependenciesKind` of an unknown on `known` variables: their value
/// references, ascending.
fn dependency_attributes<S, O>(known: &[&Variable<S, O>]) -> (String, String) {
    let mut vrs: Vec<u32> = known.iter().map(|v| v.vr).collect();
    vrs.sort_unstable();
    vrs.dedup();
    let text = vrs.iter().map(u32::to_string).collect::<Vec<_>>();
    (text.join(" "), parts::dependencies_kind(text.len()))
}

/// The name of the Float64 type of a unit shown in a display unit.
fn type_name_of(unit: &str, display: Option<&str>) -> String {
    match display {
        Some(d) => format!("{unit} [{d}]"),
        None => unit.to_string(),
    }
}

/// The Float64 types the table's units need: (name, unit, display unit), in table order.
fn float_types<S, O>(
    table: &[Variable<S, O>],
) -> Vec<(String, &'static str, Option<&'static str>)> {
    let mut out: Vec<(String, &'static str, Option<&'static str>)> = Vec::new();
    for v in table {
        if let Some(u) = v.unit {
            let name = type_name_of(u, v.display_unit);
            if !out.iter().any(|t| t.0 == name) {
                out.push((name, u, v.display_unit));
            }
        }
    }
    out
}

fn render<M: FmuModel>(token: &str) -> String {
    let table = M::VARIABLES;
    let mut w = parts::begin::<M>("3.0", ("instantiationToken", token), &[]);

    if M::MODEL_EXCHANGE {
        let mut me = BytesStart::new("ModelExchange");
        for (k, v) in [
            ("modelIdentifier", M::MODEL_IDENTIFIER),
            ("needsCompletedIntegratorStep", "true"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
        ] {
            me.push_attribute((k, v));
        }
        ok(w.write_event(Event::Empty(me)));
    }
    let mut cs = BytesStart::new("CoSimulation");
    for (k, v) in [
        ("modelIdentifier", M::MODEL_IDENTIFIER),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("hasEventMode", "true"),
        (
            "mightReturnEarlyFromDoStep",
            if M::EARLY_RETURN { "true" } else { "false" },
        ),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("providesIntermediateUpdate", "false"),
    ] {
        cs.push_attribute((k, v));
    }
    ok(w.write_event(Event::Empty(cs)));

    parts::unit_definitions(&mut w, table);
    // one Float64 type per unit and display unit, which the variables declare (as importers
    // that read units from types only, such as rust-fmi, need)
    let types = float_types(table);
    if !types.is_empty() {
        ok(w.write_event(Event::Start(BytesStart::new("TypeDefinitions"))));
        for (name, unit, display) in &types {
            let mut t = BytesStart::new("Float64Type");
            t.push_attribute(("name", name.as_str()));
            t.push_attribute(("unit", *unit));
            if let Some(d) = display {
                t.push_attribute(("displayUnit", *d));
            }
            ok(w.write_event(Event::Empty(t)));
        }
        ok(w.write_event(Event::End(BytesEnd::new("TypeDefinitions"))));
    }
    parts::log_categories_element::<M>(&mut w);
    parts::default_experiment::<M>(&mut w);

    ok(w.write_event(Event::Start(BytesStart::new("ModelVariables"))));
    assert!(
        table
            .iter()
            .all(|v| v.vr != TIME_VR && v.vr < EVENT_INDICATOR_VR),
        "the table uses a value reference the FMI 3.0 layer reserves"
    );
    let mut time = BytesStart::new("Float64");
    for (k, v) in [
        ("name", "time"),
        ("valueReference", "0"),
        ("description", "Simulation time"),
        ("causality", "independent"),
        ("variability", "continuous"),
    ] {
        time.push_attribute((k, v));
    }
    ok(w.write_event(Event::Empty(time)));
    for v in table {
        let ty = type_name(v.var_type());
        let mut e = BytesStart::new(ty);
        e.push_attribute(("name", v.name));
        e.push_attribute(("valueReference", v.vr.to_string().as_str()));
        e.push_attribute(("description", v.description));
        e.push_attribute(("causality", v.causality.as_str()));
        e.push_attribute(("variability", v.variability.as_str()));
        if let Some(i) = parts::initial(v) {
            e.push_attribute(("initial", i));
        }
        if let Some((state, _)) = v.derivative_of {
            let st = by_name(table, state).expect("state in table");
            e.push_attribute(("derivative", st.vr.to_string().as_str()));
        }
        if let Some(u) = v.unit {
            e.push_attribute(("declaredType", type_name_of(u, v.display_unit).as_str()));
        }
        for (k, b) in [("min", v.min), ("max", v.max)] {
            if let Some(b) = b {
                e.push_attribute((k, format_real(b).as_str()));
            }
        }
        let start = v.start_text();
        match (v.var_type(), start) {
            (VarType::String, Some(s)) => {
                // FMI 3.0 gives a String its start in a child element
                ok(w.write_event(Event::Start(e)));
                let mut st = BytesStart::new("Start");
                st.push_attribute(("value", s.as_str()));
                ok(w.write_event(Event::Empty(st)));
                ok(w.write_event(Event::End(BytesEnd::new(ty))));
            }
            (_, Some(s)) => {
                e.push_attribute(("start", s.as_str()));
                ok(w.write_event(Event::Empty(e)));
            }
            (_, None) => ok(w.write_event(Event::Empty(e))),
        }
    }
    if M::MODEL_EXCHANGE {
        for k in 0..M::EVENT_INDICATORS {
            let mut e = BytesStart::new("Float64");
            e.push_attribute(("name", format!("event_indicator_{}", k + 1).as_str()));
            e.push_attribute((
                "valueReference",
                (EVENT_INDICATOR_VR + k as u32).to_string().as_str(),
            ));
            e.push_attribute((
                "description",
                "Model Exchange event indicator (mode-dependent; a sign change is an event)",
            ));
            e.push_attribute(("causality", "local"));
            e.push_attribute(("variability", "continuous"));
            e.push_attribute(("initial", "calculated"));
            ok(w.write_event(Event::Empty(e)));
        }
    }
    ok(w.write_event(Event::End(BytesEnd::new("ModelVariables"))));

    ok(w.write_event(Event::Start(BytesStart::new("ModelStructure"))));
    type Known<M> = Vec<&'static Variable<<M as FmuModel>::Settings, <M as FmuModel>::Outputs>>;
    let unknown = |w: &mut Writer<Vec<u8>>, element: &str, vr: u32, known: Option<Known<M>>| {
        let mut u = BytesStart::new(element);
        u.push_attribute(("valueReference", vr.to_string().as_str()));
        if let Some(known) = known {
            let (deps, kinds) = dependency_attributes(&known);
            u.push_attribute(("dependencies", deps.as_str()));
            u.push_attribute(("dependenciesKind", kinds.as_str()));
        }
        ok(w.write_event(Event::Empty(u)));
    };
    let deps = |d| Some(parts::dependency_variables(table, d));
    for v in table.iter().filter(|v| v.causality == Causality::Output) {
        unknown(&mut w, "Output", v.vr, deps(v.deps));
    }
    let st = states(table);
    for (_, der, d) in &st {
        unknown(&mut w, "ContinuousStateDerivative", der.vr, deps(*d));
    }
    // in Initialization Mode: the outputs, the states and their derivatives, on the parameters
    // and the inputs their rows name
    let mut initial: Vec<_> = table
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .chain(st.iter().flat_map(|(s, d, _)| [*s, *d]))
        .collect();
    initial.sort_by_key(|v| v.vr);
    initial.dedup_by_key(|v| v.vr);
    for v in initial {
        let known = parts::initial_dependency_variables(table, v);
        unknown(&mut w, "InitialUnknown", v.vr, Some(known));
    }
    if M::MODEL_EXCHANGE {
        for k in 0..M::EVENT_INDICATORS {
            unknown(
                &mut w,
                "EventIndicator",
                EVENT_INDICATOR_VR + k as u32,
                None,
            );
        }
    }
    ok(w.write_event(Event::End(BytesEnd::new("ModelStructure"))));
    parts::finish(w)
}
