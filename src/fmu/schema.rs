//! The generic variable schema: one row per variable of an exported model, with a pinned value
//! reference, its causality, variability, unit, description, how it is read and written, and its
//! dependencies. A model's table is a `static` slice of these rows; the FMI layer generates the
//! getters, setters, start values, the model description, `ModelStructure` and the documentation
//! page from it, and never names a variable itself.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    /// Internal continuous state or derivative (Model Exchange), readable but not an output.
    Local,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// A constant of the model: its value is in the model description and never changes.
    Constant,
    Fixed,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The value type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// How a variable is read and written: settings `S` (parameters and inputs) and outputs `O`.
pub enum Kind<S: 'static, O: 'static> {
    RealSetting {
        get: fn(&S) -> f64,
        set: fn(&mut S, f64),
    },
    BoolSetting {
        get: fn(&S) -> bool,
        set: fn(&mut S, bool),
    },
    StringSetting {
        get: fn(&S) -> &str,
        set: fn(&mut S, &str),
    },
    RealOutput(fn(&O) -> f64),
    /// A Real constant of the model (causality local, variability constant).
    RealConstant(f64),
    IntegerOutput(fn(&O) -> i32),
    BoolOutput(fn(&O) -> bool),
}

impl<S, O> Clone for Kind<S, O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S, O> Copy for Kind<S, O> {}

/// What an unknown depends on, for `ModelStructure` (by variable name).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Deps {
    /// On no known: no direct feedthrough (`dependencies=""`).
    None,
    /// On every continuous state of the model (and on nothing else).
    States,
    /// On every continuous state and on the named inputs (direct feedthrough).
    StatesAnd(&'static [&'static str]),
    /// On the named variables.
    On(&'static [&'static str]),
}

/// One row of a model's table.
pub struct Variable<S: 'static, O: 'static> {
    pub vr: u32,
    pub name: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    pub kind: Kind<S, O>,
    /// For an output: what it depends on.
    pub deps: Deps,
    /// For a state derivative: the continuous state it is the derivative of, and what the
    /// derivative depends on.
    pub derivative_of: Option<(&'static str, Deps)>,
    /// For a calculated value (an output, a state or its derivative): the inputs it depends on
    /// in Initialization Mode, besides every parameter (`InitialUnknown` dependencies).
    pub initial_inputs: &'static [&'static str],
    /// For a Real parameter or input: the fixed range the model can run, inclusive, written as
    /// `min`/`max` in the model descriptions and checked at every set. Ranges that depend on
    /// other values are the model's own checks (`FmuModel::validate`, the build).
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// A model's table is written with these: [`Variable::new`] gives a row what every variable
/// has, and each builder adds one thing more, so a table states only what sets a variable apart.
/// Call them through the model's row type (`Row::new(…)`), which names `S` and `O`.
impl<S, O> Variable<S, O> {
    /// A row without unit, dependencies, derivative, initial inputs or range.
    pub const fn new(
        vr: u32,
        name: &'static str,
        causality: Causality,
        variability: Variability,
        description: &'static str,
        kind: Kind<S, O>,
    ) -> Self {
        Variable {
            vr,
            name,
            causality,
            variability,
            unit: None,
            display_unit: None,
            description,
            kind,
            deps: Deps::None,
            derivative_of: None,
            initial_inputs: &[],
            min: None,
            max: None,
        }
    }

    /// The unit and the unit a tool should show it in (`None`: the unit itself).
    pub const fn units(
        mut self,
        unit: Option<&'static str>,
        display: Option<&'static str>,
    ) -> Self {
        self.unit = unit;
        self.display_unit = display;
        self
    }

    /// What the variable depends on (the field `deps`).
    pub const fn deps(mut self, deps: Deps) -> Self {
        self.deps = deps;
        self
    }

    /// The continuous state this is the derivative of, and what the derivative depends on.
    pub const fn derivative_of(mut self, state: &'static str, deps: Deps) -> Self {
        self.derivative_of = Some((state, deps));
        self
    }

    /// The inputs it depends on in Initialization Mode (the field `initial_inputs`).
    pub const fn initial_inputs(mut self, inputs: &'static [&'static str]) -> Self {
        self.initial_inputs = inputs;
        self
    }

    /// The inclusive range the model can run.
    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// A lower bound and no upper one.
    pub const fn at_least(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    /// An upper bound and no lower one.
    pub const fn at_most(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
}

impl<S, O> Clone for Variable<S, O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S, O> Copy for Variable<S, O> {}

impl VarType {
    /// The type's element name in FMI 2.0 and SSP 1.0 (`Real`, `Integer`, `Boolean`, `String`).
    pub fn as_str(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

impl<S, O> Variable<S, O> {
    pub fn var_type(&self) -> VarType {
        match self.kind {
            Kind::RealSetting { .. } | Kind::RealOutput(_) | Kind::RealConstant(_) => VarType::Real,
            Kind::IntegerOutput(_) => VarType::Integer,
            Kind::BoolSetting { .. } | Kind::BoolOutput(_) => VarType::Boolean,
            Kind::StringSetting { .. } => VarType::String,
        }
    }

    /// A parameter or input: a value the user sets.
    pub fn is_setting(&self) -> bool {
        matches!(
            self.kind,
            Kind::RealSetting { .. } | Kind::BoolSetting { .. } | Kind::StringSetting { .. }
        )
    }

    /// The value of a setting in `s` (or of a constant) as XML text (start values come from
    /// `S::default()`).
    pub fn setting_text(&self, s: &S) -> Option<String> {
        match self.kind {
            Kind::RealConstant(c) => Some(format_real(c)),
            Kind::RealSetting { get, .. } => Some(format_real(get(s))),
            Kind::BoolSetting { get, .. } => Some(get(s).to_string()),
            Kind::StringSetting { get, .. } => Some(get(s).to_string()),
            _ => None,
        }
    }

    /// Does this setting have the same value in `a` and `b`?
    pub fn same_setting(&self, a: &S, b: &S) -> bool {
        match self.kind {
            Kind::RealSetting { get, .. } => get(a).to_bits() == get(b).to_bits(),
            Kind::BoolSetting { get, .. } => get(a) == get(b),
            Kind::StringSetting { get, .. } => get(a) == get(b),
            _ => true,
        }
    }
}

impl<S: Default, O> Variable<S, O> {
    /// Start value as XML text (parameters and inputs), from `S::default()`.
    pub fn start_text(&self) -> Option<String> {
        self.setting_text(&S::default())
    }
}

impl<S, O> Variable<S, O> {
    /// A Real setting's value `x` against the row's fixed range.
    pub fn check_range(&self, x: f64) -> Result<(), String> {
        let below = self.min.is_some_and(|m| x < m);
        let above = self.max.is_some_and(|m| x > m);
        if below || above {
            let bound = |b: Option<f64>| b.map(format_real).unwrap_or_else(|| "..".into());
            return Err(format!(
                "value {x:?} is outside its range [{}, {}]{}",
                bound(self.min),
                bound(self.max),
                self.unit.map(|u| format!(" {u}")).unwrap_or_default()
            ));
        }
        Ok(())
    }
}

pub use crate::number::format_real;

/// The row with value reference `vr` and type `ty`, if any (a linear scan over a few dozen rows
/// is faster than hashing at this size and needs no allocation).
pub fn lookup<S, O>(
    table: &'static [Variable<S, O>],
    ty: VarType,
    vr: u32,
) -> Option<&'static Variable<S, O>> {
    table.iter().find(|v| v.vr == vr && v.var_type() == ty)
}

/// The row named `name`.
pub fn by_name<S, O>(
    table: &'static [Variable<S, O>],
    name: &str,
) -> Option<&'static Variable<S, O>> {
    table.iter().find(|v| v.name == name)
}

/// A continuous state, its derivative and what the derivative depends on.
pub type StateRow<S, O> = (&'static Variable<S, O>, &'static Variable<S, O>, Deps);

/// The continuous states (Model Exchange), in the order of the state vector, with their
/// derivatives and the derivatives' dependencies.
pub fn states<S, O>(table: &'static [Variable<S, O>]) -> Vec<StateRow<S, O>> {
    table
        .iter()
        .filter_map(|d| {
            d.derivative_of.map(|(s, deps)| {
                let state = by_name(table, s)
                    .unwrap_or_else(|| panic!("state `{s}` of `{}` is not in the table", d.name));
                (state, d, deps)
            })
        })
        .collect()
}

/// A unit of the model description: name, SI base-unit exponents, optional display unit
/// (name, factor from the unit to the display unit).
#[derive(Clone, Copy, Debug)]
pub struct UnitDef {
    pub name: &'static str,
    pub base: &'static [(&'static str, i32)],
    pub display: Option<(&'static str, f64)>,
}

/// The units a table may name: SI base-unit exponents (kg, m, s, rad) and display units. The
/// model description lists, in this order, those its table uses.
pub static SI_UNITS: &[UnitDef] = &[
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
    UnitDef {
        name: "m/s",
        base: &[("m", 1), ("s", -1)],
        display: None,
    },
];

/// The units of [`SI_UNITS`] that `table` uses, in catalogue order.
pub fn units_of<S, O>(table: &[Variable<S, O>]) -> Vec<&'static UnitDef> {
    SI_UNITS
        .iter()
        .filter(|u| table.iter().any(|v| v.unit == Some(u.name)))
        .collect()
}

/// Checks every table should pass: unique value references per type and unique names, every
/// unit defined with the display unit it names, every setter writing the field its getter
/// reads, every state of a derivative in the table. Returns the problems found.
pub fn table_problems<S: Default, O>(table: &'static [Variable<S, O>]) -> Vec<String> {
    let units = SI_UNITS;
    let mut problems = Vec::new();
    for (i, v) in table.iter().enumerate() {
        for w in &table[..i] {
            if w.vr == v.vr && w.var_type() == v.var_type() {
                problems.push(format!(
                    "`{}` and `{}` share value reference {}",
                    w.name, v.name, v.vr
                ));
            }
            if w.name == v.name {
                problems.push(format!("the name `{}` appears twice", v.name));
            }
        }
        if let Some(u) = v.unit {
            match units.iter().find(|d| d.name == u) {
                None => problems.push(format!("unit `{u}` of `{}` is not defined", v.name)),
                Some(d) => {
                    if v.display_unit.is_some() && d.display.map(|x| x.0) != v.display_unit {
                        problems.push(format!(
                            "display unit of `{}` is not the one of `{u}`",
                            v.name
                        ));
                    }
                }
            }
        }
        if let Some((s, _)) = v.derivative_of {
            if by_name(table, s).is_none() {
                problems.push(format!("state `{s}` of `{}` is not in the table", v.name));
            }
        }
        let mut s = S::default();
        let written = match v.kind {
            Kind::RealSetting { get, set } => {
                set(&mut s, 0.123456);
                get(&s) == 0.123456
            }
            Kind::BoolSetting { get, set } => {
                let d = get(&s);
                set(&mut s, !d);
                get(&s) != d
            }
            Kind::StringSetting { get, set } => {
                set(&mut s, "other value");
                get(&s) == "other value"
            }
            _ => continue,
        };
        if !written {
            problems.push(format!(
                "the setter of `{}` does not write what its getter reads",
                v.name
            ));
        }
        // and no other setting changed
        for w in table
            .iter()
            .filter(|w| w.is_setting() && !std::ptr::eq(*w, v))
        {
            if !w.same_setting(&s, &S::default()) {
                problems.push(format!("the setter of `{}` changes `{}`", v.name, w.name));
            }
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    type Row = Variable<f64, f64>;

    const PLAIN: Row = Row::new(
        1,
        "a",
        Causality::Parameter,
        Variability::Fixed,
        "A parameter",
        Kind::RealSetting {
            get: |s| *s,
            set: |s, v| *s = v,
        },
    );

    fn extras(v: &Row) -> String {
        format!(
            "{:?} {:?} {:?} {:?} {:?} {:?} {:?}",
            v.unit, v.display_unit, v.deps, v.derivative_of, v.initial_inputs, v.min, v.max
        )
    }

    #[test]
    fn a_new_row_has_no_unit_dependency_derivative_initial_input_or_range() {
        assert_eq!(extras(&PLAIN), "None None None None [] None None");
        assert_eq!(
            (PLAIN.vr, PLAIN.name, PLAIN.description),
            (1, "a", "A parameter")
        );
    }

    #[test]
    fn each_builder_sets_its_own_fields_and_no_other() {
        let cases: [(Row, &str); 7] = [
            (
                PLAIN.units(Some("m"), Some("mm")),
                r#"Some("m") Some("mm") None None [] None None"#,
            ),
            (
                PLAIN.deps(Deps::States),
                "None None States None [] None None",
            ),
            (
                PLAIN.derivative_of("h", Deps::On(&["v"])),
                r#"None None None Some(("h", On(["v"]))) [] None None"#,
            ),
            (
                PLAIN.initial_inputs(&["x"]),
                r#"None None None None ["x"] None None"#,
            ),
            (
                PLAIN.range(-1.0, 2.0),
                "None None None None [] Some(-1.0) Some(2.0)",
            ),
            (PLAIN.at_least(0.5), "None None None None [] Some(0.5) None"),
            (PLAIN.at_most(0.0), "None None None None [] None Some(0.0)"),
        ];
        for (row, want) in &cases {
            assert_eq!(extras(row), *want);
        }
    }
}
