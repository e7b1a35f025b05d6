//! `shift-robot`: the native command-line tool. Runs the model without FMI: the paper's table,
//! single simulations with a CSV time series, and the limit-block sweep of Fig. 11.

mod plot;

use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use shift_robot::fmu::schema::{Causality, Kind};
use shift_robot::fmus::shift_robot::variables::VARIABLES;
use shift_robot::model::scenario::{self, Outcome, Process, SweepRow};
use shift_robot::model::{Config, Outputs};
use shift_robot::physics::{default_resources_dir, load_detent, Detent, DetentParams, DEG};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

#[derive(Parser)]
#[command(
    name = "shift-robot",
    version,
    about = "Shift robot with passive joint and gear shifter (native model, no FMI)"
)]
struct Cli {
    /// Machine-readable JSON on stdout instead of a table.
    #[arg(long, global = true)]
    json: bool,
    /// Plate profile CSV (x_mm,y_mm); default: the shipped resources/detent_profile.csv.
    #[arg(long, global = true, value_name = "FILE")]
    profile: Option<PathBuf>,
    #[command(flatten)]
    plate: PlateArgs,
    #[command(flatten)]
    tol: TolArgs,
    #[command(subcommand)]
    command: Command,
}

#[derive(Args)]
struct PlateArgs {
    /// Standard deviation (m) of the profile's measurement in y: 0 interpolates the points, more
    /// fits a smoothing spline whose residual matches it (a measured plate).
    #[arg(long, global = true, default_value_t = 0.0, value_parser = non_negative)]
    profile_noise: f64,
    /// Least depth (m of ball-centre travel) of a notch that is a gear.
    #[arg(long, global = true, default_value_t = shift_robot::physics::params::DEFAULT_MIN_DETENT_DEPTH, value_parser = positive)]
    min_detent_depth: f64,
}

#[derive(Args)]
struct TolArgs {
    /// Relative tolerance of the integrator.
    #[arg(long, global = true, default_value = "1e-8", value_parser = positive)]
    rel_tol: f64,
    /// Absolute tolerance of the integrator.
    #[arg(long, global = true, default_value = "1e-10", value_parser = positive)]
    abs_tol: f64,
}

#[derive(Subcommand)]
enum Command {
    /// The table of docs/model.md section 8: PR, RN, ND, DS with and without the robot.
    Paper {
        /// Write the lever-angle figures (the paper's Fig. 8 and 10) as PNG into DIR.
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
    /// One passive process, or an active push followed by the passive process.
    Simulate(SimulateArgs),
    /// ND with the limit block at a range or list of lever angles (the paper's Fig. 11).
    SweepLimit {
        /// Lever angles (deg), comma separated; overrides --from/--to/--step.
        #[arg(long, value_delimiter = ',', value_parser = finite)]
        angles: Option<Vec<f64>>,
        #[arg(long, default_value_t = 71.0, value_parser = finite)]
        from: f64,
        #[arg(long, default_value_t = 72.5, value_parser = finite)]
        to: f64,
        #[arg(long, default_value_t = 0.25, value_parser = positive)]
        step: f64,
        /// Write the sweep figure (Fig. 11) as PNG into DIR.
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
    /// The rig's test sequence (P to S) with the rig controller coupled in-process: one row per
    /// shift (released at, peak effort, shift displacement, gear reached, gear-skip, settle time).
    Rig(RigArgs),
    /// A design study (TOML): a grid of block positions or parameters under sampled tolerances,
    /// run on every core; writes the results table and the summary.
    Study {
        /// The study file.
        file: PathBuf,
        /// Directory for runs.csv (one row per run) and summary.json.
        #[arg(long, value_name = "DIR", default_value = "out/study")]
        out: PathBuf,
        /// Threads (default: every core).
        #[arg(long)]
        threads: Option<usize>,
        /// Write the plan (every run's FMU parameter values) to FILE and run nothing: the input
        /// of another runner, such as scripts/study_dask.py through the FMU.
        #[arg(long, value_name = "FILE", conflicts_with = "summarize")]
        plan: Option<PathBuf>,
        /// Summarize a results table of this study written by another runner instead of running.
        #[arg(long, value_name = "RUNS_CSV")]
        summarize: Option<PathBuf>,
        /// Write the probabilities and the settle-time spread against the grid (PNG) into DIR.
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
    /// Fit detent_k, detent_x0, mu and detent_offset to a rig's measured quasi-static push
    /// (CSV lever_angle_deg,effort_Nm,direction), and run the paper's table on the fitted model.
    Fit {
        /// The measured push: lever angle (deg), the torque the robot applies (N m, the sign of
        /// robot_torque) and the direction (-1 toward S, 1 toward P), one point per line.
        #[arg(long, value_name = "FILE")]
        effort: PathBuf,
        /// Write the measured against the fitted effort (PNG) into DIR.
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
}

#[derive(Args)]
struct RigArgs {
    /// Limit block at this lever angle (deg) for ND (phi0 = 76.3 deg), as in sweep-limit.
    #[arg(long, value_parser = finite, conflicts_with = "limit_joint_angle")]
    limit_lever_angle: Option<f64>,
    /// Limit block at this passive-joint angle (deg).
    #[arg(long, value_parser = finite)]
    limit_joint_angle: Option<f64>,
    /// Gears in the order they are shifted, each the next toward S.
    #[arg(long, default_value = "PRNDS")]
    shift_order: String,
    /// Communication step between controller and robot (s).
    #[arg(long, default_value_t = 1e-3, value_parser = positive)]
    step: f64,
    /// X slider speed limit (mm/s).
    #[arg(long, default_value_t = 40.0, value_parser = positive)]
    slider_speed: f64,
    /// Release when robot_torque rises above this (N m) after the rod met resistance.
    #[arg(long, default_value_t = 0.1, value_parser = finite)]
    release_torque: f64,
    /// Longest simulated time (s).
    #[arg(long, default_value_t = 30.0, value_parser = positive)]
    t_max: f64,
    /// Write the time series of robot and controller at every communication point (CSV).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write PNG figures (effort against lever angle per shift, lever angle against time).
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
}

#[derive(Args)]
struct SimulateArgs {
    /// Shifting process (sets phi0): PR, RN, ND or DS.
    #[arg(long, value_parser = parse_process)]
    process: Option<Process>,
    /// Start angle (deg); overrides --process.
    #[arg(long, value_parser = finite)]
    phi0: Option<f64>,
    /// The lever alone (Eq. 11), without the robot.
    #[arg(long)]
    no_robot: bool,
    /// Limit block at this lever angle (deg) for the process's phi0.
    #[arg(long, value_parser = finite, conflicts_with = "limit_joint_angle")]
    limit_lever_angle: Option<f64>,
    /// Limit block at this passive-joint angle (deg).
    #[arg(long, value_parser = finite)]
    limit_joint_angle: Option<f64>,
    /// Active push: start unlocked with the lever at this angle (deg), push to phi0, then lock.
    #[arg(long, value_parser = finite)]
    push_from: Option<f64>,
    /// Push speed (deg/s).
    #[arg(long, default_value_t = 20.0, value_parser = positive)]
    push_speed: f64,
    /// End time (s); the run also ends when the lever settles.
    #[arg(long, default_value_t = 2.0, value_parser = positive)]
    t_end: f64,
    /// Write the time series of every output to FILE (CSV).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Output interval of the CSV (s).
    #[arg(long, default_value_t = 1e-3, value_parser = positive)]
    dt: f64,
    /// Write PNG figures (lever angle against time; effort against travel for a push) into DIR.
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
}

fn finite(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("`{s}` is not finite"))
    }
}

fn non_negative(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("`{s}` must be >= 0"))
    }
}

fn positive(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("`{s}` must be > 0"))
    }
}

fn parse_process(s: &str) -> Result<Process, String> {
    Process::parse(s).ok_or_else(|| format!("`{s}` is not a process (PR, RN, ND, DS)"))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("shift-robot: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: &Cli) -> Result<(), String> {
    let profile = cli
        .profile
        .clone()
        .unwrap_or_else(|| default_resources_dir().join("detent_profile.csv"));
    let params = DetentParams {
        profile_noise: cli.plate.profile_noise,
        min_depth: cli.plate.min_detent_depth,
        ..DetentParams::default()
    };
    let detent = Arc::new(load_detent(&profile, params)?);
    if let Some(w) = detent.minor_notches_warning() {
        eprintln!("shift-robot: warning: {}: {w}", profile.display());
    }
    let mut base = Config::default();
    base.tol.rel = cli.tol.rel_tol;
    base.tol.abs = cli.tol.abs_tol;
    base.validate().map_err(|e| e.to_string())?;
    match &cli.command {
        Command::Paper { plot } => paper(cli, &base, detent, plot.as_ref()),
        Command::Simulate(args) => simulate(cli, &base, detent, args),
        Command::SweepLimit {
            angles,
            from,
            to,
            step,
            plot,
        } => {
            let list: Vec<f64> = match angles {
                Some(a) => a.clone(),
                None => {
                    if to < from {
                        return Err(format!("--to {to} is below --from {from}"));
                    }
                    let n = ((to - from) / step + 1e-9).floor() as usize;
                    (0..=n).map(|i| from + i as f64 * step).collect()
                }
            };
            sweep(cli, &base, detent, &list, plot.as_ref())
        }
        Command::Rig(args) => rig(cli, &base, detent, args),
        Command::Fit { effort, plot } => fit(cli, &base, &profile, detent, effort, plot.as_ref()),
        Command::Study {
            file,
            out,
            threads,
            plan,
            summarize,
            plot,
        } => study(
            cli,
            &profile,
            file,
            out,
            *threads,
            plan.as_ref(),
            summarize.as_ref(),
            plot.as_ref(),
        ),
    }
}

#[allow(clippy::too_many_arguments)]
fn study(
    cli: &Cli,
    profile: &std::path::Path,
    file: &std::path::Path,
    out: &std::path::Path,
    threads: Option<usize>,
    plan_file: Option<&PathBuf>,
    summarize: Option<&PathBuf>,
    plot: Option<&PathBuf>,
) -> Result<(), String> {
    use shift_robot::study;
    let spec = study::load(file)?;
    let runs = study::plan(&spec);
    if let Some(path) = plan_file {
        write_file(path, &study::plan_csv(&spec, &runs))?;
        eprintln!("wrote {} ({} runs)", path.display(), runs.len());
        return Ok(());
    }
    let outcomes = match summarize {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
            study::read_results(&runs, &text, &path.display().to_string())?
        }
        None => {
            let plate = shift_robot::physics::Profile::load(profile).map_err(|e| e.to_string())?;
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads.unwrap_or(0))
                .build()
                .map_err(|e| e.to_string())?;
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

fn write_file(path: &std::path::Path, text: &str) -> Result<(), String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn print_study(s: &shift_robot::study::Summary) {
    println!(
        "{}: {} with {} samples per grid point (seed {}); 95 % Wilson intervals",
        s.study, s.process, s.samples, s.seed
    );
    let axes: Vec<&str> = s
        .points
        .first()
        .map(|p| p.values.iter().map(|v| v.0.as_str()).collect())
        .unwrap_or_default();
    println!(
        "{:>28} | {:>21} | {:>21} | {:>21} | {:>21} | settle p05/p50/p95 (s) | failed",
        axes.join(" "),
        "P(target gear)",
        "P(single hit, target)",
        "P(gear-skip)",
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
        println!(
            "{:>28} | {} | {} | {} | {} | {:>22} | {}{}",
            values.join(" "),
            pc(&p.target_gear),
            pc(&p.single_hit_in_target),
            pc(&p.gear_skip),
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
        (_, Some(a)) => println!("Recommended limit-block position: {a:.3} deg lever angle"),
        (Some(g), None) => println!("Recommended grid point: {g}"),
        _ => println!("No grid point lands a single hit in the target gear"),
    }
}

/// The fit's report, for `--json`: each parameter under its own (FMU) name.
#[derive(Serialize)]
struct FitReport<'a> {
    #[serde(flatten)]
    values: std::collections::BTreeMap<&'static str, f64>,
    std_errors: std::collections::BTreeMap<&'static str, f64>,
    held: Vec<&'static str>,
    points: usize,
    rms_residual_nm: f64,
    iterations: usize,
    /// The paper's table with the fitted detent, or why it could not run.
    paper: Option<Vec<PaperRow<'a>>>,
    paper_error: Option<String>,
}

fn fit(
    cli: &Cli,
    base: &Config,
    profile: &std::path::Path,
    detent: Arc<Detent>,
    effort: &std::path::Path,
    plot: Option<&PathBuf>,
) -> Result<(), String> {
    use shift_robot::model::calibration::{fit_detent, parse_effort, push_effort};
    let text = std::fs::read_to_string(effort)
        .map_err(|e| format!("{}: cannot read: {e}", effort.display()))?;
    let data = parse_effort(&text, &effort.display().to_string())?;
    let result = fit_detent(&base.robot, &detent, detent.params, &data)
        .map_err(|e| format!("{}: {e}", effort.display()))?;
    let fitted = Arc::new(load_detent(profile, result.params)?);
    // the fit stands even where the fitted shifter's paper runs fail (a lever that leaves the
    // plate): the report says so
    let table = scenario::paper_table(base, fitted.clone()).map_err(|e| e.to_string());
    if cli.json {
        let paper = table.as_ref().ok().map(|rows| {
            rows.iter()
                .map(|(p, a, b)| PaperRow {
                    process: p.name(),
                    phi0_deg: p.phi0() / DEG,
                    with_robot: a,
                    without_robot: b,
                })
                .collect()
        });
        print_json(&FitReport {
            values: result.estimates.iter().map(|e| (e.name, e.value)).collect(),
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
            paper_error: table.as_ref().err().cloned(),
        })?;
    } else {
        println!(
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
            println!(
                "  {:<14} {:>12.6} {unit:<4} +- {:.6}",
                e.name,
                e.value * scale,
                e.std_error.unwrap_or(0.0) * scale
            );
        }
        for h in &result.held {
            println!("  {h:<14} held at its start value: the data do not fix it");
        }
        match &table {
            Ok(rows) => {
                println!("\nThe paper's table with the fitted detent:");
                print_paper_table(rows);
            }
            Err(e) => println!("\nThe paper's table with the fitted detent does not run: {e}"),
        }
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

/// One shift of the rig's report, for `--json`.
#[derive(Serialize)]
struct ShiftRow {
    from: String,
    to: String,
    released_at_deg: f64,
    release_time_s: f64,
    peak_effort_nm: f64,
    shift_displacement_deg: f64,
    rest_angle_deg: f64,
    gear_reached: String,
    gear_skip: bool,
    settle_time_s: f64,
}

fn rig(cli: &Cli, base: &Config, detent: Arc<Detent>, a: &RigArgs) -> Result<(), String> {
    use shift_robot::rig::{system, RigController, RigParams, Stage, GEARS};
    let params =
        RigParams {
            shift_order: a.shift_order.clone(),
            h: base.robot.h,
            crests: detent.crests.clone().try_into().map_err(|_| {
                "the rig needs a plate with the five gears P, R, N, D, S".to_string()
            })?,
            slider_speed: a.slider_speed * 1e-3,
            release_torque: a.release_torque,
            ..RigParams::default()
        };
    params.validate()?;
    let limit = match (a.limit_lever_angle, a.limit_joint_angle) {
        (Some(q), _) => Some(scenario::joint_angle_for_lever(
            base,
            Process::ND.phi0(),
            q * DEG,
        )),
        (None, Some(j)) => Some(j * DEG),
        (None, None) => None,
    };
    let first = params.shifts()?[0].0;
    let mut robot = system::robot_at_start(base, detent.clone(), first, limit)?;
    let mut ctrl = RigController::new(params, 0.0, robot.outputs().phi1)?;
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
            release_time_s: r.release_time,
            peak_effort_nm: r.peak_effort,
            shift_displacement_deg: r.displacement / DEG,
            rest_angle_deg: r.rest_angle / DEG,
            gear_reached: GEARS[r.gear_reached].to_string(),
            gear_skip: r.gear_skip,
            settle_time_s: r.settle_time,
        })
        .collect();
    if cli.json {
        print_json(&rows)?;
    } else {
        println!(
            "Rig test sequence {} (communication step {} ms{}): one row per shift",
            a.shift_order,
            a.step * 1e3,
            match limit {
                Some(j) => format!(", limit block at joint angle {:.3} deg", j / DEG),
                None => ", no limit block".into(),
            }
        );
        println!("shift  released at (deg)  peak effort (N m)  displacement (deg)  rest (deg)  gear  skip  settle (s)");
        for r in &rows {
            println!(
                "{}->{}  {:>17.4}  {:>17.3}  {:>18.4}  {:>10.4}  {:>4}  {:<4}  {:>10.4}",
                r.from,
                r.to,
                r.released_at_deg,
                r.peak_effort_nm,
                r.shift_displacement_deg,
                r.rest_angle_deg,
                r.gear_reached,
                if r.gear_skip { "SKIP" } else { "-" },
                r.settle_time_s
            );
        }
        match ctrl.stage {
            Stage::Done if rows.len() < ctrl.shifts().len() => println!(
                "The sequence ended after shift {} (gear-skip): the next shift would start from a gear the lever is not in.",
                rows.len()
            ),
            Stage::Done => println!("All {} shifts done.", rows.len()),
            Stage::Fault => println!("The sequence stopped with a fault after {} shifts.", rows.len()),
            _ => println!("The sequence did not end within --t-max {} s.", a.t_max),
        }
    }
    if let Some(path) = &a.csv {
        write_rig_csv(path, &samples)?;
        eprintln!("wrote {} ({} rows)", path.display(), samples.len());
    }
    if let Some(dir) = &a.plot {
        for f in plot::rig_figures(dir, &samples)? {
            eprintln!("wrote {}", f.display());
        }
    }
    Ok(())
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

fn print_json<T: Serialize>(v: &T) -> Result<(), String> {
    println!(
        "{}",
        serde_json::to_string_pretty(v).map_err(|e| e.to_string())?
    );
    Ok(())
}

fn row(o: &Outcome) -> String {
    format!(
        "{:>4}  {:>9.3}  {:>9.4}  {:>4} {:>5}  {:<4}",
        o.final_gear,
        o.final_angle_deg,
        o.settle_time,
        o.lock_hits,
        o.limit_hits,
        if o.gear_skip { "SKIP" } else { "-" }
    )
}

#[derive(Serialize)]
struct PaperRow<'a> {
    process: &'a str,
    phi0_deg: f64,
    with_robot: &'a Outcome,
    without_robot: &'a Outcome,
}

fn paper(
    cli: &Cli,
    base: &Config,
    detent: Arc<Detent>,
    plot: Option<&PathBuf>,
) -> Result<(), String> {
    let rows = scenario::paper_table(base, detent.clone()).map_err(|e| e.to_string())?;
    if cli.json {
        let out: Vec<PaperRow> = rows
            .iter()
            .map(|(p, a, b)| PaperRow {
                process: p.name(),
                phi0_deg: p.phi0() / DEG,
                with_robot: a,
                without_robot: b,
            })
            .collect();
        print_json(&out)?;
    } else {
        print_paper_table(&rows);
    }
    if let Some(dir) = plot {
        let mut series = Vec::new();
        for robot in [true, false] {
            for p in Process::ALL {
                let cfg = Config {
                    phi0: p.phi0(),
                    robot_attached: robot,
                    ..base.clone()
                };
                let mut pts = Vec::new();
                scenario::run_passive(&cfg, detent.clone(), 1.5, 1e-3, |o| {
                    pts.push((o.time, o.phi1 / DEG))
                })
                .map_err(|e| e.to_string())?;
                series.push((robot, p, pts));
            }
        }
        let files = plot::paper_figures(dir, &series, &detent)?;
        for f in files {
            eprintln!("wrote {}", f.display());
        }
    }
    Ok(())
}

/// The section-8 table in text.
pub fn print_paper_table(rows: &[(Process, Outcome, Outcome)]) {
    println!("Shifting processes (docs/model.md section 8): final gear, final angle (deg), settle time (s), impacts on self-lock / limit block, gear-skip");
    println!(
        "{:<8} {:>6} | {:^43} | {:^43}",
        "process", "phi0", "with robot", "without robot (Eq. 11)"
    );
    let h = format!(
        "{:>4}  {:>9}  {:>9}  {:>4} {:>5}  {:<4}",
        "gear", "final", "settle", "lock", "limit", "skip"
    );
    println!("{:<8} {:>6} | {h:<43} | {h:<43}", "", "deg");
    for (p, a, b) in rows {
        println!(
            "{:<8} {:>6.1} | {:<43} | {:<43}",
            p.name(),
            p.phi0() / DEG,
            row(a),
            row(b)
        );
    }
}

fn simulate(cli: &Cli, base: &Config, detent: Arc<Detent>, a: &SimulateArgs) -> Result<(), String> {
    let phi0 = match (a.phi0, a.process) {
        (Some(d), _) => d * DEG,
        (None, Some(p)) => p.phi0(),
        (None, None) => Process::PR.phi0(),
    };
    let (lo, hi) = detent.lever_range();
    if !(lo..=hi).contains(&phi0) {
        return Err(format!(
            "phi0 = {:.3} deg is outside the profile's range [{:.3}, {:.3}] deg",
            phi0 / DEG,
            lo / DEG,
            hi / DEG
        ));
    }
    let mut cfg = Config {
        phi0,
        robot_attached: !a.no_robot,
        ..base.clone()
    };
    if let Some(q) = a.limit_lever_angle {
        if q * DEG >= phi0 {
            return Err(format!(
                "--limit-lever-angle {q} must be below phi0 = {:.3} deg",
                phi0 / DEG
            ));
        }
        cfg.limit_block_enabled = true;
        cfg.limit_block_joint_angle = scenario::joint_angle_for_lever(&cfg, phi0, q * DEG);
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
    if cfg.limit_block_enabled && a.no_robot {
        return Err(
            "a limit block needs the robot (it sits on the passive joint); drop --no-robot".into(),
        );
    }
    cfg.validate().map_err(|e| e.to_string())?;
    let mut samples: Vec<Outputs> = Vec::new();
    let want_series = a.csv.is_some() || a.plot.is_some();
    let dt = if want_series { a.dt } else { f64::INFINITY };
    let collect = |o: &Outputs| samples.push(*o);
    let outcome = match a.push_from {
        Some(from) => {
            if from * DEG <= phi0 {
                return Err(format!("--push-from {from} must be above phi0 = {:.3} deg (the push goes toward smaller angles)", phi0 / DEG));
            }
            scenario::run_push(&cfg, detent.clone(), scenario::Push { from: from * DEG, lock: phi0, speed: a.push_speed * DEG }, a.t_end, dt, collect)
        }
        None => scenario::run_passive(&cfg, detent.clone(), a.t_end, dt, collect),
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
        println!(
            "phi0 {:.3} deg, robot {}: {} in {} (target {}), final angle {:.4} deg, settle time {:.4} s, impacts: self-lock {}, limit {}{}",
            outcome.phi0_deg,
            if outcome.robot_attached { "attached" } else { "detached" },
            outcome.rest,
            outcome.final_gear,
            outcome.target_gear,
            outcome.final_angle_deg,
            outcome.settle_time,
            outcome.lock_hits,
            outcome.limit_hits,
            if outcome.gear_skip { ", GEAR-SKIP" } else { "" }
        );
        Ok(())
    }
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

#[derive(Serialize)]
struct SweepReport<'a> {
    rows: &'a [SweepRow],
    best_lever_angle_deg: Option<f64>,
}

fn sweep(
    cli: &Cli,
    base: &Config,
    detent: Arc<Detent>,
    angles: &[f64],
    plot: Option<&PathBuf>,
) -> Result<(), String> {
    let (lo, _) = detent.lever_range();
    let phi0 = Process::ND.phi0();
    for &a in angles {
        if a * DEG >= phi0 || a * DEG <= lo {
            return Err(format!("limit-block lever angle {a} deg must lie between the profile's end {:.3} deg and phi0 = 76.3 deg", lo / DEG));
        }
    }
    let bar = ProgressBar::new(angles.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} block positions")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let qs: Vec<f64> = angles.iter().map(|a| a * DEG).collect();
    let rows = scenario::sweep_limit(base, detent.clone(), &qs, || bar.inc(1))
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let best = scenario::best_position(&rows);
    if cli.json {
        print_json(&SweepReport {
            rows: &rows,
            best_lever_angle_deg: best.map(|b| b.lever_angle_deg),
        })?;
    } else {
        println!("ND with the limit block (Fig. 11): lever angle and joint angle of the block (deg), impacts on it, secondary collision, settle time (s), final gear");
        println!(
            "{:>8} {:>9} {:>7} {:>9} {:>9} {:>5} {:>9}",
            "lever", "joint", "impacts", "secondary", "settle", "gear", "final"
        );
        for r in &rows {
            println!(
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
            Some(b) => println!("best position (closest to D without secondary collision): lever {:.3} deg, joint {:.3} deg", b.lever_angle_deg, b.joint_angle_deg),
            None => println!("no position in the sweep is hit once and settles in D"),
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
