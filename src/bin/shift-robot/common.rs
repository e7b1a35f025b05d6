//! What every command shares: the global options (output format, the plate and its
//! measurement noise, the integrator's tolerances) with the plate loaded only by the commands
//! that need one, the value parsers, and the printers of the section-8 table.

use clap::Args;
use serde::Serialize;
use shift_robot::model::scenario::{Outcome, Process};
use shift_robot::model::Config;
use shift_robot::physics::{default_resources_dir, load_detent, Detent, DetentParams, DEG};
use std::path::PathBuf;
use std::sync::Arc;

/// The options every command takes.
#[derive(Args)]
pub struct Global {
    /// Machine-readable JSON on stdout instead of a table.
    #[arg(long, global = true)]
    pub json: bool,
    /// Plate profile CSV (x_mm,y_mm); default: the shipped resources/detent_profile.csv.
    #[arg(long, global = true, value_name = "FILE")]
    pub profile: Option<PathBuf>,
    #[command(flatten)]
    pub plate: PlateArgs,
    #[command(flatten)]
    pub tol: TolArgs,
}

#[derive(Args)]
pub struct PlateArgs {
    /// Standard deviation (m) of the profile's measurement in y: 0 interpolates the points, more
    /// fits a smoothing spline whose residual matches it (a measured plate).
    #[arg(long, global = true, default_value_t = 0.0, value_parser = non_negative)]
    pub profile_noise: f64,
    /// Least depth (m of ball-centre travel) of a notch that is a gear.
    #[arg(long, global = true, default_value_t = shift_robot::physics::params::DEFAULT_MIN_DETENT_DEPTH, value_parser = positive)]
    pub min_detent_depth: f64,
}

#[derive(Args)]
pub struct TolArgs {
    /// Relative tolerance of the integrator.
    #[arg(long, global = true, default_value = "1e-8", value_parser = positive)]
    pub rel_tol: f64,
    /// Absolute tolerance of the integrator.
    #[arg(long, global = true, default_value = "1e-10", value_parser = positive)]
    pub abs_tol: f64,
}

impl Global {
    /// The plate's file: `--profile` or the shipped one.
    pub fn profile_path(&self) -> PathBuf {
        self.profile
            .clone()
            .unwrap_or_else(|| default_resources_dir().join("detent_profile.csv"))
    }

    /// The detent of the plate, built with the plate options (its warnings said on stderr).
    pub fn detent(&self) -> Result<Arc<Detent>, String> {
        let profile = self.profile_path();
        let params = DetentParams {
            profile_noise: self.plate.profile_noise,
            min_depth: self.plate.min_detent_depth,
            ..DetentParams::default()
        };
        let detent = Arc::new(load_detent(&profile, params)?);
        if let Some(w) = detent.minor_notches_warning() {
            eprintln!("shift-robot: warning: {}: {w}", profile.display());
        }
        Ok(detent)
    }

    /// The FMU settings these options stand for: the plate (an absolute path when `--profile`
    /// names one), its measurement noise, the gears' least depth and the tolerances. A study's
    /// runs start from them, natively and in the plan for another runner.
    pub fn settings(&self) -> Result<shift_robot::model::Settings, String> {
        let mut s = shift_robot::model::Settings {
            config: self.config()?,
            ..Default::default()
        };
        s.detent.profile_noise = self.plate.profile_noise;
        s.detent.min_depth = self.plate.min_detent_depth;
        if let Some(p) = &self.profile {
            let abs = std::fs::canonicalize(p).map_err(|e| format!("{}: {e}", p.display()))?;
            s.detent_profile = abs.display().to_string();
        }
        Ok(s)
    }

    /// The model's configuration with the tolerances.
    pub fn config(&self) -> Result<Config, String> {
        let mut base = Config::default();
        base.tol.rel = self.tol.rel_tol;
        base.tol.abs = self.tol.abs_tol;
        base.validate().map_err(|e| e.to_string())?;
        Ok(base)
    }
}

pub fn finite(s: &str) -> Result<f64, String> {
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

pub fn non_negative(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("`{s}` must be >= 0"))
    }
}

pub fn positive(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("`{s}` must be > 0"))
    }
}

pub fn parse_process(s: &str) -> Result<Process, String> {
    Process::parse(s).ok_or_else(|| format!("`{s}` is not a process (PR, RN, ND, DS)"))
}

pub fn write_file(path: &std::path::Path, text: &str) -> Result<(), String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

pub fn print_json<T: Serialize>(v: &T) -> Result<(), String> {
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

/// A row of the section-8 table, for `--json`.
#[derive(Serialize)]
pub struct PaperRow<'a> {
    pub process: &'a str,
    pub phi0_deg: f64,
    pub with_robot: &'a Outcome,
    pub without_robot: &'a Outcome,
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

/// The rows of the section-8 table for `--json`.
pub fn paper_rows(rows: &[(Process, Outcome, Outcome)]) -> Vec<PaperRow<'_>> {
    rows.iter()
        .map(|(p, a, b)| PaperRow {
            process: p.name(),
            phi0_deg: p.phi0() / DEG,
            with_robot: a,
            without_robot: b,
        })
        .collect()
}
