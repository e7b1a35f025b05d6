//! `shift-robot study`: a design study from a TOML file, natively on every core, or its plan
//! for another runner, or the summary of another runner's results.

use crate::common::*;
use crate::plot;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::num::NonZeroUsize;
use std::path::PathBuf;

// A design study (TOML): a grid of block positions or parameters under sampled tolerances,
// run on every core; writes the results table and the summary.
#[derive(Args)]
pub struct StudyArgs {
    /// The study file.
    pub file: PathBuf,
    /// Directory for runs.csv (one row per run) and summary.json of a native run.
    #[arg(long, value_name = "DIR", default_value = "out/study", conflicts_with_all = ["plan", "summarize"])]
    pub out: PathBuf,
    /// Threads of a native run (default: every core). More threads than the machine runs at
    /// once make a study no faster, and thousands of them far slower.
    #[arg(long, conflicts_with_all = ["plan", "summarize"], allow_hyphen_values = true)]
    pub threads: Option<NonZeroUsize>,
    /// Write the plan (every run's FMU parameter values) to FILE and run nothing: the input
    /// of another runner, such as scripts/study_dask.py through the FMU.
    #[arg(long, value_name = "FILE", conflicts_with = "summarize")]
    pub plan: Option<PathBuf>,
    /// Summarize a results table of this study written by another runner instead of running.
    #[arg(long, value_name = "RUNS_CSV")]
    pub summarize: Option<PathBuf>,
    /// Write the probabilities and the settle-time spread against the grid (PNG) into DIR.
    #[arg(long, value_name = "DIR", conflicts_with = "plan")]
    pub plot: Option<PathBuf>,
}

/// Only a native run reads the plate.
pub fn run(cli: &Global, a: &StudyArgs) -> Result<(), String> {
    if cli.json && a.plan.is_some() {
        return Err(
            "--json cannot apply to --plan, which writes the plan and prints no summary".into(),
        );
    }
    study(
        cli,
        &cli.profile_path()?,
        &a.file,
        &a.out,
        a.threads.map(NonZeroUsize::get),
        a.plan.as_ref(),
        a.summarize.as_ref(),
        a.plot.as_ref(),
    )
}

#[allow(clippy::too_many_arguments)]
fn study(
    cli: &Global,
    profile: &std::path::Path,
    file: &std::path::Path,
    out: &std::path::Path,
    threads: Option<usize>,
    plan_file: Option<&PathBuf>,
    summarize: Option<&PathBuf>,
    plot: Option<&PathBuf>,
) -> Result<(), String> {
    use shift_robot::study;
    // the runs start from the command line's plate, noise and tolerances, in every runner
    let spec = study::load(file)?.on(cli.settings()?)?;
    // the study's plate: the command line's, or the one its [fixed] names
    let own = spec
        .base
        .profile_path(&shift_robot::physics::default_resources_dir());
    let profile = if spec.fixed_text.iter().any(|(n, _)| n == "detent_profile") {
        own.as_path()
    } else {
        profile
    };
    let plate = shift_robot::physics::Profile::load(profile).map_err(|e| e.to_string())?;
    study::check(&spec, &plate).map_err(|e| format!("{}: {e}", file.display()))?;
    let runs = study::plan(&spec);
    if let Some(path) = plan_file {
        write_file(path, &study::plan_csv(&spec, &runs)?)?;
        eprintln!("wrote {} ({} runs)", path.display(), runs.len());
        return Ok(());
    }
    let outcomes = match summarize {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
            study::read_results(&spec, &runs, &text, &path.display().to_string())?
        }
        None => {
            // the native runner's table builds use the study's noise and depth (its base)
            let pool = thread_pool(threads)?;
            let bar = ProgressBar::new(runs.len() as u64);
            bar.set_style(
                ProgressStyle::with_template(
                    "{msg} [{bar:30}] {pos}/{len} runs, {per_sec}, eta {eta}",
                )
                .map_err(|e| e.to_string())?,
            );
            bar.set_message(format!("study on {} threads", pool.current_num_threads()));
            let outcomes = pool.install(|| study::run_native(&spec, &plate, &runs, &|| bar.inc(1)));
            bar.finish_and_clear();
            std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
            let table = out.join("runs.csv");
            write_file(&table, &study::results_csv(&spec, &runs, &outcomes))?;
            eprintln!("wrote {} ({} runs)", table.display(), runs.len());
            outcomes
        }
    };
    // a run without an outcome is counted in the table's `failed` column; say why here
    let mut failed = runs
        .iter()
        .zip(&outcomes)
        .filter_map(|(r, o)| Some((r.run, o.error.as_deref()?)));
    if let Some((run, why)) = failed.next() {
        eprintln!(
            "shift-robot: warning: {} of {} runs have no outcome (the results' error column says why); run {run}: {why}",
            failed.count() + 1,
            runs.len()
        );
    }
    let summary = study::summarize(&spec, &runs, &outcomes);
    if summarize.is_none() {
        let path = out.join("summary.json");
        write_file(
            &path,
            &serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?,
        )?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(dir) = plot {
        for f in plot::study_figures(dir, &summary)? {
            eprintln!("wrote {}", f.display());
        }
    }
    if cli.json {
        print_json(&summary)
    } else {
        print_study(&summary);
        Ok(())
    }
}

/// The summary's title line; the grid's axis names.
fn print_title(s: &shift_robot::study::Summary) -> Vec<&str> {
    out!(
        "{}: {} with {} samples per grid point (seed {}); 95 % Wilson intervals",
        s.study,
        s.process,
        s.samples,
        s.seed
    );
    s.points
        .first()
        .map(|p| p.values.iter().map(|v| v.0.as_str()).collect())
        .unwrap_or_default()
}

fn print_study(s: &shift_robot::study::Summary) {
    if s.points.iter().any(|p| p.jump_out.is_some()) {
        return print_shock_study(s);
    }
    let axes = print_title(s);
    out!(
        "{:>28} | {:>21} | {:>21} | {:>21} | {:>21} | {:>21} | settle p05/p50/p95 (s) | failed",
        axes.join(" "),
        "P(target gear)",
        "P(single hit, target)",
        "P(gear-skip)",
        "P(fall-back)",
        "P(secondary hit)"
    );
    let pc = |p: &shift_robot::study::summary::Proportion| {
        format!(
            "{:5.1} % [{:5.1}, {:5.1}]",
            100.0 * p.p,
            100.0 * p.low,
            100.0 * p.high
        )
    };
    for p in &s.points {
        let values: Vec<String> = p.values.iter().map(|v| format!("{:.4}", v.1)).collect();
        let settle = p
            .settle_time
            .map(|t| format!("{:.3}/{:.3}/{:.3}", t.p05, t.median, t.p95))
            .unwrap_or_else(|| "-".into());
        out!(
            "{:>28} | {} | {} | {} | {} | {} | {:>22} | {}{}",
            values.join(" "),
            pc(&p.target_gear),
            pc(&p.single_hit_in_target),
            pc(&p.gear_skip),
            pc(&p.fall_back),
            pc(&p.secondary_collision),
            settle,
            p.failed,
            if s.recommended == Some(p.grid_point) {
                "  <- recommended"
            } else {
                ""
            }
        );
    }
    match (s.recommended, s.recommended_lever_angle_deg) {
        (_, Some(a)) => out!(
            "Recommended limit-block position: {a:.3} deg lever angle (joint angle {:.3} deg)",
            s.recommended_joint_angle_deg.unwrap_or(f64::NAN)
        ),
        (Some(g), None) => out!("Recommended grid point: {g}"),
        _ => out!("No grid point lands a single hit in the target gear"),
    }
}

/// A shock study's summary: the probability of jumping out and the excursion, per grid point.
fn print_shock_study(s: &shift_robot::study::Summary) {
    let axes = print_title(s);
    out!(
        "{:>28} | {:>21} | excursion p05/p50/p95 (deg) | failed",
        axes.join(" "),
        "P(jump out)"
    );
    for p in &s.points {
        let values: Vec<String> = p.values.iter().map(|v| format!("{:.6}", v.1)).collect();
        let j = p.jump_out.expect("a shock study's point");
        let e = p
            .excursion_deg
            .map(|t| format!("{:.3}/{:.3}/{:.3}", t.p05, t.median, t.p95))
            .unwrap_or_else(|| "-".into());
        out!(
            "{:>28} | {:5.1} % [{:5.1}, {:5.1}] | {:>27} | {}{}",
            values.join(" "),
            100.0 * j.p,
            100.0 * j.low,
            100.0 * j.high,
            e,
            p.failed,
            if s.recommended == Some(p.grid_point) {
                "  <- least likely to jump out"
            } else {
                ""
            }
        );
    }
}
