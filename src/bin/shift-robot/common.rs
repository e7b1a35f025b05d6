//! What every command shares: the global options (output format, the plate and its
//! measurement noise, the integrator's tolerances) with the plate loaded only by the commands
//! that need one, the value parsers, and the printers of the section-8 table.

use clap::Args;
use serde::Serialize;
use shift_robot::fmus::shift_robot::shifter::Shifter;
use shift_robot::model::scenario::{Outcome, PaperCells, Process};
use shift_robot::model::Config;
use shift_robot::model::ModelError;
use shift_robot::physics::{default_resources_dir, load_detent, Detent, DEG};
use std::path::PathBuf;
use std::sync::Arc;

/// The options every command takes (under their own heading in every command's help).
#[derive(Args)]
#[command(next_help_heading = "Global options")]
pub struct Global {
    /// Machine-readable JSON on stdout instead of a table.
    #[arg(long, global = true)]
    pub json: bool,
    /// A shifter file (TOML): ShiftRobot's parameter names in SI units, and `profile`, the plate
    /// CSV relative to the file. The options below may not set what the file sets.
    #[arg(long, global = true, value_name = "FILE")]
    pub shifter: Option<PathBuf>,
    /// Plate profile CSV (x_mm,y_mm); default: the shifter's, or the shipped
    /// resources/detent_profile.csv.
    #[arg(long, global = true, value_name = "FILE")]
    pub profile: Option<PathBuf>,
    #[command(flatten)]
    pub plate: PlateArgs,
    #[command(flatten)]
    pub tol: TolArgs,
}

#[derive(Args)]
#[command(next_help_heading = "Global options")]
pub struct PlateArgs {
    /// Standard deviation (m) of the profile's measurement in y: 0 (the default) interpolates
    /// the points, more fits a smoothing spline whose residual matches it (a measured plate).
    #[arg(long, global = true, value_parser = non_negative, allow_hyphen_values = true)]
    pub profile_noise: Option<f64>,
    /// Least depth (m of ball-centre travel) of a notch that is a gear [default: 0.0001].
    #[arg(long, global = true, value_parser = positive, allow_hyphen_values = true)]
    pub min_detent_depth: Option<f64>,
}

/// The integrator's tolerances; unset, the model's defaults. Only a command that integrates
/// takes them ([`Global::refuse_tolerances`]).
#[derive(Args)]
#[command(next_help_heading = "Global options")]
pub struct TolArgs {
    /// Relative tolerance of the integrator [default: 1e-8].
    #[arg(long, global = true, value_parser = positive, allow_hyphen_values = true)]
    pub rel_tol: Option<f64>,
    /// Absolute tolerance of the integrator [default: 1e-10].
    #[arg(long, global = true, value_parser = positive, allow_hyphen_values = true)]
    pub abs_tol: Option<f64>,
}

impl Global {
    /// The shifter file, read, with none of its keys given again on the command line.
    fn shifter(&self) -> Result<Option<Shifter>, String> {
        let Some(f) = &self.shifter else {
            return Ok(None);
        };
        let sh = Shifter::load(f)?;
        for (flag, key, given) in [
            ("--profile", "profile", self.profile.is_some()),
            (
                "--profile-noise",
                "profile_noise",
                self.plate.profile_noise.is_some(),
            ),
            (
                "--min-detent-depth",
                "detent_min_depth",
                self.plate.min_detent_depth.is_some(),
            ),
        ] {
            if given && sh.sets(key) {
                return Err(format!(
                    "{flag} and the shifter file {} both set `{key}`: give it once",
                    f.display()
                ));
            }
        }
        Ok(Some(sh))
    }

    /// The plate's file: `--profile`, the shifter's `profile`, or the shipped one.
    pub fn profile_path(&self) -> Result<PathBuf, String> {
        if let Some(p) = &self.profile {
            return Ok(p.clone());
        }
        Ok(self
            .shifter()?
            .and_then(|s| s.profile)
            .unwrap_or_else(|| default_resources_dir().join("detent_profile.csv")))
    }

    /// The detent of the plate, built with the shifter's and the plate options' parameters
    /// (its warnings said on stderr). A command builds it once; it lives until the tool exits.
    pub fn detent(&self) -> Result<Arc<Detent>, String> {
        let profile = self.profile_path()?;
        let detent = Arc::new(load_detent(&profile, self.settings()?.detent)?);
        say_warnings(&profile, &detent);
        // Never dropped: the exit gives its table's pages back at once, where dropping it (the
        // memo's munmap and the allocator's frees) costs 0.05 to 0.2 ms here, up to a tenth of
        // an ND shift as a process (docs/validation.md, the whole process).
        std::mem::forget(Arc::clone(&detent));
        Ok(detent)
    }

    /// Where the shifter, the plate and the tolerances come from elsewhere (`what` says where):
    /// an error naming the first of their options given, which would be ignored.
    pub fn refuse_shifter_options(&self, what: &str) -> Result<(), String> {
        let model = [
            ("--shifter", self.shifter.is_some()),
            ("--profile", self.profile.is_some()),
            ("--profile-noise", self.plate.profile_noise.is_some()),
            ("--min-detent-depth", self.plate.min_detent_depth.is_some()),
        ];
        match first_given(&model).or_else(|| first_given(&self.tolerances_given())) {
            Some(flag) => Err(format!("{flag} cannot apply to {what}")),
            None => Ok(()),
        }
    }

    fn tolerances_given(&self) -> [(&'static str, bool); 2] {
        [
            ("--rel-tol", self.tol.rel_tol.is_some()),
            ("--abs-tol", self.tol.abs_tol.is_some()),
        ]
    }

    /// For a command that integrates nothing (`instead` says what it does): an error naming
    /// the tolerance given, which would be ignored.
    pub fn refuse_tolerances(&self, command: &str, instead: &str) -> Result<(), String> {
        match first_given(&self.tolerances_given()) {
            Some(flag) => Err(format!(
                "{flag} cannot apply to `{command}`, which integrates nothing: {instead}"
            )),
            None => Ok(()),
        }
    }

    /// The FMU settings these options stand for: the shifter file's parameters, the plate (an
    /// absolute path when `--profile` names one), its measurement noise, the gears' least depth
    /// and the tolerances. Every command's model and a study's runs start from them, natively
    /// and in the plan for another runner.
    pub fn settings(&self) -> Result<shift_robot::model::Settings, String> {
        let mut base = Config::default();
        if let Some(rel) = self.tol.rel_tol {
            base.tol.rel = rel;
        }
        if let Some(abs) = self.tol.abs_tol {
            base.tol.abs = abs;
        }
        base.validate().map_err(|e| e.to_string())?;
        let mut s = shift_robot::model::Settings {
            config: base,
            ..Default::default()
        };
        if let Some(sh) = self.shifter()? {
            sh.apply(&mut s)?;
        }
        if let Some(x) = self.plate.profile_noise {
            s.detent.profile_noise = x;
        }
        if let Some(x) = self.plate.min_detent_depth {
            s.detent.min_depth = x;
        }
        if let Some(p) = &self.profile {
            let abs = std::fs::canonicalize(p).map_err(|e| format!("{}: {e}", p.display()))?;
            s.detent_profile = abs.display().to_string();
        }
        s.validate().map_err(|e| e.to_string())?;
        Ok(s)
    }

    /// The model's configuration with the tolerances.
    pub fn config(&self) -> Result<Config, String> {
        Ok(self.settings()?.config)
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

/// A positive value of at most `max` (in `unit`); `whose` names the limit.
pub fn positive_at_most(s: &str, (max, unit): (f64, &str), whose: &str) -> Result<f64, String> {
    let v = positive(s)?;
    if v <= max {
        Ok(v)
    } else {
        Err(format!("`{s}` {unit} is more than {max} {unit}, {whose}"))
    }
}

/// Most points of a time series a command holds: each is in memory (about 200 bytes) until the
/// run ends, and a row of its CSV (about 330 bytes), so 10 million is 2 GB of memory and 3 GB of
/// CSV.
pub const MAX_SERIES_POINTS: f64 = 1e7;

/// A time series' interval, the option `interval` = (name, s), to the run's end `end` = (name,
/// s), or why not: an interval finer than the CSV's time column resolves (9 decimals) would
/// write rows of one time, and more than [`MAX_SERIES_POINTS`] would fill the memory (a mistyped
/// 1e-9 over 2 s is 2 billion points). Judged before the run, against its longest time.
pub fn series_interval(interval: (&str, f64), end: (&str, f64)) -> Result<f64, String> {
    use shift_robot::number::format_real;
    let ((option, dt), (end_option, t_end)) = (interval, end);
    let (dt_text, t_text) = (format_real(dt), format_real(t_end));
    if dt < 1e-9 {
        return Err(format!(
            "{option} {dt_text} s is finer than the CSV's time column (9 decimals, 1e-9 s)"
        ));
    }
    let points = t_end / dt;
    if points > MAX_SERIES_POINTS {
        return Err(format!(
            "{option} {dt_text} s to {end_option} {t_text} s is {points:.3e} points of the time series, more than {MAX_SERIES_POINTS:.0e}: a larger {option} or a shorter {end_option}"
        ));
    }
    Ok(dt)
}

pub fn parse_process(s: &str) -> Result<Process, String> {
    Process::parse(s).ok_or_else(|| format!("`{s}` is not a process (PR, RN, ND, DS)"))
}

/// The threads that run a command's cases in parallel: `threads` of them (every core's when
/// `None`), or an error naming them when the system cannot start them, where rayon's implicit
/// global pool would panic.
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, String> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| match threads {
            Some(n) => format!("--threads {n}: cannot start the threads: {e}"),
            None => format!("cannot start the threads, one for each core: {e}"),
        })
}

pub fn write_file(path: &std::path::Path, text: &str) -> Result<(), String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The first of `flags` (an option and whether it was given) that was given.
fn first_given(flags: &[(&'static str, bool)]) -> Option<&'static str> {
    flags.iter().find(|f| f.1).map(|f| f.0)
}

/// One line of the tool's output on stdout (the [`out!`] macro). When the reader has closed the
/// pipe, the tool ends at once with the status a Unix filter killed by SIGPIPE has (141): the
/// reader has what it wanted. When stdout cannot be written (a full disk), it ends with the
/// error, status 1, where `println!` would panic.
pub fn write_stdout(line: std::fmt::Arguments) {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    let written = stdout
        .write_fmt(line)
        .and_then(|()| stdout.write_all(b"\n"));
    if let Err(e) = written {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(141);
        }
        eprintln!("shift-robot: error: writing to stdout: {e}");
        std::process::exit(1);
    }
}

pub fn print_json<T: Serialize>(v: &T) -> Result<(), String> {
    out!(
        "{}",
        serde_json::to_string_pretty(v).map_err(|e| e.to_string())?
    );
    Ok(())
}

fn row(o: &Result<Outcome, ModelError>) -> String {
    match o {
        Ok(o) => format!(
            "{:>4}  {:>9.3}  {:>9.4}  {:>4} {:>5}  {:<4}{}",
            o.final_gear,
            o.final_angle_deg,
            o.settle_time,
            o.lock_hits,
            o.limit_hits,
            if o.gear_skip { "SKIP" } else { "-" },
            match o.end_stop_hits {
                0 => String::new(),
                n => format!(" end stop {n}"),
            }
        ),
        Err(e) => format!("failed: {e}"),
    }
}

/// A cell of the section-8 table for `--json`: the run's outcome, or why it failed.
#[derive(Serialize)]
#[serde(untagged)]
pub enum PaperCell<'a> {
    Outcome(&'a Outcome),
    Failed { error: String },
}

impl<'a> From<&'a Result<Outcome, ModelError>> for PaperCell<'a> {
    fn from(r: &'a Result<Outcome, ModelError>) -> Self {
        match r {
            Ok(o) => PaperCell::Outcome(o),
            Err(e) => PaperCell::Failed {
                error: e.to_string(),
            },
        }
    }
}

/// A row of the section-8 table, for `--json`.
#[derive(Serialize)]
pub struct PaperRow<'a> {
    pub process: &'a str,
    pub phi0_deg: f64,
    pub with_robot: PaperCell<'a>,
    pub without_robot: PaperCell<'a>,
}

/// The section-8 table in text.
pub fn print_paper_table(rows: &[PaperCells]) {
    out!("Shifting processes (docs/model.md section 8): final gear, final angle (deg), settle time (s), impacts on self-lock / limit block, gear-skip");
    out!(
        "{:<8} {:>6} | {:^43} | {:^43}",
        "process",
        "phi0",
        "with robot",
        "without robot (Eq. 11)"
    );
    let h = format!(
        "{:>4}  {:>9}  {:>9}  {:>4} {:>5}  {:<4}",
        "gear", "final", "settle", "lock", "limit", "skip"
    );
    out!("{:<8} {:>6} | {h:<43} | {h:<43}", "", "deg");
    for (p, a, b) in rows {
        out!(
            "{:<8} {:>6.1} | {:<43} | {:<43}",
            p.name(),
            p.phi0() / DEG,
            row(a),
            row(b)
        );
    }
}

/// The rows of the section-8 table for `--json`.
pub fn paper_rows(rows: &[PaperCells]) -> Vec<PaperRow<'_>> {
    rows.iter()
        .map(|(p, a, b)| PaperRow {
            process: p.name(),
            phi0_deg: p.phi0() / DEG,
            with_robot: a.into(),
            without_robot: b.into(),
        })
        .collect()
}

/// A detent's warnings (shallow notches, a preload off `detent_x0`) on stderr, naming the plate:
/// for every detent a command builds from the user's values.
pub fn say_warnings(profile: &std::path::Path, detent: &Detent) {
    for w in detent.warnings() {
        eprintln!("shift-robot: warning: {}: {w}", profile.display());
    }
}
