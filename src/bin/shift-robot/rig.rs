//! `shift-robot rig`: the rig's test sequence (P to S) with the rig controller coupled
//! in-process, one row per shift.

use crate::common::*;
use crate::plot;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use shift_robot::model::scenario::{self, Process};
use shift_robot::model::Config;
use shift_robot::number::format_converted;
use shift_robot::physics::{Detent, DEG};
use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;

// The rig's test sequence (P to S) with the rig controller coupled in-process: one row per
// shift (released at, peak effort, shift displacement, gear reached, gear-skip, settle time).
#[derive(Args)]
pub struct RigArgs {
    /// Limit block at this lever angle (deg) in the process of --limit-process (ND by default),
    /// as in sweep-limit.
    #[arg(long, value_parser = finite, conflicts_with = "limit_joint_angle", allow_hyphen_values = true)]
    pub limit_lever_angle: Option<f64>,
    /// The process whose start --limit-lever-angle is for: PR, RN, ND or DS.
    #[arg(long, value_parser = parse_process, requires = "limit_lever_angle", conflicts_with_all = ["limit_phi0", "limit_joint_angle"])]
    pub limit_process: Option<Process>,
    /// The start angle (deg) --limit-lever-angle is for, instead of --limit-process.
    #[arg(long, value_parser = finite, requires = "limit_lever_angle", conflicts_with = "limit_joint_angle", allow_hyphen_values = true)]
    pub limit_phi0: Option<f64>,
    /// Limit block at this passive-joint angle (deg).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub limit_joint_angle: Option<f64>,
    /// Gears in the order they are shifted, each the next toward S.
    #[arg(long, default_value = "PRNDS")]
    pub shift_order: String,
    /// Communication step between controller and robot (s): 1e-9 s or more, and at most 10
    /// million steps to --t-max (each is kept for the figures, the report and the CSV).
    #[arg(long, default_value_t = 1e-3, value_parser = positive, allow_hyphen_values = true)]
    pub step: f64,
    /// X slider speed limit (mm/s).
    #[arg(long, default_value_t = 40.0, value_parser = positive, allow_hyphen_values = true)]
    pub slider_speed: f64,
    /// Each push ends this far past its crest (deg) if the release rule has not fired by then
    /// (RigController's overtravel).
    #[arg(long, default_value_t = 2.0, value_parser = positive, allow_hyphen_values = true)]
    pub overtravel: f64,
    /// Release when robot_torque rises above this (N m) after the rod met resistance.
    #[arg(long, default_value_t = 0.1, value_parser = finite, allow_hyphen_values = true)]
    pub release_torque: f64,
    /// X slider acceleration limit, mm/s² (RigController's slider_accel).
    #[arg(long, default_value_t = 1000.0, value_parser = positive, allow_hyphen_values = true)]
    pub slider_accel: f64,
    /// The lever is at rest when its measured speed stays below this (deg/s) for --hold-time
    /// (RigController's rest_speed).
    #[arg(long, default_value_t = 0.2, value_parser = positive, allow_hyphen_values = true)]
    pub rest_speed: f64,
    /// How long the lever's speed stays below --rest-speed for rest (s) (RigController's
    /// hold_time).
    #[arg(long, default_value_t = 0.05, value_parser = positive, allow_hyphen_values = true)]
    pub hold_time: f64,
    /// Pause with the actuators locked before each push (s) (RigController's dwell).
    #[arg(long, default_value_t = 0.1, value_parser = finite, allow_hyphen_values = true)]
    pub dwell: f64,
    /// Longest time a phase may take (s) before the sequence stops with a fault: a slow push
    /// needs a larger one (RigController's timeout).
    #[arg(long, default_value_t = 5.0, value_parser = positive, allow_hyphen_values = true)]
    pub timeout: f64,
    /// Longest simulated time (s).
    #[arg(long, default_value_t = 30.0, value_parser = positive, allow_hyphen_values = true)]
    pub t_max: f64,
    /// Write the time series of robot and controller at every communication point (CSV).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write PNG figures (effort against lever angle per shift, lever angle against time).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Judge every shift against this spec (TOML: [shift.<PR|RN|ND|DS|all>] limits); with
    /// --report, the characteristic's transitions too, as the report does. Exit status 3 when
    /// some metric FAILS (the output is written all the same).
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
    /// Write the test report, DIR/report.html (one self-contained file with its figures).
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
}

/// The command's verdict against its `--spec` (None without one): the exit status says it.
pub fn run(cli: &Global, a: &RigArgs) -> Result<Option<bool>, String> {
    rig(cli, &cli.settings()?, cli.detent()?, a)
}

/// One shift of the rig's report, for `--json` (and read back by `report`).
#[derive(Serialize, serde::Deserialize)]
pub struct ShiftRow {
    pub from: String,
    pub to: String,
    pub released_at_deg: f64,
    /// When the passive run began (s); a recording that lacks it (RigController.fmu's slots)
    /// reads null.
    #[serde(default)]
    pub release_time_s: Option<f64>,
    pub peak_effort_nm: f64,
    pub shift_displacement_deg: f64,
    pub rest_angle_deg: f64,
    pub gear_reached: String,
    pub gear_skip: bool,
    /// At rest before the target gear: the lever fell back or stayed.
    pub fall_back: bool,
    pub settle_time_s: f64,
}

/// The rig's report, for `--json`: the shifts, and how the sequence ended ("done",
/// "gear-skip", "fault" or "t-max") in the words of the text output.
#[derive(Serialize)]
struct RigReport<'a> {
    shifts: &'a [ShiftRow],
    ended: &'static str,
    summary: &'a str,
    /// Every judged metric (with --spec), and whether all passed (null without it).
    checks: Vec<shift_robot::model::quality::Check>,
    pass: Option<bool>,
    /// The robot's and the controller's parameters as the sequence ran, where they differ from
    /// the FMUs' start values (by the names the FMUs give them), and the communication step:
    /// what a recording's rig.json holds, and `report DIR` reads back.
    robot_parameters: crate::recorded::Parameters,
    controller_parameters: crate::recorded::Parameters,
    communication_step_s: f64,
}

/// One run of the rig's sequence: its shifts, its time series and how it ended.
pub struct RigRun {
    pub rows: Vec<ShiftRow>,
    pub samples: Vec<shift_robot::rig::system::RigSample>,
    pub ended: &'static str,
    pub summary: String,
    /// The limit block's joint angle (rad), if fitted.
    pub limit: Option<f64>,
    /// The robot's configuration as it ran: starting in the first gear's notch, with the limit
    /// block if fitted.
    pub robot: Config,
    /// The controller's parameters as it ran.
    pub controller: shift_robot::rig::RigParams,
    /// The communication step (s).
    pub step: f64,
}

/// The rig's options at their defaults (as `shift-robot rig` with none given).
pub fn default_args() -> RigArgs {
    use clap::{Args, FromArgMatches};
    let cmd = RigArgs::augment_args(clap::Command::new("rig"));
    RigArgs::from_arg_matches(&cmd.get_matches_from(["rig"])).expect("the defaults parse")
}

/// The sequence of `a` for the shifter `shifter` (its settings, the tolerances' included) on
/// `detent`, judged, reported and printed.
fn rig(
    cli: &Global,
    shifter: &shift_robot::model::Settings,
    detent: Arc<Detent>,
    a: &RigArgs,
) -> Result<Option<bool>, String> {
    use crate::characteristic::{load_spec, Judged};
    let judged = if a.report.is_some() {
        Judged::Both
    } else {
        Judged::Shifts
    };
    let spec = load_spec(a.spec.as_deref(), judged)?;
    let run = run_sequence(&shifter.config, detent.clone(), a)?;
    report_and_print(cli, shifter, detent, a, spec.as_ref(), &run)
}

/// Run the sequence `a` describes.
pub fn run_sequence(base: &Config, detent: Arc<Detent>, a: &RigArgs) -> Result<RigRun, String> {
    use shift_robot::rig::{system, RigController, Stage, GEARS};
    // every communication point is kept, for the figures, the report and the CSV
    series_interval(("--step", a.step), ("--t-max", a.t_max))?;
    let params = controller(a, base, &detent)?;
    let limit = match (a.limit_lever_angle, a.limit_joint_angle) {
        (Some(q), _) => Some(
            scenario::limit_block_for_lever(
                base,
                &detent,
                a.limit_phi0
                    .map(|d| d * DEG)
                    .unwrap_or_else(|| a.limit_process.unwrap_or(Process::ND).phi0()),
                q * DEG,
            )
            .map_err(|e| e.to_string())?,
        ),
        (None, Some(j)) => Some(j * DEG),
        (None, None) => None,
    };
    let first = params.shifts()?[0].0;
    let mut robot = system::robot_at_start(base, detent.clone(), first, limit)?;
    let mut ctrl = RigController::new(params.clone(), 0.0, robot.outputs().phi1)?;
    let bar = ProgressBar::new(ctrl.shifts().len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} shifts")
            .map_err(|e| e.to_string())?,
    );
    bar.set_message("rig");
    let mut samples = Vec::new();
    let mut done = 0;
    system::run(&mut robot, &mut ctrl, a.step, a.t_max, |s| {
        samples.push(*s);
        if s.shift > done {
            done = s.shift;
            bar.set_position(done as u64);
        }
    })
    .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    if let Some(w) = ctrl.take_message() {
        eprintln!("shift-robot: warning: {w}");
    }
    let rows: Vec<ShiftRow> = ctrl
        .records
        .iter()
        .map(|r| ShiftRow {
            from: GEARS[r.from].to_string(),
            to: GEARS[r.to].to_string(),
            released_at_deg: r.released_at / DEG,
            release_time_s: Some(r.release_time),
            peak_effort_nm: r.peak_effort,
            shift_displacement_deg: r.displacement / DEG,
            rest_angle_deg: r.rest_angle / DEG,
            gear_reached: GEARS[r.gear_reached].to_string(),
            gear_skip: r.gear_skip,
            fall_back: r.fall_back,
            settle_time_s: r.settle_time,
        })
        .collect();
    let (ended, summary) = match ctrl.stage {
        Stage::Done if rows.len() < ctrl.shifts().len() => {
            let how = if rows.last().is_some_and(|r| r.fall_back) {
                "fall-back"
            } else {
                "gear-skip"
            };
            (how, format!(
                "The sequence ended after shift {} ({how}): the next shift would start from a gear the lever is not in.",
                rows.len()
            ))
        }
        Stage::Done => ("done", format!("All {} shifts done.", rows.len())),
        Stage::Fault => (
            "fault",
            format!(
                "The sequence stopped with a fault after {} shifts.",
                rows.len()
            ),
        ),
        _ => (
            "t-max",
            format!("The sequence did not end within --t-max {} s.", a.t_max),
        ),
    };
    Ok(RigRun {
        rows,
        samples,
        ended,
        summary,
        limit,
        robot: robot.config().clone(),
        controller: params,
        step: a.step,
    })
}

/// The controller's parameters of the options `a`, for the robot `base` on `detent`: the
/// shifter's crests, the robot's carriage height, the options' push and timing in SI.
fn controller(
    a: &RigArgs,
    base: &Config,
    detent: &Detent,
) -> Result<shift_robot::rig::RigParams, String> {
    use shift_robot::rig::RigParams;
    let params =
        RigParams {
            shift_order: a.shift_order.clone(),
            h: base.robot.h,
            crests: detent.crests.clone().try_into().map_err(|_| {
                "the rig needs a plate with the five gears P, R, N, D, S".to_string()
            })?,
            slider_speed: a.slider_speed * 1e-3,
            overtravel: a.overtravel * DEG,
            release_torque: a.release_torque,
            slider_accel: a.slider_accel * 1e-3,
            rest_speed: a.rest_speed * DEG,
            hold_time: a.hold_time,
            dwell: a.dwell,
            timeout: a.timeout,
            ..RigParams::default()
        };
    params.validate()?;
    Ok(params)
}

/// The verdict of `run` (of the shifter `shifter`) against `spec`, the report, the table or
/// JSON, the CSV and the figures `a` asks for; returns the verdict.
fn report_and_print(
    cli: &Global,
    shifter: &shift_robot::model::Settings,
    detent: Arc<Detent>,
    a: &RigArgs,
    spec: Option<&shift_robot::model::quality::Spec>,
    run: &RigRun,
) -> Result<Option<bool>, String> {
    let rows = &run.rows[..];
    // with --report, the verdict is the report's: the characteristic's transitions are judged too
    let c = match &a.report {
        Some(_) => Some(shift_robot::model::quality::characteristic(
            &shifter.config.robot,
            &detent,
        )?),
        None => None,
    };
    let checks = match (spec, &c) {
        (None, _) => Vec::new(),
        (Some(s), Some(c)) => all_checks(Some(s), c, rows),
        (Some(s), None) => shift_checks(s, rows),
    };
    let pass = crate::characteristic::verdict(
        a.spec.as_deref().zip(spec),
        &checks,
        c.as_ref().map_or(&[], |c| &c.transitions),
        Some(rows),
    )?;
    if let (Some(dir), Some(c)) = (&a.report, &c) {
        let path = write_report(
            shifter,
            &cli.profile_path()?,
            dir,
            &run.sequence(),
            c,
            &checks,
            a.spec.as_deref().zip(pass),
        )?;
        eprintln!("wrote {}", path.display());
    }
    if cli.json {
        print_json(&RigReport {
            shifts: rows,
            ended: run.ended,
            summary: &run.summary,
            checks,
            pass,
            robot_parameters: crate::recorded::changed_parameters(
                shift_robot::fmus::shift_robot::variables::VARIABLES,
                &run.sequence().robot_settings(shifter),
            ),
            controller_parameters: crate::recorded::changed_parameters(
                shift_robot::fmus::rig_controller::variables::VARIABLES,
                &shift_robot::fmus::rig_controller::RigSettings::from(run.controller.clone()),
            ),
            communication_step_s: run.step,
        })?;
    } else {
        out!(
            "Rig test sequence {} (communication step {} ms{}): one row per shift",
            a.shift_order,
            format_converted(a.step * 1e3),
            match run.limit {
                Some(j) => format!(", limit block at joint angle {:.3} deg", j / DEG),
                None => ", no limit block".into(),
            }
        );
        out!("shift  released at (deg)  peak effort (N m)  displacement (deg)  rest (deg)  gear  skip  settle (s)");
        for r in rows {
            out!(
                "{}->{}  {:>17.4}  {:>17.3}  {:>18.4}  {:>10.4}  {:>4}  {:<4}  {:>10.4}",
                r.from,
                r.to,
                r.released_at_deg,
                r.peak_effort_nm,
                r.shift_displacement_deg,
                r.rest_angle_deg,
                r.gear_reached,
                if r.gear_skip {
                    "SKIP"
                } else if r.fall_back {
                    "BACK"
                } else {
                    "-"
                },
                r.settle_time_s
            );
        }
        out!("{}", run.summary);
        crate::characteristic::print_checks(&checks, pass);
    }
    if let Some(path) = &a.csv {
        write_rig_csv(path, &run.samples)?;
        eprintln!("wrote {} ({} rows)", path.display(), run.samples.len());
    }
    if let Some(dir) = &a.plot {
        for f in plot::rig_figures(dir, &run.samples)? {
            eprintln!("wrote {}", f.display());
        }
    }
    Ok(pass)
}

/// The rig's time series: robot outputs the rig reads and the controller's commands.
fn write_rig_csv(
    path: &PathBuf,
    samples: &[shift_robot::rig::system::RigSample],
) -> Result<(), String> {
    let io = |e: std::io::Error| format!("{}: {e}", path.display());
    let f = std::fs::File::create(path).map_err(io)?;
    let mut w = std::io::BufWriter::new(f);
    writeln!(
        w,
        "time,phi1,phi1_dot,joint_angle,robot_torque,gear,x,locked,stage,shift"
    )
    .map_err(io)?;
    for s in samples {
        writeln!(
            w,
            "{:.9},{:.12e},{:.12e},{:.12e},{:.12e},{},{:.12e},{},{},{}",
            s.t,
            s.robot.phi1,
            s.robot.phi1_dot,
            s.robot.joint_angle,
            s.robot.robot_torque,
            s.robot.gear,
            s.command.x,
            s.command.locked as u8,
            s.stage as u8,
            s.shift + 1
        )
        .map_err(io)?;
    }
    w.flush().map_err(io)
}

/// What the test report shows of a rig run, natively or recorded elsewhere.
pub struct Sequence<'a> {
    pub rows: &'a [ShiftRow],
    pub summary: &'a str,
    pub samples: &'a [shift_robot::rig::system::RigSample],
    /// The robot's configuration as it ran (the shifter's settings hold the rest).
    pub robot: &'a Config,
    /// The controller's parameters as it ran, where known.
    pub controller: Option<&'a shift_robot::rig::RigParams>,
    /// The communication step (s), where known.
    pub step: Option<f64>,
}

impl Sequence<'_> {
    /// The robot's FMU settings as the sequence ran: the shifter of `shifter` with the run's
    /// robot.
    pub fn robot_settings(
        &self,
        shifter: &shift_robot::model::Settings,
    ) -> shift_robot::model::Settings {
        shift_robot::model::Settings {
            config: self.robot.clone(),
            ..shifter.clone()
        }
    }
}

impl RigRun {
    /// What the report shows of this run.
    pub fn sequence(&self) -> Sequence<'_> {
        Sequence {
            rows: &self.rows,
            summary: &self.summary,
            samples: &self.samples,
            robot: &self.robot,
            controller: Some(&self.controller),
            step: Some(self.step),
        }
    }
}

/// The test report of a rig run and a characteristic (see [`crate::report`]): the shifter of
/// `settings` with the robot as the run had it.
pub fn write_report(
    settings: &shift_robot::model::Settings,
    profile: &std::path::Path,
    dir: &std::path::Path,
    run: &Sequence,
    c: &shift_robot::model::quality::Characteristic,
    checks: &[shift_robot::model::quality::Check],
    verdict: Option<(&std::path::Path, bool)>,
) -> Result<PathBuf, String> {
    let settings = run.robot_settings(settings);
    let lines: Vec<crate::report::ShiftLine> = run
        .rows
        .iter()
        .map(|r| crate::report::ShiftLine {
            shift: format!("{}→{}", r.from, r.to),
            released_at_deg: r.released_at_deg,
            peak_effort_nm: r.peak_effort_nm,
            displacement_deg: r.shift_displacement_deg,
            rest_angle_deg: r.rest_angle_deg,
            gear: r.gear_reached.clone(),
            outcome: if r.gear_skip {
                "gear-skip"
            } else if r.fall_back {
                "fall-back"
            } else {
                "in gear"
            },
            settle_time_s: r.settle_time_s,
        })
        .collect();
    crate::report::write(
        dir,
        &crate::report::Report {
            settings: &settings,
            controller: run.controller,
            step: run.step,
            profile: profile.display().to_string(),
            shifts: &lines,
            summary: run.summary,
            samples: run.samples,
            characteristic: c,
            checks,
            verdict: verdict.map(|(p, pass)| (p.display().to_string(), pass)),
        },
    )
}

/// The spec's verdicts on a characteristic's transitions and a run's shifts (none without one).
pub fn all_checks(
    spec: Option<&shift_robot::model::quality::Spec>,
    c: &shift_robot::model::quality::Characteristic,
    rows: &[ShiftRow],
) -> Vec<shift_robot::model::quality::Check> {
    let Some(spec) = spec else {
        return Vec::new();
    };
    let mut checks = spec.judge_transitions(&c.transitions);
    checks.extend(shift_checks(spec, rows));
    checks
}

/// The spec's verdicts on every shift of a run.
fn shift_checks(
    spec: &shift_robot::model::quality::Spec,
    rows: &[ShiftRow],
) -> Vec<shift_robot::model::quality::Check> {
    rows.iter()
        .flat_map(|r| {
            spec.judge_shift(
                &r.from,
                &r.to,
                r.peak_effort_nm,
                r.shift_displacement_deg,
                r.settle_time_s,
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rigs_options_default_to_rig_controllers_start_values() {
        // `rig` with no option pushes as RigController.fmu does with its start values: only
        // the crests (and H) are the shifter's
        let detent = shift_robot::physics::load_detent(
            &shift_robot::physics::default_resources_dir().join("detent_profile.csv"),
            shift_robot::physics::DetentParams::default(),
        )
        .unwrap();
        let base = Config::default();
        let got = controller(&default_args(), &base, &detent).unwrap();
        let start = shift_robot::rig::RigParams::default();
        assert_eq!(got.crests.to_vec(), detent.crests);
        assert_eq!(got.h, base.robot.h);
        // the options' unit conversions give the start values exactly
        let same = shift_robot::rig::RigParams {
            crests: start.crests,
            ..got.clone()
        };
        assert_eq!(same, start, "every other parameter at its start value");
    }
}
