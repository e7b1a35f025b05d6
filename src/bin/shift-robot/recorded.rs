//! `shift-robot report DIR`: the test report of a run recorded elsewhere, in a system tool
//! through the rig's SSPs (`scripts/shiftrig.py --report DIR` writes the files) or by this tool
//! itself. DIR holds:
//! - `rig.json`: the sequence's shifts and summary, as `shift-robot --json rig` prints them;
//! - `rig.csv`: its time series (`time,phi1,robot_torque,locked,stage,shift`, radians, N m,
//!   1-based shift; other columns are skipped), as `shift-robot rig --csv` writes it;
//! - `characteristic.csv`: the characteristic's sweep (`time,phi1,effort,stage`; the rows of
//!   stage 5, the sweep, are the curve), as ShiftCharacteristic.ssp's controller gives it.
//!
//! `rig.json` may also hold `robot_parameters`, the robot's parameter values the run had where they
//! differ from the FMU's start values (name to number, Boolean or string, as the model description
//! names them; scripts/shiftrig.py writes them from the SSP's parameter set and its own start
//! values, and `shift-robot --json rig` prints them; a relative `detent_profile` names a file of
//! DIR, where shiftrig.py copies the plate an SSP's robot carries). The report then describes that robot and
//! shifter, and the command line's shifter, plate and tolerance options cannot apply. Without them,
//! they come from those options (the shipped shifter by default).
//!
//! It may hold `controller_parameters` likewise, RigController's parameter values where they
//! differ from its start values (the crests, the push, the release), and `communication_step_s`,
//! the step between controller and robot; the report lists them. Without them, it says that the
//! recording does not name them.
//!
//! Both time series must run in time order (and `rig.csv`'s shifts in theirs), and `rig.csv`
//! must reach each shift `rig.json` reports: a recording pasted together, sorted or cut short
//! is refused with its file and line, not reported.
//!
//! The metrics of the recorded characteristic come from the same code as the quasi-static one's
//! (between the notches of that shifter), and `--spec` judges them and the shifts as `rig
//! --spec` does, printing each check and the verdict (or, with --json, the JSON). Writes
//! DIR/report.html.

use crate::common::*;
use crate::rig::{all_checks, write_report, ShiftRow};
use clap::Args;
use shift_robot::fmu::schema::{by_name, Causality, Kind, Variable};
use shift_robot::fmus::rig_controller::RigSettings;
use shift_robot::model::quality::Characteristic;
use shift_robot::model::Outputs;
use shift_robot::model::Settings;
use shift_robot::physics::{default_resources_dir, load_detent};
use shift_robot::rig::system::RigSample;
use shift_robot::rig::{Command, Stage};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

// The test report of a recorded run.
#[derive(Args)]
pub struct RecordedArgs {
    /// The directory with rig.json, rig.csv and characteristic.csv; report.html goes there.
    pub dir: PathBuf,
    /// Judge every metric and shift against this spec (TOML). Exit status 3 when some metric
    /// FAILS (the report is written all the same).
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
}

#[derive(serde::Deserialize)]
struct RecordedRig {
    shifts: Vec<ShiftRow>,
    summary: String,
    /// The robot's parameters the run had, where they differ from the FMU's start values.
    #[serde(default)]
    robot_parameters: Option<Parameters>,
    /// The controller's parameters the run had, where they differ from the FMU's start values.
    #[serde(default)]
    controller_parameters: Option<Parameters>,
    /// The communication step between controller and robot (s).
    #[serde(default)]
    communication_step_s: Option<f64>,
}

/// A recording's parameter values of one FMU, by name.
pub type Parameters = BTreeMap<String, serde_json::Value>;

/// The parameters of an FMU's variable `table` whose values in `s` differ from the start values
/// `S::default()`: what a recording holds, and [`recorded_parameters`] sets back.
pub fn changed_parameters<S: Default, O>(table: &[Variable<S, O>], s: &S) -> Parameters {
    let start = S::default();
    let mut changed = Parameters::new();
    for v in table.iter().filter(|v| v.causality == Causality::Parameter) {
        let value = match v.kind {
            Kind::RealSetting { get, .. } if get(s).to_bits() != get(&start).to_bits() => {
                serde_json::json!(get(s))
            }
            Kind::BoolSetting { get, .. } if get(s) != get(&start) => serde_json::json!(get(s)),
            Kind::StringSetting { get, .. } if get(s) != get(&start) => serde_json::json!(get(s)),
            _ => continue,
        };
        changed.insert(v.name.to_string(), value);
    }
    changed
}

/// Set a recording's `values` of `key` (`robot_parameters`, `controller_parameters`) on the
/// start values `S::default()`, each through the variable table of the FMU `model` by its name,
/// then `check` them as the FMU does (`file` names rig.json in errors).
fn recorded_parameters<S: Default, O>(
    table: &'static [Variable<S, O>],
    model: &str,
    check: impl Fn(&S) -> Result<(), String>,
    values: &Parameters,
    file: &str,
    key: &str,
) -> Result<S, String> {
    let mut s = S::default();
    for (name, v) in values {
        let bad = |what: &str| format!("{file}: {key}: `{name}` = {v} is not {what}");
        match by_name(table, name).filter(|r| r.causality == Causality::Parameter) {
            Some(r) => match r.kind {
                Kind::RealSetting { set, .. } => {
                    set(&mut s, v.as_f64().ok_or_else(|| bad("a number"))?)
                }
                Kind::BoolSetting { set, .. } => {
                    set(&mut s, v.as_bool().ok_or_else(|| bad("a Boolean"))?)
                }
                Kind::StringSetting { set, .. } => {
                    set(&mut s, v.as_str().ok_or_else(|| bad("a string"))?)
                }
                _ => return Err(bad(&format!("a parameter of {model}"))),
            },
            None => return Err(bad(&format!("a parameter of {model}"))),
        }
    }
    check(&s).map_err(|e| format!("{file}: {key}: {e}"))?;
    Ok(s)
}

fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn stage(file: &str, line: usize, v: f64) -> Result<Stage, String> {
    Stage::from_code(v).ok_or_else(|| format!("{file}:{line}: stage `{v}` is none of 0 to 5"))
}

/// The rig's time series from `rig.csv`.
fn samples(path: &Path) -> Result<Vec<RigSample>, String> {
    let file = path.display().to_string();
    let rows = shift_robot::csv_file::read(
        &read(path)?,
        &file,
        &["time", "phi1", "robot_torque", "locked", "stage", "shift"],
    )?;
    // a time series in the order it was recorded (not cut and pasted, nor sorted by a column)
    shift_robot::csv_file::increasing(&rows, &file, (0, "time"), "after")?;
    if let Some(w) = rows.windows(2).find(|w| w[1].1[5] < w[0].1[5]) {
        return Err(format!(
            "{file}:{}: shift {} comes after shift {}: the sequence's shifts run in order",
            w[1].0, w[1].1[5], w[0].1[5]
        ));
    }
    rows.into_iter()
        .map(|(line, r)| {
            if r[5] < 1.0 || r[5].fract() != 0.0 {
                return Err(format!(
                    "{file}:{line}: shift `{}` is not a 1-based count",
                    r[5]
                ));
            }
            Ok(RigSample {
                t: r[0],
                robot: Outputs {
                    time: r[0],
                    phi1: r[1],
                    robot_torque: r[2],
                    ..Outputs::default()
                },
                command: Command {
                    x: f64::NAN,
                    y: 0.0,
                    locked: r[3] != 0.0,
                },
                stage: stage(&file, line, r[4])?,
                shift: r[5] as usize - 1,
            })
        })
        .collect()
}

/// The recorded characteristic: the (lever angle, effort) of the sweep's rows.
fn sweep(path: &Path) -> Result<Vec<(f64, f64)>, String> {
    let file = path.display().to_string();
    let rows =
        shift_robot::csv_file::read(&read(path)?, &file, &["time", "phi1", "effort", "stage"])?;
    shift_robot::csv_file::increasing(&rows, &file, (0, "time"), "after")?;
    let mut points = Vec::new();
    for (line, r) in rows {
        if stage(&file, line, r[3])? == Stage::Sweep {
            points.push((r[1], r[2]));
        }
    }
    if points.is_empty() {
        return Err(format!(
            "{file}: no row of stage 5: the controller never swept (is `characteristic` true?)"
        ));
    }
    Ok(points)
}

/// The command's verdict against its `--spec` (None without one): the exit status says it.
pub fn run(cli: &Global, a: &RecordedArgs) -> Result<Option<bool>, String> {
    let json = a.dir.join("rig.json");
    let rig: RecordedRig = serde_json::from_str(&read(&json)?)
        .map_err(|e| format!("{}:{}: {e}", json.display(), e.line()))?;
    let series = a.dir.join("rig.csv");
    let samples = samples(&series)?;
    // each shift rig.json reports has its rows in the time series (a copy cut short has not)
    let recorded = samples.last().map_or(0, |s| s.shift + 1);
    if recorded < rig.shifts.len() {
        return Err(format!(
            "{}: the time series ends in shift {recorded}, where {} reports {} shifts: it is cut short",
            series.display(),
            json.display(),
            rig.shifts.len()
        ));
    }
    let (settings, profile, detent) = match &rig.robot_parameters {
        Some(values) => {
            cli.refuse_shifter_options(&format!(
                "`report {}`, whose recording names the robot's parameters ({})",
                a.dir.display(),
                json.display()
            ))?;
            let s: Settings = recorded_parameters(
                shift_robot::fmus::shift_robot::variables::VARIABLES,
                "ShiftRobot",
                |s: &Settings| s.validate().map_err(|e| e.to_string()),
                values,
                &json.display().to_string(),
                "robot_parameters",
            )?;
            // a plate the recording names by a relative path is one of its files (shiftrig.py
            // copies there the plate an SSP's robot carries in its FMU); without one, the FMU's own
            let base = if values.contains_key("detent_profile") {
                a.dir.clone()
            } else {
                default_resources_dir()
            };
            let profile = s.profile_path(&base);
            let detent = Arc::new(load_detent(&profile, s.detent)?);
            say_warnings(&profile, &detent);
            (s, profile, detent)
        }
        None => (cli.settings()?, cli.profile_path()?, cli.detent()?),
    };
    let controller = rig
        .controller_parameters
        .as_ref()
        .map(|values| {
            recorded_parameters(
                shift_robot::fmus::rig_controller::variables::VARIABLES,
                "RigController",
                |s: &RigSettings| s.params.validate(),
                values,
                &json.display().to_string(),
                "controller_parameters",
            )
        })
        .transpose()?
        .map(|s| s.params);
    if let Some(step) = rig.communication_step_s {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!(
                "{}: communication_step_s = {step} is not a time above 0",
                json.display()
            ));
        }
    }
    let c = Characteristic::from_points(sweep(&a.dir.join("characteristic.csv"))?, &detent.gears)?;
    let spec =
        crate::characteristic::load_spec(a.spec.as_deref(), crate::characteristic::Judged::Both)?;
    let checks = all_checks(spec.as_ref(), &c, &rig.shifts);
    let pass = crate::characteristic::verdict(
        a.spec.as_deref().zip(spec.as_ref()),
        &checks,
        &c.transitions,
        Some(&rig.shifts),
    )?;
    let path = write_report(
        &settings,
        &profile,
        &a.dir,
        &crate::rig::Sequence {
            rows: &rig.shifts,
            summary: &rig.summary,
            samples: &samples,
            robot: &settings.config,
            controller: controller.as_ref(),
            step: rig.communication_step_s,
        },
        &c,
        &checks,
        a.spec.as_deref().zip(pass),
    )?;
    if cli.json {
        print_json(&serde_json::json!({
            "report": path.display().to_string(),
            "transitions": c.transitions,
            "checks": checks,
            "pass": pass,
            "verdict": pass.map(|p| crate::characteristic::verdict_text(&checks, p)),
        }))?;
    } else {
        crate::characteristic::print_checks(&checks, pass);
        out!("wrote {}", path.display());
    }
    Ok(pass)
}
