//! `shift-robot simulate`: one passive process, or an active push followed by the passive
//! process, with a CSV time series and figures.

use crate::common::*;
use crate::plot;
use clap::Args;
use shift_robot::fmu::schema::{Causality, Kind};
use shift_robot::fmus::shift_robot::variables::VARIABLES;
use shift_robot::model::scenario::{self, Process};
use shift_robot::model::vehicle::BaseSignal;
use shift_robot::model::{check_phi0, Config, Outputs, MAX_BASE_ACCELERATION};
use shift_robot::physics::BaseAccel;
use shift_robot::physics::{Detent, DEG};
use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;

// One passive process, or an active push followed by the passive process. Options that cannot
// apply are refused: a push speed without a push, an output interval without a series to write,
// a push or a limit block without the robot.
#[derive(Args)]
#[command(group(clap::ArgGroup::new("series").args(["csv", "plot"]).multiple(true)))]
pub struct SimulateArgs {
    /// Shifting process (sets phi0): PR, RN, ND or DS.
    #[arg(long, value_parser = parse_process)]
    pub process: Option<Process>,
    /// Start angle (deg), instead of --process.
    #[arg(long, value_parser = finite, conflicts_with = "process", allow_hyphen_values = true)]
    pub phi0: Option<f64>,
    /// The lever alone (Eq. 11), without the robot: no push, and no limit block (it stops the
    /// robot's passive joint).
    #[arg(long, conflicts_with_all = ["push_from", "limit_lever_angle", "limit_joint_angle"])]
    pub no_robot: bool,
    /// Limit block at this lever angle (deg) for the process's phi0.
    #[arg(long, value_parser = finite, conflicts_with = "limit_joint_angle", allow_hyphen_values = true)]
    pub limit_lever_angle: Option<f64>,
    /// Limit block at this passive-joint angle (deg).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub limit_joint_angle: Option<f64>,
    /// Active push: start unlocked with the lever at this angle (deg), push to phi0, then lock.
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub push_from: Option<f64>,
    /// Push speed (deg/s) of --push-from [default: 20].
    #[arg(long, value_parser = positive, requires = "push_from", allow_hyphen_values = true)]
    pub push_speed: Option<f64>,
    /// End time (s), up to 10000 s; the run also ends when the lever settles.
    #[arg(long, default_value_t = 2.0, value_parser = end_time, allow_hyphen_values = true)]
    pub t_end: f64,
    /// Write the time series of every output to FILE (CSV).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Output interval of the CSV and the figures (s): 1e-9 s or more, and at most 10 million
    /// rows to --t-end [default: 0.001].
    #[arg(long, value_parser = positive, requires = "series", allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Write PNG figures (lever angle against time; effort against travel for a push) into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// The base's acceleration recorded in a vehicle: CSV time_s,ax_mps2,ay_mps2 (m/s² along X
    /// and Y), linear between samples and held before the first and after the last. The run
    /// goes on to --t-end.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["base_ax", "base_ay", "push_from"])]
    pub base_acceleration: Option<PathBuf>,
    /// A constant acceleration of the base along X (m/s²); the run goes on to --t-end.
    #[arg(long, value_parser = finite, conflicts_with = "push_from", allow_hyphen_values = true)]
    pub base_ax: Option<f64>,
    /// A constant acceleration of the base along Y, up (m/s²); the run goes on to --t-end.
    #[arg(long, value_parser = finite, conflicts_with = "push_from", allow_hyphen_values = true)]
    pub base_ay: Option<f64>,
}

pub fn run(cli: &Global, a: &SimulateArgs) -> Result<(), String> {
    simulate(cli, &cli.config()?, cli.detent()?, a)
}

fn simulate(
    cli: &Global,
    base: &Config,
    detent: Arc<Detent>,
    a: &SimulateArgs,
) -> Result<(), String> {
    let phi0 = match (a.phi0, a.process) {
        (Some(d), _) => d * DEG,
        (None, Some(p)) => p.phi0(),
        (None, None) => Process::PR.phi0(),
    };
    check_phi0(&detent, phi0).map_err(|e| e.to_string())?;
    let mut cfg = Config {
        phi0,
        robot_attached: !a.no_robot,
        ..base.clone()
    };
    if let Some(q) = a.limit_lever_angle {
        cfg.limit_block_enabled = true;
        cfg.limit_block_joint_angle = scenario::limit_block_for_lever(&cfg, &detent, phi0, q * DEG)
            .map_err(|e| e.to_string())?;
    }
    if let Some(th) = a.limit_joint_angle {
        if th <= 180.0 {
            return Err(format!(
                "--limit-joint-angle {th} must exceed 180 deg (the self-lock angle)"
            ));
        }
        cfg.limit_block_enabled = true;
        cfg.limit_block_joint_angle = th * DEG;
    }
    cfg.validate().map_err(|e| e.to_string())?;
    let mut samples: Vec<Outputs> = Vec::new();
    let want_series = a.csv.is_some() || a.plot.is_some();
    let dt = if want_series {
        series_interval(("--dt", a.dt.unwrap_or(1e-3)), ("--t-end", a.t_end))?
    } else {
        f64::INFINITY
    };
    let collect = |o: &Outputs| samples.push(*o);
    let outcome = match a.push_from {
        Some(from) => {
            if from * DEG <= phi0 {
                return Err(format!("--push-from {from} must be above phi0 = {:.3} deg (the push goes toward smaller angles)", phi0 / DEG));
            }
            scenario::run_push(&cfg, detent.clone(), scenario::Push { from: from * DEG, lock: phi0, speed: a.push_speed.unwrap_or(20.0) * DEG }, a.t_end, dt, collect)
        }
        None => match base_signal(a)? {
            Some(signal) => {
                scenario::run_on_base(&cfg, detent.clone(), &signal, a.t_end, dt, collect)
            }
            None => scenario::run_passive(&cfg, detent.clone(), a.t_end, dt, collect),
        },
    }
    .map_err(|e| e.to_string())?;
    if let Some(path) = &a.csv {
        write_csv(path, &samples)?;
        eprintln!("wrote {} ({} rows)", path.display(), samples.len());
    }
    if let Some(dir) = &a.plot {
        for f in plot::simulate_figures(dir, &samples, a.push_from.is_some())? {
            eprintln!("wrote {}", f.display());
        }
    }
    if cli.json {
        print_json(&outcome)
    } else {
        out!(
            "phi0 {:.3} deg, robot {}: {} in {} (target {}), final angle {:.4} deg, settle time {:.4} s, impacts: self-lock {}, limit {}, end stops {}{}",
            outcome.phi0_deg,
            if outcome.robot_attached { "attached" } else { "detached" },
            outcome.rest,
            outcome.final_gear,
            outcome.target_gear,
            outcome.final_angle_deg,
            outcome.settle_time,
            outcome.lock_hits,
            outcome.limit_hits,
            outcome.end_stop_hits,
            if outcome.gear_skip { ", GEAR-SKIP" } else { "" }
        );
        Ok(())
    }
}

/// The base acceleration the options give: a recorded one, or a constant one.
fn base_signal(a: &SimulateArgs) -> Result<Option<BaseSignal>, String> {
    if let Some(path) = &a.base_acceleration {
        return BaseSignal::load_csv(path).map(Some);
    }
    if a.base_ax.is_none() && a.base_ay.is_none() {
        return Ok(None);
    }
    let base = BaseAccel {
        ax: a.base_ax.unwrap_or(0.0),
        ay: a.base_ay.unwrap_or(0.0),
    };
    for (name, v) in [("--base-ax", base.ax), ("--base-ay", base.ay)] {
        if v.abs() > MAX_BASE_ACCELERATION {
            return Err(format!(
                "{name} {v} m/s2 is beyond {MAX_BASE_ACCELERATION} m/s2 (1000 g)"
            ));
        }
    }
    Ok(Some(BaseSignal::constant(base)))
}

/// `--t-end`: positive, and at most a study's longest `t_end`.
fn end_time(s: &str) -> Result<f64, String> {
    positive_at_most(
        s,
        (scenario::MAX_T_END, "s"),
        "the longest end time of a process, here and in a study",
    )
}

/// CSV with the time and every output of the variable table, in SI units.
fn write_csv(path: &PathBuf, samples: &[Outputs]) -> Result<(), String> {
    let f = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let outputs: Vec<_> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let mut line = String::from("time");
    for v in &outputs {
        line.push(',');
        line.push_str(v.name);
    }
    let io = |e: std::io::Error| format!("{}: {e}", path.display());
    writeln!(w, "{line}").map_err(io)?;
    for o in samples {
        line.clear();
        line.push_str(&format!("{:.9}", o.time));
        for v in &outputs {
            let cell = match v.kind {
                Kind::RealOutput(g) => format!("{:.12e}", g(o)),
                Kind::IntegerOutput(g) => g(o).to_string(),
                Kind::BoolOutput(g) => (g(o) as u8).to_string(),
                _ => unreachable!("outputs are Real, Integer or Boolean"),
            };
            line.push(',');
            line.push_str(&cell);
        }
        writeln!(w, "{line}").map_err(io)?;
    }
    w.flush().map_err(io)
}
