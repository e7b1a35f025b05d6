//! The parts of a model description that FMI 2.0 and 3.0 write alike: the root element, the unit
//! definitions, the log categories, the default experiment, the variables' `initial`, and the
//! interface hash that becomes the GUID (2.0) or the instantiation token (3.0).

use super::schema::{
    by_name, format_real, states, units_of, Causality, Deps, Variability, Variable,
};
use super::FmuModel;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

/// The log categories every FMU of this layer understands, after the model's own.
pub const STATUS_LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Calls that returned a warning"),
    ("logStatusError", "Calls that returned an error"),
    ("logStatusFatal", "Calls that returned a fatal error"),
    ("logAll", "Everything"),
];

/// All log categories of model `M` (for `SetDebugLogging`).
pub fn log_categories<M: FmuModel>() -> impl Iterator<Item = &'static (&'static str, &'static str)>
{
    M::LOG_CATEGORIES.iter().chain(STATUS_LOG_CATEGORIES)
}

/// A write into the in-memory document, which cannot fail.
pub fn ok(r: std::io::Result<()>) {
    r.expect("writing XML to memory cannot fail")
}

/// A model description begun: the XML declaration and the opening `fmiModelDescription` of
/// model `M` with the attributes both versions give it, `id` (FMI 2.0's `guid`, 3.0's
/// `instantiationToken`) after the name, and the version's own `extra` last.
pub fn begin<M: FmuModel>(
    fmi_version: &str,
    id: (&str, &str),
    extra: &[(&str, &str)],
) -> Writer<Vec<u8>> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    ok(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));
    let mut root = BytesStart::new("fmiModelDescription");
    root.push_attribute(("fmiVersion", fmi_version));
    root.push_attribute(("modelName", M::MODEL_NAME));
    root.push_attribute(id);
    root.push_attribute(("description", M::DESCRIPTION));
    root.push_attribute(("version", env!("CARGO_PKG_VERSION")));
    root.push_attribute((
        "generationTool",
        concat!("shift_robot ", env!("CARGO_PKG_VERSION")),
    ));
    root.push_attribute(("variableNamingConvention", "flat"));
    for a in extra {
        root.push_attribute(*a);
    }
    ok(w.write_event(Event::Start(root)));
    w
}

/// The model description [`begin`] opened, closed: its text, ending in a newline.
pub fn finish(mut w: Writer<Vec<u8>>) -> String {
    ok(w.write_event(Event::End(BytesEnd::new("fmiModelDescription"))));
    let mut s = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    s.push('\n');
    s
}

/// A variable's `initial` attribute: `exact` for a constant or a parameter, `calculated` for
/// an output or a local, none for an input.
pub fn initial<S, O>(v: &Variable<S, O>) -> Option<&'static str> {
    match v.causality {
        _ if v.variability == Variability::Constant => Some("exact"),
        Causality::Parameter => Some("exact"),
        Causality::Output | Causality::Local => Some("calculated"),
        Causality::Input => None,
    }
}

/// A GUID-shaped hash of a model description rendered with an empty GUID or token: it changes
/// exactly when the interface does.
pub fn token_from_hash(xml: &str) -> String {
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

/// `<UnitDefinitions>` with the SI units the table uses and their display units.
pub fn unit_definitions<S, O>(w: &mut Writer<Vec<u8>>, table: &[Variable<S, O>]) {
    ok(w.write_event(Event::Start(BytesStart::new("UnitDefinitions"))));
    for u in units_of(table) {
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
            d.push_attribute(("factor", format_real(factor).as_str()));
            ok(w.write_event(Event::Empty(d)));
        }
        ok(w.write_event(Event::End(BytesEnd::new("Unit"))));
    }
    ok(w.write_event(Event::End(BytesEnd::new("UnitDefinitions"))));
}

/// `<LogCategories>`: the model's and the status categories.
pub fn log_categories_element<M: FmuModel>(w: &mut Writer<Vec<u8>>) {
    ok(w.write_event(Event::Start(BytesStart::new("LogCategories"))));
    for (name, desc) in log_categories::<M>() {
        let mut c = BytesStart::new("Category");
        c.push_attribute(("name", *name));
        c.push_attribute(("description", *desc));
        ok(w.write_event(Event::Empty(c)));
    }
    ok(w.write_event(Event::End(BytesEnd::new("LogCategories"))));
}

/// `<DefaultExperiment>` from the model's experiment.
pub fn default_experiment<M: FmuModel>(w: &mut Writer<Vec<u8>>) {
    let mut de = BytesStart::new("DefaultExperiment");
    de.push_attribute(("startTime", "0"));
    de.push_attribute(("stopTime", format_real(M::EXPERIMENT.stop_time).as_str()));
    de.push_attribute(("tolerance", format_real(M::EXPERIMENT.tolerance).as_str()));
    de.push_attribute(("stepSize", format_real(M::EXPERIMENT.step).as_str()));
    ok(w.write_event(Event::Empty(de)));
}

/// The variables an unknown depends on by its row's `deps`: the continuous states, named
/// variables, or both (the version layers write them as indices or value references).
pub fn dependency_variables<S, O>(
    table: &'static [Variable<S, O>],
    deps: Deps,
) -> Vec<&'static Variable<S, O>> {
    let named = |n: &&str| {
        by_name(table, n).unwrap_or_else(|| panic!("dependency `{n}` is not in the table"))
    };
    let state_vars = || states(table).into_iter().map(|(s, _, _)| s);
    match deps {
        Deps::None => Vec::new(),
        Deps::States => state_vars().collect(),
        Deps::StatesAnd(names) => state_vars().chain(names.iter().map(named)).collect(),
        Deps::On(names) => names.iter().map(named).collect(),
    }
}

/// What an unknown depends on in Initialization Mode, from its row: every parameter (the start
/// is computed from them) and the inputs of its row's `initial_inputs`. States are no knowns
/// there (they are computed too). In table order.
pub fn initial_dependency_variables<S, O>(
    table: &'static [Variable<S, O>],
    row: &Variable<S, O>,
) -> Vec<&'static Variable<S, O>> {
    for n in row.initial_inputs {
        let v = by_name(table, n)
            .unwrap_or_else(|| panic!("initial input `{n}` of `{}` is not in the table", row.name));
        assert!(
            v.causality == Causality::Input,
            "initial input `{n}` of `{}` is not an input",
            row.name
        );
    }
    table
        .iter()
        .filter(|v| match v.causality {
            Causality::Parameter => v.variability != Variability::Constant,
            Causality::Input => row.initial_inputs.contains(&v.name),
            _ => false,
        })
        .collect()
}

/// The `dependenciesKind` of `n` dependencies: `dependent` for each (no particular structure
/// is claimed), so both attributes have the same number of elements.
pub fn dependencies_kind(n: usize) -> String {
    vec!["dependent"; n].join(" ")
}
