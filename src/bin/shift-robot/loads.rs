//! `shift-robot shock` and `shift-robot vibration`: a vehicle load on the base with the lever
//! at rest in each gear, the lever alone and with the robot attached; per gear, whether the
//! lever held it, its largest excursion from the notch and the impacts on the end stops.

use crate::common::*;
use clap::Args;
use rayon::prelude::*;
use serde::Serialize;
use shift_robot::model::vehicle::{
    self, BaseSignal, LoadOutcome, Psd, MAX_SETTLE_AFTER, MAX_SHOCK_DURATION,
};
use shift_robot::model::{Config, MAX_BASE_ACCELERATION};
use shift_robot::physics::{BaseAccel, Detent};
use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;

// Where and for how long the load acts.
#[derive(Args)]
pub struct LoadArgs {
    /// Directions of the load in the lever plane: +x, -x, +y, -y, or angles in degrees from +X
    /// toward +Y, comma-separated, each once.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub direction: Vec<String>,
    /// Time after the load for the lever to come to rest (s), up to 100 s.
    #[arg(long, default_value_t = 0.5, value_parser = settle_after, allow_hyphen_values = true)]
    pub after: f64,
}

// A half-sine shock pulse on the base.
#[derive(Args)]
pub struct ShockArgs {
    /// Peak acceleration of the pulse (m/s²): ISO 16750-3's shock for devices on the body is
    /// 500 m/s² for 6 ms.
    #[arg(long, default_value_t = 500.0, value_parser = base_peak, allow_hyphen_values = true)]
    pub peak: f64,
    /// Duration of the pulse (ms), up to 10000 ms.
    #[arg(long, default_value_t = 6.0, value_parser = pulse_duration_ms, allow_hyphen_values = true)]
    pub duration_ms: f64,
    #[command(flatten)]
    pub load: LoadArgs,
}

/// The default PSD's name, as `--json` gives it.
const DEFAULT_PSD: &str = "ISO 16750-3 test IV, passenger car, sprung masses (vehicle body)";

// Random vibration of the base from an acceleration PSD.
#[derive(Args)]
pub struct VibrationArgs {
    /// The PSD: CSV frequency_hz,psd_m2_s4_per_hz, log-log between its points. Default: ISO
    /// 16750-3 test IV, passenger car, sprung masses (vehicle body), 10-1000 Hz, 27.8 m/s² rms.
    #[arg(long, value_name = "FILE")]
    pub psd: Option<PathBuf>,
    /// Length of the vibration (s).
    #[arg(long, default_value_t = 5.0, value_parser = positive, allow_hyphen_values = true)]
    pub duration: f64,
    /// Sample rate of the synthesized signal (Hz); linear between samples.
    #[arg(long, default_value_t = 8192.0, value_parser = positive, allow_hyphen_values = true)]
    pub sample_rate: f64,
    /// Seed of the random phases: the same seed, the same signal.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// Write the synthesized signal along the first direction as a base-acceleration CSV
    /// (time_s,ax_mps2,ay_mps2, what `simulate --base-acceleration` reads).
    #[arg(long, value_name = "FILE")]
    pub write_signal: Option<PathBuf>,
    #[command(flatten)]
    pub load: LoadArgs,
}

/// One row of a load test, for `--json`.
#[derive(Serialize)]
pub struct LoadRow {
    pub direction: String,
    #[serde(flatten)]
    pub outcome: LoadOutcome,
}

/// A load test for `--json`: the load, as the text's title says it, how many of the cases held
/// their gear, and a row per case.
#[derive(Serialize)]
struct LoadReport<'a, L: Serialize> {
    load: L,
    held_cases: usize,
    cases: &'a [LoadRow],
}

/// The shock of `shock --json`.
#[derive(Serialize)]
struct ShockLoad {
    shape: &'static str,
    peak_m_s2: f64,
    duration_ms: f64,
    after_s: f64,
}

/// The vibration of `vibration --json`: the PSD (its file, or the default's name), its band and
/// rms, and the signal synthesized from it.
#[derive(Serialize)]
struct VibrationLoad {
    psd: String,
    band_hz: (f64, f64),
    rms_m_s2: f64,
    duration_s: f64,
    sample_rate_hz: f64,
    seed: u64,
    after_s: f64,
}

/// `--peak`: positive, and within the base acceleration the model takes (the FMU's base_ax and
/// base_ay range, `simulate --base-ax`'s, a shock study's).
fn base_peak(s: &str) -> Result<f64, String> {
    let v = positive(s)?;
    if v <= MAX_BASE_ACCELERATION {
        Ok(v)
    } else {
        Err(format!(
            "`{s}` m/s2 is beyond {MAX_BASE_ACCELERATION} m/s2 (1000 g), the base acceleration the model takes"
        ))
    }
}

/// `--duration-ms`: positive, and at most a shock study's longest pulse.
fn pulse_duration_ms(s: &str) -> Result<f64, String> {
    positive_at_most(
        s,
        (MAX_SHOCK_DURATION * 1e3, "ms"),
        "the longest shock pulse, here and in a shock study",
    )
}

/// `--after`: positive, and at most a shock study's longest settling time.
fn settle_after(s: &str) -> Result<f64, String> {
    positive_at_most(
        s,
        (MAX_SETTLE_AFTER, "s"),
        "the longest settling time after a load, here and in a shock study",
    )
}

/// The directions asked for, or `default`. One direction given twice (`45,45`, `+x,0`,
/// `0,360`) is refused: its cases would count twice in the held count.
fn directions(a: &LoadArgs, default: &[&str]) -> Result<Vec<(String, BaseAccel)>, String> {
    let names: Vec<String> = if a.direction.is_empty() {
        default.iter().map(|s| s.to_string()).collect()
    } else {
        a.direction.clone()
    };
    let dirs = names
        .into_iter()
        .map(|n| vehicle::direction(&n).map(|d| (n, d)))
        .collect::<Result<Vec<_>, _>>()?;
    for (i, (name, d)) in dirs.iter().enumerate() {
        // unit vectors: the same direction to rounding of the angle's cosine and sine
        if let Some((first, _)) = dirs[..i]
            .iter()
            .find(|(_, e)| (d.ax - e.ax).hypot(d.ay - e.ay) < 1e-9)
        {
            return Err(format!(
                "--direction `{name}` is the direction `{first}` again: give each once"
            ));
        }
    }
    Ok(dirs)
}

/// Every gear, lever alone and with the robot, under each direction's signal.
fn run_all(
    cfg: &Config,
    detent: Arc<Detent>,
    signals: &[(String, BaseSignal)],
    after: f64,
) -> Result<Vec<LoadRow>, String> {
    let cases: Vec<(usize, usize, bool)> = (0..signals.len())
        .flat_map(|s| (0..detent.gears.len()).flat_map(move |g| [(s, g, true), (s, g, false)]))
        .collect();
    cases
        .par_iter()
        .map(|&(s, g, robot)| {
            let cfg = Config {
                robot_attached: robot,
                ..cfg.clone()
            };
            vehicle::load_test(&cfg, detent.clone(), g, &signals[s].1, after)
                .map(|outcome| LoadRow {
                    direction: signals[s].0.clone(),
                    outcome,
                })
                .map_err(|e| {
                    format!(
                        "{} along {}, robot {}: {e}",
                        detent.gears[g].name,
                        signals[s].0,
                        if robot { "attached" } else { "detached" }
                    )
                })
        })
        .collect()
}

fn print_rows(
    cli: &Global,
    title: &str,
    load: impl Serialize,
    rows: &[LoadRow],
) -> Result<(), String> {
    let held = rows.iter().filter(|r| r.outcome.held).count();
    if cli.json {
        return print_json(&LoadReport {
            load,
            held_cases: held,
            cases: rows,
        });
    }
    out!("{title}");
    out!(
        "{:<9} {:<4} {:<8} {:<5} {:<6} {:>15} {:>9}",
        "direction",
        "gear",
        "robot",
        "held",
        "final",
        "excursion (deg)",
        "end stop"
    );
    for r in rows {
        let o = &r.outcome;
        out!(
            "{:<9} {:<4} {:<8} {:<5} {:<6} {:>15.4} {:>9}",
            r.direction,
            o.gear,
            if o.robot_attached {
                "attached"
            } else {
                "alone"
            },
            if o.held { "yes" } else { "NO" },
            o.final_gear,
            o.excursion_deg,
            o.end_stop_hits
        );
    }
    out!(
        "{held} of {} cases held their gear{}",
        rows.len(),
        if held < rows.len() {
            " (NO: jumped out)"
        } else {
            ""
        }
    );
    Ok(())
}

pub fn shock(cli: &Global, a: &ShockArgs) -> Result<(), String> {
    let (cfg, detent) = (cli.config()?, cli.detent()?);
    let signals: Vec<(String, BaseSignal)> = directions(&a.load, &["+x", "-x", "+y", "-y"])?
        .into_iter()
        .map(|(n, d)| {
            (
                n,
                BaseSignal::half_sine(a.peak, a.duration_ms * 1e-3, d, 0.0),
            )
        })
        .collect();
    let rows = run_all(&cfg, detent, &signals, a.load.after)?;
    print_rows(
        cli,
        &format!(
            "Shock: half-sine {} m/s2 for {} ms on the base, the lever at rest in each gear",
            a.peak, a.duration_ms
        ),
        ShockLoad {
            shape: "half-sine",
            peak_m_s2: a.peak,
            duration_ms: a.duration_ms,
            after_s: a.load.after,
        },
        &rows,
    )
}

pub fn vibration(cli: &Global, a: &VibrationArgs) -> Result<(), String> {
    let psd = match &a.psd {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            Psd::parse_csv(&text, &path.display().to_string())?
        }
        None => Psd::iso_16750_3_vehicle_body(),
    };
    let (cfg, detent) = (cli.config()?, cli.detent()?);
    let series = psd.synthesize(a.duration, a.sample_rate, a.seed)?;
    let dirs = directions(&a.load, &["+x", "+y"])?;
    if let Some(path) = &a.write_signal {
        let signal = BaseSignal::along(&series, a.sample_rate, dirs[0].1, 0.0);
        write_signal(path, &signal)?;
        eprintln!("wrote {} ({} samples)", path.display(), series.len() + 2);
    }
    let signals: Vec<(String, BaseSignal)> = dirs
        .into_iter()
        .map(|(n, d)| (n, BaseSignal::along(&series, a.sample_rate, d, 0.0)))
        .collect();
    let rows = run_all(&cfg, detent, &signals, a.load.after)?;
    let (lo, hi) = psd.band();
    print_rows(
        cli,
        &format!(
            "Random vibration: {lo}-{hi} Hz, {:.2} m/s2 rms, {} s at {} Hz (seed {}), the lever at rest in each gear",
            psd.rms(),
            a.duration,
            a.sample_rate,
            a.seed
        ),
        VibrationLoad {
            psd: a.psd.as_ref().map_or(DEFAULT_PSD.to_string(), |p| {
                p.display().to_string()
            }),
            band_hz: (lo, hi),
            rms_m_s2: psd.rms(),
            duration_s: a.duration,
            sample_rate_hz: a.sample_rate,
            seed: a.seed,
            after_s: a.load.after,
        },
        &rows,
    )
}

/// A base-acceleration CSV, the format `simulate --base-acceleration` reads.
fn write_signal(path: &PathBuf, signal: &BaseSignal) -> Result<(), String> {
    let io = |e: std::io::Error| format!("{}: {e}", path.display());
    let f = std::fs::File::create(path).map_err(io)?;
    let mut w = std::io::BufWriter::new(f);
    writeln!(w, "{}", vehicle::BASE_COLUMNS.join(",")).map_err(io)?;
    for (t, a) in signal.samples() {
        writeln!(w, "{t:.9},{:.9e},{:.9e}", a.ax, a.ay).map_err(io)?;
    }
    w.flush().map_err(io)
}
