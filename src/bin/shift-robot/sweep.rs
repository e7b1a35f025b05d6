//! `shift-robot sweep-limit`: ND with the limit block at a range or list of lever angles (the
//! paper's Fig. 11), and the best position.

use crate::common::*;
use crate::plot;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use shift_robot::model::scenario::{self, Process, SweepRow};
use shift_robot::model::Config;
use shift_robot::physics::{Detent, DEG};
use std::path::PathBuf;
use std::sync::Arc;

// A passive process (ND by default) with the limit block at a range or list of lever angles
// (the paper's Fig. 11).
#[derive(Args)]
pub struct SweepArgs {
    /// The process to sweep: PR, RN, ND or DS.
    #[arg(long, default_value = "ND", value_parser = parse_process, conflicts_with = "phi0")]
    pub process: Process,
    /// The process's start angle (deg) instead of --process.
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub phi0: Option<f64>,
    /// Lever angles (deg), comma separated, instead of --from/--to/--step.
    #[arg(long, value_delimiter = ',', value_parser = finite, conflicts_with_all = ["from", "to", "step"], allow_hyphen_values = true)]
    pub angles: Option<Vec<f64>>,
    #[arg(long, default_value_t = 71.0, value_parser = finite, allow_hyphen_values = true)]
    pub from: f64,
    #[arg(long, default_value_t = 72.5, value_parser = finite, allow_hyphen_values = true)]
    pub to: f64,
    #[arg(long, default_value_t = 0.25, value_parser = positive, allow_hyphen_values = true)]
    pub step: f64,
    /// Write the sweep figure (Fig. 11) as PNG into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

pub fn run(cli: &Global, a: &SweepArgs) -> Result<(), String> {
    let list: Vec<f64> = match &a.angles {
        Some(angles) => {
            // a position twice would be one row twice (a study's grid refuses it alike)
            if let Some(q) = angles
                .iter()
                .enumerate()
                .find_map(|(i, q)| angles[..i].contains(q).then_some(q))
            {
                return Err(format!("--angles lists {q} deg twice: give each once"));
            }
            angles.clone()
        }
        None => {
            if a.to < a.from {
                return Err(format!("--to {} is below --from {}", a.to, a.from));
            }
            shift_robot::study::range_values(a.from, a.to, a.step).map_err(|count| {
                use shift_robot::number::format_real;
                format!(
                    "--from {} --to {} --step {} is {} positions, more than a million",
                    format_real(a.from),
                    format_real(a.to),
                    format_real(a.step),
                    format_real(count)
                )
            })?
        }
    };
    let phi0 = a.phi0.map(|d| d * DEG).unwrap_or_else(|| a.process.phi0());
    let name = match a.phi0 {
        Some(d) => format!("The process from phi0 = {d} deg"),
        None => a.process.name().to_string(),
    };
    sweep(
        cli,
        &cli.config()?,
        cli.detent()?,
        (phi0, &name),
        &list,
        a.plot.as_ref(),
    )
}

#[derive(Serialize)]
struct SweepReport<'a> {
    rows: &'a [SweepRow],
    best_lever_angle_deg: Option<f64>,
}

fn sweep(
    cli: &Global,
    base: &Config,
    detent: Arc<Detent>,
    (phi0, process): (f64, &str),
    angles: &[f64],
    plot: Option<&PathBuf>,
) -> Result<(), String> {
    let target = &detent.gears[detent.target_gear(phi0)].name;
    let bar = ProgressBar::new(angles.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} block positions")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let qs: Vec<f64> = angles.iter().map(|a| a * DEG).collect();
    // phi0 and every position are checked before the first run
    let rows = scenario::sweep_limit_from(base, detent.clone(), phi0, &qs, || bar.inc(1))
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let best = scenario::best_position(&rows);
    if cli.json {
        print_json(&SweepReport {
            rows: &rows,
            best_lever_angle_deg: best.map(|b| b.lever_angle_deg),
        })?;
    } else {
        out!("{process} with the limit block (Fig. 11): lever angle and joint angle of the block (deg), impacts on it, secondary collision, settle time (s), final gear");
        out!(
            "{:>8} {:>9} {:>7} {:>9} {:>9} {:>5} {:>9}",
            "lever",
            "joint",
            "impacts",
            "secondary",
            "settle",
            "gear",
            "final"
        );
        for r in &rows {
            out!(
                "{:>8.3} {:>9.3} {:>7} {:>9} {:>9.4} {:>5} {:>9.3}",
                r.lever_angle_deg,
                r.joint_angle_deg,
                r.outcome.limit_hits,
                if r.secondary_collision { "yes" } else { "no" },
                r.outcome.settle_time,
                r.outcome.final_gear,
                r.outcome.final_angle_deg
            );
        }
        match best {
            Some(b) => out!("best position (closest to {target} without secondary collision): lever {:.3} deg, joint {:.3} deg", b.lever_angle_deg, b.joint_angle_deg),
            None => out!("no position in the sweep is hit once and settles in {target}"),
        }
    }
    if let Some(dir) = plot {
        let mut series = Vec::new();
        for r in &rows {
            let cfg = Config {
                phi0,
                limit_block_enabled: true,
                limit_block_joint_angle: r.joint_angle_deg * DEG,
                ..base.clone()
            };
            let mut pts = Vec::new();
            scenario::run_passive(&cfg, detent.clone(), 1.0, 1e-3, |o| pts.push(*o))
                .map_err(|e| e.to_string())?;
            series.push((r.lever_angle_deg, pts));
        }
        let f = plot::sweep_figure(dir, &series, &detent)?;
        eprintln!("wrote {}", f.display());
    }
    Ok(())
}
