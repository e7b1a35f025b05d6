//! The study file (TOML): what is swept, what is uncertain, how many samples, which outcomes.
//! Names are the ShiftRobot FMU's variable names, values in their SI units. Every refusal names
//! the line of the file.

use crate::fmu::schema::{by_name, Causality, Kind};
use crate::fmus::shift_robot::variables::VARIABLES;
use crate::model::scenario::{Process, MAX_T_END, PAPER_T_MAX};
use crate::model::vehicle::{MAX_SETTLE_AFTER, MAX_SHOCK_DURATION};
use crate::model::{Settings, MAX_BASE_ACCELERATION};
use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

/// The grid axis that places the limit block by the lever angle at which it stops the lever in
/// the process (deg), as `shift-robot sweep-limit` does; the block sits on the passive joint at
/// the corresponding joint angle for the process's nominal start.
pub const BLOCK_AXIS: &str = "limit_block_lever_angle_deg";

/// The outcomes a study can collect, in the results table's column order.
pub const OUTCOMES: [&str; 9] = [
    "gear",
    "target_gear",
    "gear_skip",
    "fall_back",
    "limit_hits",
    "secondary_collision",
    "settled",
    "settle_time",
    "final_angle",
];

/// The outcomes of a shock study (its `[study.shock]`), in the results table's column order.
pub const SHOCK_OUTCOMES: [&str; 5] = ["gear", "held", "excursion", "settled", "final_angle"];

/// Largest number of grid points times samples one study may ask for. Every run's plan and
/// outcome is held until the results are written, about 500 bytes a run (56 MB for 100,000 runs
/// of the tool, measured): 10 million runs is 5 GB.
pub const MAX_RUNS: u64 = 10_000_000;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    study: Spanned<Header>,
    #[serde(default)]
    fixed: BTreeMap<Spanned<String>, Spanned<FixedValue>>,
    #[serde(default)]
    grid: BTreeMap<Spanned<String>, Spanned<AxisSpec>>,
    #[serde(default)]
    uncertain: BTreeMap<Spanned<String>, Spanned<DistSpec>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Header {
    name: Option<String>,
    process: Option<Spanned<String>>,
    shock: Option<Spanned<ShockSpec>>,
    samples: Spanned<i64>,
    seed: u64,
    outcomes: Option<Vec<Spanned<String>>>,
    t_end: Option<Spanned<f64>>,
}

/// `[study.shock]`: every run is the shock test of `shift-robot shock` in one gear.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ShockSpec {
    gear: String,
    peak: f64,
    duration_ms: f64,
    direction: String,
    after: Option<f64>,
}

/// A half-sine shock on the base with the lever at rest in `gear` (`shift-robot shock`): a
/// study's runs when it has one instead of a process.
#[derive(Clone, Debug, PartialEq)]
pub struct Shock {
    /// The gear's name on the plate.
    pub gear: String,
    /// Peak acceleration (m/s²) and duration (s) of the pulse.
    pub peak: f64,
    pub duration: f64,
    /// The direction as written, and as a unit vector.
    pub direction_name: String,
    pub direction: crate::physics::BaseAccel,
    /// Time after the pulse for the lever to come to rest (s).
    pub after: f64,
}

impl Shock {
    /// The pulse.
    pub fn signal(&self) -> crate::model::vehicle::BaseSignal {
        crate::model::vehicle::BaseSignal::half_sine(self.peak, self.duration, self.direction, 0.0)
    }

    /// How the summary names the test.
    pub fn title(&self) -> String {
        format!(
            "shock in {}: half-sine {} m/s2 for {} ms along {}",
            self.gear,
            self.peak,
            crate::number::format_converted(self.duration * 1e3),
            self.direction_name
        )
    }
}

/// A fixed value: a number for a Real parameter, true/false for a Boolean one.
#[derive(Deserialize)]
#[serde(untagged)]
enum FixedValue {
    Number(f64),
    Bool(bool),
    Text(String),
}

#[derive(Deserialize)]
#[serde(untagged)]
enum AxisSpec {
    Range { from: f64, to: f64, step: f64 },
    List(Vec<f64>),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DistSpec {
    distribution: String,
    mean: Option<f64>,
    std: Option<f64>,
    low: Option<f64>,
    high: Option<f64>,
}

/// A distribution of an uncertain parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    Normal {
        mean: f64,
        std: f64,
    },
    Uniform {
        low: f64,
        high: f64,
    },
    /// A normal distribution restricted to [low, high].
    TruncatedNormal {
        mean: f64,
        std: f64,
        low: f64,
        high: f64,
    },
}

/// One swept variable and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    pub name: String,
    pub values: Vec<f64>,
}

/// A parsed and checked study.
#[derive(Clone, Debug, PartialEq)]
pub struct Study {
    pub name: String,
    /// The passive process every run is; `None` for a shock study.
    pub process: Option<Process>,
    /// The shock test every run is, instead of a process.
    pub shock: Option<Shock>,
    pub samples: usize,
    pub seed: u64,
    pub outcomes: Vec<&'static str>,
    pub t_end: f64,
    /// Parameters set for every run (a Boolean as 0 or 1).
    pub fixed: Vec<(String, f64)>,
    /// String parameters set for every run (the plate `detent_profile`, as an absolute path):
    /// they go into the base settings ([`Study::on`]).
    pub fixed_text: Vec<(String, String)>,
    pub grid: Vec<Axis>,
    pub uncertain: Vec<(String, Distribution)>,
    /// The uncertain parameters centred on their nominal value (no `mean` given): [`Study::on`]
    /// centres them on the base settings' value (a shifter file's, say).
    pub nominal_means: Vec<String>,
    /// The settings every run starts from: the FMU's start values with the process's `phi0`,
    /// and what the command line sets ([`Study::on`]).
    pub base: Settings,
}

/// Most values of a range: a study's grid axis, sweep-limit's positions.
const MAX_RANGE_VALUES: f64 = 1e6;

/// The values of a range, `from`, `from + step`, ... up to `to` (`to` itself when the steps
/// reach it within 1e-9 of a step), as a study's `{ from, to, step }` and sweep-limit's
/// `--from`/`--to`/`--step` give them; or their count where it is more than a million. The
/// range must have finite `from <= to` and `step > 0`.
pub fn range_values(from: f64, to: f64, step: f64) -> Result<Vec<f64>, f64> {
    let count = ((to - from) / step + 1e-9).floor() + 1.0;
    if count > MAX_RANGE_VALUES {
        return Err(count);
    }
    Ok((0..count as usize)
        .map(|i| from + i as f64 * step)
        .collect())
}

/// Set a parameter of the table by name (a Boolean from 0 or 1).
pub(super) fn set(s: &mut Settings, name: &str, v: f64) {
    match by_name(VARIABLES, name).map(|v| v.kind) {
        Some(Kind::RealSetting { set, .. }) => set(s, v),
        Some(Kind::BoolSetting { set, .. }) => set(s, v != 0.0),
        _ => unreachable!("study names are checked against the table when parsed"),
    }
}

/// `v` against `name`'s own range, as the model checks each value on its own (the FMU at every
/// set): a fixed or grid value outside it would fail in every run it is in, a distribution's
/// bound or mean in some or most.
fn within_own_range(name: &str, v: f64) -> Result<(), String> {
    let mut s = Settings::default();
    set(&mut s, name, v);
    s.validate_values().map_err(|e| e.to_string())
}

/// A real parameter of the FMU by name, or why not.
fn real_parameter(name: &str) -> Result<(), String> {
    match by_name(VARIABLES, name) {
        Some(v)
            if matches!(v.kind, Kind::RealSetting { .. })
                && v.causality == Causality::Parameter =>
        {
            Ok(())
        }
        // a constant base acceleration is a start value of these inputs, held through the run
        Some(v) if BASE_INPUTS.contains(&v.name) => Ok(()),
        Some(_) => Err(format!("`{name}` is not a real parameter of ShiftRobot")),
        None => {
            let names: Vec<&str> = VARIABLES
                .iter()
                .filter(|v| {
                    v.causality == Causality::Parameter
                        && matches!(v.kind, Kind::RealSetting { .. })
                })
                .map(|v| v.name)
                .collect();
            Err(format!(
                "`{name}` is not a variable of ShiftRobot (real parameters: {})",
                names.join(", ")
            ))
        }
    }
}

/// The inputs a study may set, as constants for the whole run: the base's acceleration.
pub const BASE_INPUTS: [&str; 2] = ["base_ax", "base_ay"];

/// A Boolean parameter of the FMU by name, or why not.
fn bool_parameter(name: &str) -> Result<(), String> {
    match by_name(VARIABLES, name) {
        Some(v)
            if matches!(v.kind, Kind::BoolSetting { .. })
                && v.causality == Causality::Parameter =>
        {
            Ok(())
        }
        _ => Err(format!(
            "`{name}` is not a Boolean parameter of ShiftRobot (true/false is for those)"
        )),
    }
}

/// Set the String parameters `values` in `s` through the table.
fn apply_text(s: &mut Settings, values: &[(String, String)]) {
    for (name, text) in values {
        if let Some(Kind::StringSetting { set, .. }) = by_name(VARIABLES, name).map(|v| v.kind) {
            set(s, text);
        }
    }
}

/// The nominal value of a real parameter: its start value in the variable table.
pub fn nominal(name: &str) -> f64 {
    match by_name(VARIABLES, name).map(|v| v.kind) {
        Some(Kind::RealSetting { get, .. }) => get(&Settings::default()),
        _ => f64::NAN,
    }
}

impl Study {
    /// Parse a study file; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Study, String> {
        let parsed: File = crate::toml_file::parse(text, file)?;
        let at = |span, m| crate::toml_file::at(text, file, span, m);
        let h = parsed.study.get_ref();
        let process = match &h.process {
            Some(p) => Some(Process::parse(p.get_ref()).ok_or_else(|| {
                at(
                    p.span(),
                    format!("process `{}` is not PR, RN, ND or DS", p.get_ref()),
                )
            })?),
            None => None,
        };
        let shock = match &h.shock {
            Some(sp) => {
                let k = sp.get_ref();
                let bad = |m: String| at(sp.span(), format!("[study.shock]: {m}"));
                if !(k.peak.is_finite() && k.peak > 0.0 && k.peak <= MAX_BASE_ACCELERATION) {
                    return Err(bad(format!(
                        "peak = {} must be in (0, {MAX_BASE_ACCELERATION}] m/s2 (1000 g, the base acceleration the model takes)",
                        k.peak
                    )));
                }
                let longest = MAX_SHOCK_DURATION * 1e3;
                if !(k.duration_ms.is_finite() && k.duration_ms > 0.0 && k.duration_ms <= longest) {
                    return Err(bad(format!(
                        "duration_ms = {} must be in (0, {longest}] ms",
                        k.duration_ms
                    )));
                }
                let after = k.after.unwrap_or(0.5);
                if !(after.is_finite() && after > 0.0 && after <= MAX_SETTLE_AFTER) {
                    return Err(bad(format!(
                        "after = {after} must be in (0, {MAX_SETTLE_AFTER}] s"
                    )));
                }
                Some(Shock {
                    gear: k.gear.clone(),
                    peak: k.peak,
                    duration: k.duration_ms * 1e-3,
                    direction_name: k.direction.clone(),
                    direction: crate::model::vehicle::direction(&k.direction).map_err(bad)?,
                    after,
                })
            }
            None => None,
        };
        if process.is_some() == shock.is_some() {
            return Err(at(
                parsed.study.span(),
                "[study] needs either `process` (a passive process) or `shock` (a shock test in a gear), not both or neither".into(),
            ));
        }
        let kind_outcomes: &[&'static str] = if shock.is_some() {
            &SHOCK_OUTCOMES
        } else {
            &OUTCOMES
        };
        let samples = *h.samples.get_ref();
        if samples < 1 {
            return Err(at(
                h.samples.span(),
                format!("samples = {samples} must be at least 1"),
            ));
        }
        let outcomes = match &h.outcomes {
            None => kind_outcomes.to_vec(),
            Some(list) => list
                .iter()
                .map(|o| {
                    kind_outcomes
                        .iter()
                        .find(|k| **k == o.get_ref())
                        .copied()
                        .ok_or_else(|| {
                            at(
                                o.span(),
                                format!(
                                    "outcome `{}` is not one of a {} study's: {}",
                                    o.get_ref(),
                                    if shock.is_some() { "shock" } else { "process" },
                                    kind_outcomes.join(", ")
                                ),
                            )
                        })
                })
                .collect::<Result<Vec<_>, _>>()?,
        };
        let t_end = match &h.t_end {
            None => PAPER_T_MAX,
            Some(t)
                if t.get_ref().is_finite() && *t.get_ref() > 0.0 && *t.get_ref() <= MAX_T_END =>
            {
                *t.get_ref()
            }
            Some(t) => {
                return Err(at(
                    t.span(),
                    format!("t_end = {} must be in (0, {MAX_T_END}] s", t.get_ref()),
                ))
            }
        };
        let mut fixed = Vec::new();
        let mut fixed_text = Vec::new();
        let mut nominal_means = Vec::new();
        for (name, value) in &parsed.fixed {
            let v = match value.get_ref() {
                FixedValue::Number(v) => {
                    real_parameter(name.get_ref()).map_err(|m| at(name.span(), m))?;
                    if !v.is_finite() {
                        return Err(at(
                            value.span(),
                            format!("{} must be finite", name.get_ref()),
                        ));
                    }
                    within_own_range(name.get_ref(), *v).map_err(|m| at(value.span(), m))?;
                    *v
                }
                FixedValue::Bool(b) => {
                    bool_parameter(name.get_ref()).map_err(|m| at(name.span(), m))?;
                    *b as u8 as f64
                }
                FixedValue::Text(t) => {
                    let n = name.get_ref();
                    match by_name(VARIABLES, n) {
                        Some(v)
                            if matches!(v.kind, Kind::StringSetting { .. })
                                && v.causality == Causality::Parameter => {}
                        _ => {
                            return Err(at(
                                name.span(),
                                format!(
                                "`{n}` is not a String parameter of ShiftRobot (text is for those)"
                            ),
                            ))
                        }
                    }
                    // the plate: a CSV file relative to the study file
                    let text = if n == "detent_profile" {
                        let base = std::path::Path::new(file)
                            .parent()
                            .unwrap_or(std::path::Path::new("."));
                        let full = base.join(t);
                        std::fs::canonicalize(&full)
                            .map_err(|e| {
                                at(value.span(), format!("{n} `{}`: {e}", full.display()))
                            })?
                            .display()
                            .to_string()
                    } else {
                        t.clone()
                    };
                    fixed_text.push((n.clone(), text));
                    continue;
                }
            };
            fixed.push((name.get_ref().clone(), v));
        }
        let mut grid = Vec::new();
        let mut points: u64 = 1;
        for (name, spec) in &parsed.grid {
            let n = name.get_ref();
            if n == BLOCK_AXIS && shock.is_some() {
                return Err(at(
                    name.span(),
                    format!("`{BLOCK_AXIS}` places the limit block in a process; a shock study has none"),
                ));
            }
            if n == "phi0" && shock.is_some() {
                return Err(at(
                    name.span(),
                    "a shock study starts the lever in its gear's notch: `phi0` does not apply"
                        .into(),
                ));
            }
            if n != BLOCK_AXIS {
                real_parameter(n).map_err(|m| {
                    at(
                        name.span(),
                        format!("{m}; or `{BLOCK_AXIS}` for the block's position"),
                    )
                })?;
            }
            let values = match spec.get_ref() {
                AxisSpec::Range { from, to, step } => {
                    if !(from.is_finite() && to.is_finite() && step.is_finite())
                        || *step <= 0.0
                        || to < from
                    {
                        return Err(at(spec.span(), format!("{n}: the range needs finite from <= to and step > 0 (from = {from}, to = {to}, step = {step})")));
                    }
                    range_values(*from, *to, *step).map_err(|count| {
                        at(
                            spec.span(),
                            format!(
                                "{n}: {} grid values is more than a million",
                                crate::number::format_real(count)
                            ),
                        )
                    })?
                }
                AxisSpec::List(v) if !v.is_empty() && v.iter().all(|x| x.is_finite()) => v.clone(),
                AxisSpec::List(_) => {
                    return Err(at(
                        spec.span(),
                        format!("{n}: the list needs at least one finite value"),
                    ))
                }
            };
            // a value twice is one grid point run twice, and counted twice in its summary
            let repeat = (0..values.len()).find_map(|i| {
                values[..i]
                    .iter()
                    .position(|w| *w == values[i])
                    .map(|j| (j, i))
            });
            if let Some((first, i)) = repeat {
                return Err(at(
                    spec.span(),
                    format!(
                        "{n}: the value {} is in the grid twice (values {} and {}): give each once",
                        crate::number::format_real(values[i]),
                        first + 1,
                        i + 1
                    ),
                ));
            }
            if n != BLOCK_AXIS {
                for (i, &v) in values.iter().enumerate() {
                    within_own_range(n, v).map_err(|m| {
                        at(
                            spec.span(),
                            format!("{n}: value {} of the grid: {m}", i + 1),
                        )
                    })?;
                }
            }
            if fixed.iter().any(|f| f.0 == *n) {
                return Err(at(
                    name.span(),
                    format!("`{n}` is both fixed and swept: the grid's values would replace the fixed one"),
                ));
            }
            points = points.saturating_mul(values.len() as u64);
            grid.push(Axis {
                name: n.clone(),
                values,
            });
        }
        if points.saturating_mul(samples as u64) > MAX_RUNS {
            return Err(at(
                h.samples.span(),
                format!(
                    "{points} grid points times {samples} samples is more than {MAX_RUNS} runs (each is held in memory until the results are written, about 500 bytes a run)"
                ),
            ));
        }
        // the grid's lever angles place the block by setting its joint angle in every run
        if parsed.grid.keys().any(|k| k.get_ref() == BLOCK_AXIS) {
            let names = parsed.fixed.keys().chain(parsed.grid.keys());
            if let Some(k) = names
                .chain(parsed.uncertain.keys())
                .find(|k| k.get_ref() == "limit_block_joint_angle")
            {
                return Err(at(
                    k.span(),
                    format!("`limit_block_joint_angle` and `{BLOCK_AXIS}` both place the limit block: the grid's lever angles would replace the joint angle; give one"),
                ));
            }
        }
        let mut uncertain = Vec::new();
        for (name, spec) in &parsed.uncertain {
            let n = name.get_ref();
            real_parameter(n).map_err(|m| at(name.span(), m))?;
            if grid.iter().any(|a| a.name == *n) {
                return Err(at(
                    name.span(),
                    format!("`{n}` is both swept and uncertain"),
                ));
            }
            let d = spec.get_ref();
            if n == "phi0" && shock.is_some() {
                return Err(at(
                    name.span(),
                    "a shock study starts the lever in its gear's notch: `phi0` does not apply"
                        .into(),
                ));
            }
            if d.mean.is_none() && n != "phi0" && !fixed.iter().any(|f| f.0 == *n) {
                nominal_means.push(n.clone());
            }
            let centre = d.mean.unwrap_or_else(|| {
                if let (Some(p), "phi0") = (process, n.as_str()) {
                    p.phi0()
                } else {
                    fixed
                        .iter()
                        .find(|f| f.0 == *n)
                        .map(|f| f.1)
                        .unwrap_or_else(|| nominal(n))
                }
            });
            let bad = |m: String| at(spec.span(), format!("{n}: {m}"));
            let finite = |v: Option<f64>| v.filter(|x| x.is_finite());
            let dist = match d.distribution.as_str() {
                "normal" => {
                    if d.low.is_some() || d.high.is_some() {
                        return Err(bad("a normal distribution takes mean and std; for bounds use truncated_normal".into()));
                    }
                    let std = finite(d.std)
                        .filter(|s| *s > 0.0)
                        .ok_or_else(|| bad("std must be finite and > 0".into()))?;
                    Distribution::Normal { mean: centre, std }
                }
                "uniform" => {
                    if d.mean.is_some() || d.std.is_some() {
                        return Err(bad("a uniform distribution takes low and high only".into()));
                    }
                    match (finite(d.low), finite(d.high)) {
                        (Some(low), Some(high)) if low < high => {
                            Distribution::Uniform { low, high }
                        }
                        _ => {
                            return Err(
                                bad("a uniform distribution needs finite low < high".into()),
                            )
                        }
                    }
                }
                "truncated_normal" => {
                    let std = finite(d.std)
                        .filter(|s| *s > 0.0)
                        .ok_or_else(|| bad("std must be finite and > 0".into()))?;
                    match (finite(d.low), finite(d.high)) {
                        (Some(low), Some(high)) if low < high && (low..=high).contains(&centre) => {
                            Distribution::TruncatedNormal {
                                mean: centre,
                                std,
                                low,
                                high,
                            }
                        }
                        _ => {
                            return Err(bad(format!(
                            "a truncated normal needs finite low < high around its mean {centre}"
                        )))
                        }
                    }
                }
                other => {
                    return Err(bad(format!(
                        "unknown distribution `{other}` (normal, uniform, truncated_normal)"
                    )))
                }
            };
            // a bounded distribution draws up to its bounds, so every draw must be a value; a
            // mean outside the range would have most draws fail (a uniform has none, refused above)
            if let Distribution::Uniform { low, high }
            | Distribution::TruncatedNormal { low, high, .. } = dist
            {
                for (bound, v) in [("low", low), ("high", high)] {
                    within_own_range(n, v).map_err(|m| bad(format!("its {bound} bound: {m}")))?;
                }
            }
            if let Some(mean) = d.mean {
                if !mean.is_finite() {
                    return Err(bad(format!("its mean {mean} must be finite")));
                }
                within_own_range(n, mean).map_err(|m| bad(format!("its mean: {m}")))?;
            }
            uncertain.push((n.clone(), dist));
        }
        if shock.is_some() {
            let set = fixed
                .iter()
                .map(|f| f.0.as_str())
                .chain(grid.iter().map(|a: &Axis| a.name.as_str()))
                .chain(uncertain.iter().map(|u| u.0.as_str()));
            if let Some(n) = set.into_iter().find(|n| BASE_INPUTS.contains(n)) {
                return Err(format!(
                    "{file}: `{n}`: a shock study's base acceleration is its [study.shock] pulse"
                ));
            }
        }
        let mut base = Settings::default();
        if let Some(p) = process {
            base.config.phi0 = p.phi0();
        }
        apply_text(&mut base, &fixed_text);
        Ok(Study {
            base,
            name: h.name.clone().unwrap_or_else(|| file.to_string()),
            process,
            shock,
            samples: samples as usize,
            seed: h.seed,
            outcomes,
            t_end,
            fixed,
            grid,
            uncertain,
            nominal_means,
            fixed_text,
        })
    }

    /// The study on the command line's settings (a shifter file, the plate, measurement noise,
    /// gear depth, tolerances): every run starts from `base`, at the process's start angle, and
    /// an uncertain parameter without a `mean` is centred on `base`'s value. Errors name the
    /// parameter whose value leaves its truncated normal's bounds.
    pub fn on(mut self, mut base: Settings) -> Result<Study, String> {
        if let Some(p) = self.process {
            base.config.phi0 = p.phi0();
        }
        for (name, _) in &self.fixed_text {
            let differs = by_name(VARIABLES, name)
                .is_some_and(|v| !v.same_setting(&base, &Settings::default()));
            if differs {
                return Err(format!(
                    "the study fixes `{name}` and so does the command line (--shifter or --profile): give it once"
                ));
            }
        }
        apply_text(&mut base, &self.fixed_text);
        for (name, dist) in &mut self.uncertain {
            if !self.nominal_means.contains(name) {
                continue;
            }
            let value = match by_name(VARIABLES, name).map(|v| v.kind) {
                Some(Kind::RealSetting { get, .. }) => get(&base),
                _ => continue,
            };
            match dist {
                Distribution::Normal { mean, .. } => *mean = value,
                Distribution::TruncatedNormal {
                    mean, low, high, ..
                } => {
                    if !(*low..=*high).contains(&value) {
                        return Err(format!(
                            "{name} = {value} lies outside its truncated normal's [{low}, {high}]"
                        ));
                    }
                    *mean = value;
                }
                Distribution::Uniform { .. } => {}
            }
        }
        self.base = base;
        Ok(self)
    }

    /// Number of grid points (1 without a grid).
    pub fn grid_points(&self) -> usize {
        self.grid.iter().map(|a| a.values.len()).product()
    }

    /// The values of every axis at grid point `g` (the last axis varies fastest).
    pub fn grid_values(&self, mut g: usize) -> Vec<f64> {
        let mut out = vec![0.0; self.grid.len()];
        for (k, axis) in self.grid.iter().enumerate().rev() {
            out[k] = axis.values[g % axis.values.len()];
            g /= axis.values.len();
        }
        out
    }
}

impl Distribution {
    /// Draw from the distribution with `rng` (the truncated normal by rejection, which the
    /// bounds around the mean keep efficient for bounds of a standard deviation or more).
    pub fn sample(&self, rng: &mut crate::random::Random) -> f64 {
        match *self {
            Distribution::Normal { mean, std } => mean + std * rng.normal(),
            Distribution::Uniform { low, high } => low + (high - low) * rng.uniform(),
            Distribution::TruncatedNormal {
                mean,
                std,
                low,
                high,
            } => {
                for _ in 0..10_000 {
                    let x = mean + std * rng.normal();
                    if (low..=high).contains(&x) {
                        return x;
                    }
                }
                // bounds far inside one standard deviation: uniform is the limit
                low + (high - low) * rng.uniform()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
[study]
process = "ND"
samples = 10
seed = 7

[grid]
limit_block_lever_angle_deg = { from = 71.0, to = 72.0, step = 0.5 }

[uncertain]
detent_k = { distribution = "normal", std = 300.0 }
mu = { distribution = "uniform", low = 0.13, high = 0.17 }
restitution = { distribution = "truncated_normal", std = 0.05, low = 0.45, high = 0.65 }
"#;

    #[test]
    fn a_fixed_string_must_be_a_string_parameter_and_a_fixed_plate_must_exist() {
        let e = Study::parse(
            "[study]\nprocess = \"ND\"\nsamples = 1\nseed = 1\n[fixed]\nmu = \"high\"\n",
            "/tmp/s.toml",
        )
        .unwrap_err();
        assert!(e.contains(":6: `mu` is not a String parameter"), "{e}");
        let e = Study::parse("[study]\nprocess = \"ND\"\nsamples = 1\nseed = 1\n[fixed]\ndetent_profile = \"nowhere.csv\"\n", "/tmp/s.toml")
            .unwrap_err();
        assert!(e.contains(":6: detent_profile `/tmp/nowhere.csv`"), "{e}");
    }

    #[test]
    fn a_study_on_another_shifter_centres_its_nominal_means_on_that_shifters_values() {
        let mut base = Settings::default();
        base.detent.k = 13_500.0;
        base.detent.restitution = 0.6;
        let s = Study::parse(GOOD, "s.toml")
            .unwrap()
            .on(base.clone())
            .unwrap();
        assert_eq!(
            s.uncertain[0].1,
            Distribution::Normal {
                mean: 13_500.0,
                std: 300.0
            }
        );
        assert!(
            matches!(s.uncertain[2].1, Distribution::TruncatedNormal { mean, .. } if mean == 0.6)
        );
        // a value outside a truncated normal's bounds is refused by name
        base.detent.restitution = 0.7;
        let e = Study::parse(GOOD, "s.toml").unwrap().on(base).unwrap_err();
        assert!(e.starts_with("restitution = 0.7 lies outside"), "{e}");
    }

    #[test]
    fn a_study_file_parses_with_nominal_means_and_the_grid() {
        let s = Study::parse(GOOD, "s.toml").unwrap();
        assert_eq!(s.grid_points(), 3);
        assert_eq!(s.grid[0].values, [71.0, 71.5, 72.0]);
        assert_eq!(
            s.uncertain[0],
            (
                "detent_k".into(),
                Distribution::Normal {
                    mean: 12700.0,
                    std: 300.0
                }
            )
        );
        assert_eq!(s.outcomes.len(), OUTCOMES.len());
    }

    fn refused(edit: (&str, &str)) -> String {
        Study::parse(&GOOD.replace(edit.0, edit.1), "s.toml").unwrap_err()
    }

    #[test]
    fn bad_names_ranges_and_distributions_are_refused_with_their_line() {
        let e = refused(("detent_k =", "detent_kk ="));
        assert!(
            e.starts_with("s.toml:11:") && e.contains("detent_kk"),
            "{e}"
        );
        let e = refused(("from = 71.0, to = 72.0", "from = 72.0, to = 71.0"));
        assert!(e.starts_with("s.toml:8:") && e.contains("range"), "{e}");
        let e = refused((
            "\"uniform\", low = 0.13, high = 0.17",
            "\"uniform\", low = 0.17, high = 0.13",
        ));
        assert!(
            e.starts_with("s.toml:12:") && e.contains("low < high"),
            "{e}"
        );
        let e = refused(("\"normal\", std = 300.0", "\"lognormal\", std = 300.0"));
        assert!(
            e.starts_with("s.toml:11:") && e.contains("unknown distribution"),
            "{e}"
        );
        let e = refused(("std = 300.0", "std = -1.0"));
        assert!(e.starts_with("s.toml:11:") && e.contains("std"), "{e}");
        let e = refused(("process = \"ND\"", "process = \"NX\""));
        assert!(e.starts_with("s.toml:3:"), "{e}");
        let e = refused(("seed = 7", "seed = 7\ncolour = 3"));
        assert!(e.starts_with("s.toml:6:") && e.contains("colour"), "{e}");
        let e = refused(("samples = 10", "samples = 0"));
        assert!(e.starts_with("s.toml:4:"), "{e}");
        let e = refused(("limit_block_lever_angle_deg", "gear"));
        assert!(
            e.starts_with("s.toml:8:") && e.contains("not a real parameter"),
            "{e}"
        );
    }

    #[test]
    fn a_value_outside_its_parameters_range_is_refused_at_its_line_before_any_run() {
        // a grid value, a fixed value, a bound of a bounded distribution or a mean outside the
        // model's range would fail in every run that has it, or in most
        for (edit, says) in [
            (
                ("[uncertain]\n", "base_ax = [1.0, 2e4]\n[uncertain]\n"),
                "s.toml:10: base_ax: value 2 of the grid: parameter base_ax = 20000 is invalid: it must be within [-10000, 10000]",
            ),
            (
                ("[grid]\n", "[fixed]\nl1 = -0.3\n[grid]\n"),
                "s.toml:8: parameter l1 = -0.3 is invalid",
            ),
            (
                ("low = 0.13", "low = -0.01"),
                "s.toml:12: mu: its low bound: parameter mu = -0.01 is invalid: it must be finite and >= 0",
            ),
            (
                ("std = 300.0", "mean = -1.0, std = 300.0"),
                "s.toml:11: detent_k: its mean: parameter detent_k = -1 is invalid",
            ),
            (
                ("std = 300.0", "mean = nan, std = 300.0"),
                "s.toml:11: detent_k: its mean NaN must be finite",
            ),
            (
                ("high = 0.65", "high = 1.5"),
                "s.toml:13: restitution: its high bound: parameter restitution = 1.5 is invalid",
            ),
            // a uniform has no mean: that is what it is told, whatever the mean's value
            (
                ("low = 0.13, high = 0.17", "low = 0.13, high = 0.17, mean = -1.0"),
                "s.toml:12: mu: a uniform distribution takes low and high only",
            ),
        ] {
            let e = refused(edit);
            assert!(e.starts_with(says), "{edit:?}: {e}");
        }
        // at the edge of the range is a value
        let edge = GOOD.replace("[uncertain]\n", "base_ax = [-1e4, 1e4]\n[uncertain]\n");
        assert_eq!(
            Study::parse(&edge, "s.toml").unwrap().grid[0].values,
            [-1e4, 1e4]
        );
    }

    #[test]
    fn a_study_of_more_runs_than_memory_holds_is_refused_at_its_samples_line() {
        // GOOD's grid has 3 points: 3 times 3,333,334 samples is one run past the limit
        let e = refused(("samples = 10", "samples = 3333334"));
        assert!(
            e.starts_with("s.toml:4: 3 grid points times 3333334 samples is more than 10000000 runs (each is held in memory"),
            "{e}"
        );
        let at_limit = GOOD
            .replace("samples = 10", "samples = 2000000")
            .replace("step = 0.5", "step = 0.25");
        let s = Study::parse(&at_limit, "s.toml").unwrap();
        assert_eq!(s.grid_points() * s.samples, MAX_RUNS as usize);
    }

    #[test]
    fn a_grid_value_twice_or_a_parameter_given_two_ways_is_refused_with_its_line() {
        // a value twice would be one grid point run and summarized twice
        let e = refused((
            "{ from = 71.0, to = 72.0, step = 0.5 }",
            "[71.0, 71.5, 71.0]",
        ));
        assert!(
            e.starts_with("s.toml:8: limit_block_lever_angle_deg: the value 71 is in the grid twice (values 1 and 3)"),
            "{e}"
        );
        // a swept value would replace the fixed one
        let e = refused((
            "[grid]\n",
            "[fixed]\nmu = 0.15\n[grid]\nmu = [0.14, 0.16]\n",
        ));
        assert!(
            e.starts_with("s.toml:10: `mu` is both fixed and swept"),
            "{e}"
        );
        // the grid's lever angles set the block's joint angle in every run: a joint angle fixed,
        // swept or uncertain beside them would be replaced
        for (table, entry) in [
            ("[fixed]", "limit_block_joint_angle = 3.3"),
            ("[grid]", "limit_block_joint_angle = [3.3, 3.31]"),
            (
                "[uncertain]",
                "limit_block_joint_angle = { distribution = \"normal\", mean = 3.3, std = 0.01 }",
            ),
        ] {
            let e = if table == "[fixed]" {
                refused(("[grid]\n", &format!("[fixed]\n{entry}\n[grid]\n")))
            } else {
                refused((&format!("{table}\n"), &format!("{table}\n{entry}\n")))
            };
            assert!(
                e.contains("`limit_block_joint_angle` and `limit_block_lever_angle_deg` both place the limit block"),
                "{table}: {e}"
            );
        }
        // a fixed value centring an uncertain one stays a feature
        let s = Study::parse(
            &GOOD.replace("[grid]\n", "[fixed]\nmu = 0.15\n[grid]\n"),
            "s.toml",
        )
        .unwrap();
        assert!(s.fixed.iter().any(|f| f.0 == "mu"));
    }
}
