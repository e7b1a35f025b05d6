//! `shift-robot fit`: detent_k, detent_x0, mu and detent_offset from a rig's measured
//! quasi-static push, and the paper's table of the fitted model.

use crate::common::*;
use crate::plot;
use clap::Args;
use serde::Serialize;
use shift_robot::model::scenario::{self};
use shift_robot::model::Config;
use shift_robot::physics::{load_detent, Detent, DEG};
use std::path::PathBuf;
use std::sync::Arc;

// Fit detent_k, detent_x0, mu and detent_offset to a rig's measured quasi-static push
// (CSV lever_angle_deg,effort_Nm,direction), and run the paper's table on the fitted model.
#[derive(Args)]
pub struct FitArgs {
    /// The measured push: lever angle (deg), the torque the robot applies (N m, the sign of
    /// robot_torque) and the direction (-1 toward S, 1 toward P), one point per line.
    #[arg(long, value_name = "FILE")]
    pub effort: PathBuf,
    /// Write the measured against the fitted effort (PNG) into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// The measurement's noise (N m, one standard deviation): a fit whose rms residual is more
    /// than 3 times it is refused.
    #[arg(long, value_name = "SIGMA", value_parser = positive, allow_hyphen_values = true)]
    pub noise: Option<f64>,
    /// Write the fitted shifter as a shifter file (for --shifter on every command). Its plate is
    /// named relative to FILE where it lies in FILE's directory or below, else by its absolute
    /// path.
    #[arg(long, value_name = "FILE")]
    pub write_shifter: Option<PathBuf>,
}

pub fn run(cli: &Global, a: &FitArgs) -> Result<(), String> {
    let profile = cli.profile_path()?;
    fit(cli, &cli.config()?, &profile, cli.detent()?, a)
}

/// The fit's report, for `--json`: each parameter under its own (FMU) name.
#[derive(Serialize)]
struct FitReport<'a> {
    #[serde(flatten)]
    values: std::collections::BTreeMap<&'static str, f64>,
    /// The unit of each value (SI, as the FMU takes them).
    units: std::collections::BTreeMap<&'static str, &'static str>,
    std_errors: std::collections::BTreeMap<&'static str, f64>,
    held: Vec<&'static str>,
    points: usize,
    rms_residual_nm: f64,
    iterations: usize,
    /// The paper's table with the fitted detent (a run that fails says why in its cell).
    paper: Vec<PaperRow<'a>>,
}

fn fit(
    cli: &Global,
    base: &Config,
    profile: &std::path::Path,
    detent: Arc<Detent>,
    a: &FitArgs,
) -> Result<(), String> {
    use shift_robot::model::calibration::{
        check_data, check_fit, fit_detent, parse_effort, push_effort,
    };
    let (effort, plot) = (&a.effort, a.plot.as_ref());
    let text = std::fs::read_to_string(effort)
        .map_err(|e| format!("{}: cannot read: {e}", effort.display()))?;
    let data = parse_effort(&text, &effort.display().to_string())?;
    let refused = |e: String| format!("{}: {e}", effort.display());
    check_data(&data).map_err(refused)?;
    let result = fit_detent(&base.robot, &detent, detent.params, &data).map_err(refused)?;
    check_fit(&result, a.noise).map_err(refused)?;
    let fitted = Arc::new(load_detent(profile, result.params)?);
    // the fitted values can make a warning the given ones did not (a fitted detent_x0 whose
    // tenth detent_R0 is off R in P by more): said of the fitted shifter, as its file would say it
    let given: Vec<String> = detent.warnings().collect();
    for w in fitted.warnings().filter(|w| !given.contains(w)) {
        eprintln!(
            "shift-robot: warning: the fitted shifter: {}: {w}",
            profile.display()
        );
    }
    if let Some(path) = &a.write_shifter {
        let mut settings = cli.settings()?;
        settings.detent = result.params;
        let resources = shift_robot::physics::default_resources_dir();
        write_file(
            path,
            &shift_robot::fmus::shift_robot::shifter::Shifter::render(&settings, &resources, path),
        )?;
        if !cli.json {
            out!("wrote the fitted shifter to {}", path.display());
        }
    }
    // the fit stands even where the fitted shifter's paper runs fail (a lever that leaves the
    // plate): the report says so in the cell
    let table = scenario::paper_cells(base, fitted.clone());
    if cli.json {
        let paper = paper_rows(&table);
        print_json(&FitReport {
            values: result.estimates.iter().map(|e| (e.name, e.value)).collect(),
            units: [
                ("detent_k", "N/m"),
                ("detent_x0", "m"),
                ("mu", "1"),
                ("detent_offset", "rad"),
                ("rms_residual_nm", "N.m"),
            ]
            .into_iter()
            .collect(),
            std_errors: result
                .estimates
                .iter()
                .filter_map(|e| e.std_error.map(|s| (e.name, s)))
                .collect(),
            held: result.held.clone(),
            points: data.len(),
            rms_residual_nm: result.rms_residual,
            iterations: result.iterations,
            paper,
        })?;
    } else {
        out!(
            "Fit of {} points from {} ({} iterations): rms residual {:.4} N m",
            data.len(),
            effort.display(),
            result.iterations,
            result.rms_residual
        );
        for e in &result.estimates {
            let (scale, unit) = match e.name {
                "detent_offset" => (1.0 / DEG, "deg"),
                "detent_x0" => (1e3, "mm"),
                "detent_k" => (1.0, "N/m"),
                _ => (1.0, ""),
            };
            out!(
                "  {:<14} {:>12.6} {unit:<4} +- {:.6}",
                e.name,
                e.value * scale,
                e.std_error.unwrap_or(0.0) * scale
            );
        }
        for h in &result.held {
            out!("  {h:<14} held at its start value: the data do not fix it");
        }
        out!("\nThe paper's table with the fitted detent:");
        print_paper_table(&table);
    }
    if let Some(dir) = plot {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = dir.join("fit_effort_vs_lever_angle.png");
        let mut curves = Vec::new();
        for (direction, name) in [(-1.0, "toward S"), (1.0, "toward P")] {
            let measured: Vec<(f64, f64)> = data
                .iter()
                .filter(|p| p.direction == direction)
                .map(|p| (p.lever_angle / DEG, p.effort))
                .collect();
            if measured.is_empty() {
                continue;
            }
            let model: Vec<(f64, f64)> = measured
                .iter()
                .filter_map(|&(q, _)| {
                    push_effort(&base.robot, &fitted, q * DEG, direction).map(|e| (q, e))
                })
                .collect();
            curves.push(plot::Curve {
                label: Some(format!("measured, {name}")),
                points: measured,
                dots: true,
            });
            curves.push(plot::Curve {
                label: Some(format!("fitted, {name}")),
                points: model,
                dots: false,
            });
        }
        if plot::effort_chart(
            &path,
            "Measured and fitted push effort",
            "robot torque (N m)",
            &curves,
        )? {
            eprintln!("wrote {}", path.display());
        }
    }
    Ok(())
}
