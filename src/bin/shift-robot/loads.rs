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
    /// How many signals, of the seeds from --seed on (up to 10000): each case is run under
    /// each, and the table gives in how many it held its gear, the gears it ended in and its
    /// median and largest excursion. One seed's outcome is one sample of a random load.
    #[arg(long, default_value_t = 1, value_parser = seed_count, allow_hyphen_values = true)]
    pub seeds: u64,
    /// Write the synthesized signal along the first direction as a base-acceleration CSV
    /// (time_s,ax_mps2,ay_mps2, what `simulate --base-acceleration` reads); with one seed only.
    #[arg(long, value_name = "FILE")]
    pub write_signal: Option<PathBuf>,
    #[command(flatten)]
    pub load: LoadArgs,
}

/// One row of a load test, for `--json`: a case under one direction's load (and for a
/// vibration, one seed's signal).
#[derive(Serialize)]
pub struct LoadRow {
    pub direction: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    #[serde(flatten)]
    pub outcome: LoadOutcome,
}

/// A load test for `--json`: the load, as the text's title says it, how many of the cases held
/// their gear (a vibration's: under every seed), a row per case and seed, and for a vibration
/// each case over its seeds.
#[derive(Serialize)]
struct LoadReport<'a, L: Serialize> {
    load: L,
    held_cases: usize,
    cases: &'a [LoadRow],
    #[serde(skip_serializing_if = "Option::is_none")]
    by_case: Option<Vec<CaseOverSeeds>>,
}

/// One case (direction, gear, robot) of a vibration test over its seeds.
#[derive(Serialize)]
struct CaseOverSeeds {
    direction: String,
    gear: String,
    robot_attached: bool,
    seeds: usize,
    /// Under how many seeds the lever held the gear.
    held_seeds: usize,
    /// The gears it ended in, each with the number of seeds, in the plate's order.
    final_gears: Vec<GearCount>,
    excursion_deg_median: f64,
    excursion_deg_max: f64,
    end_stop_hits_min: u32,
    end_stop_hits_max: u32,
}

#[derive(Serialize)]
struct GearCount {
    gear: String,
    seeds: usize,
}

/// Most seeds `vibration --seeds` takes: each is a signal of its own and a run of every case.
const MAX_SEEDS: u64 = 10_000;

/// `--seeds`: 1 to [`MAX_SEEDS`].
fn seed_count(s: &str) -> Result<u64, String> {
    match s.parse::<u64>() {
        Ok(n) if (1..=MAX_SEEDS).contains(&n) => Ok(n),
        _ => Err(format!(
            "`{s}` is not a number of seeds from 1 to {MAX_SEEDS}"
        )),
    }
}

/// Each case of `rows` (in the order of its first row) over the seeds it was run under; `gears`
/// the plate's gear names, in order.
fn over_seeds(rows: &[LoadRow], gears: &[String]) -> Vec<CaseOverSeeds> {
    let mut cases: Vec<(&LoadRow, Vec<&LoadOutcome>)> = Vec::new();
    for r in rows {
        let same = |(c, _): &&mut (&LoadRow, Vec<&LoadOutcome>)| {
            c.direction == r.direction
                && c.outcome.gear == r.outcome.gear
                && c.outcome.robot_attached == r.outcome.robot_attached
        };
        match cases.iter_mut().find(same) {
            Some((_, runs)) => runs.push(&r.outcome),
            None => cases.push((r, vec![&r.outcome])),
        }
    }
    cases
        .into_iter()
        .map(|(first, runs)| {
            let mut excursions: Vec<f64> = runs.iter().map(|o| o.excursion_deg).collect();
            excursions.sort_by(f64::total_cmp);
            let n = excursions.len();
            let hits = runs.iter().map(|o| o.end_stop_hits);
            CaseOverSeeds {
                direction: first.direction.clone(),
                gear: first.outcome.gear.clone(),
                robot_attached: first.outcome.robot_attached,
                seeds: n,
                held_seeds: runs.iter().filter(|o| o.held).count(),
                final_gears: gears
                    .iter()
                    .map(|g| GearCount {
                        gear: g.clone(),
                        seeds: runs.iter().filter(|o| &o.final_gear == g).count(),
                    })
                    .filter(|c| c.seeds > 0)
                    .collect(),
                excursion_deg_median: (excursions[(n - 1) / 2] + excursions[n / 2]) / 2.0,
                excursion_deg_max: excursions[n - 1],
                end_stop_hits_min: hits.clone().min().unwrap_or(0),
                end_stop_hits_max: hits.max().unwrap_or(0),
            }
        })
        .collect()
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
    /// The first seed, and how many.
    seed: u64,
    seeds: u64,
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

/// Every gear, lever alone and with the robot, under each direction's signal (synthesized
/// from `seed`, for a vibration), on `pool`.
fn run_all(
    pool: &rayon::ThreadPool,
    cfg: &Config,
    detent: Arc<Detent>,
    signals: &[(String, BaseSignal)],
    seed: Option<u64>,
    after: f64,
) -> Result<Vec<LoadRow>, String> {
    let cases: Vec<(usize, usize, bool)> = (0..signals.len())
        .flat_map(|s| (0..detent.gears.len()).flat_map(move |g| [(s, g, true), (s, g, false)]))
        .collect();
    pool.install(|| {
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
                        seed,
                        outcome,
                    })
                    .map_err(|e| {
                        format!(
                            "{} along {}{}, robot {}: {e}",
                            detent.gears[g].name,
                            signals[s].0,
                            seed.map_or(String::new(), |k| format!(" (seed {k})")),
                            if robot { "attached" } else { "detached" }
                        )
                    })
            })
            .collect()
    })
}

fn robot_word(attached: bool) -> &'static str {
    if attached {
        "attached"
    } else {
        "alone"
    }
}

/// The table of a load test (or its JSON): a row per case, or with several seeds a row per
/// case over them; the last line, how many cases held their gear (under every seed).
fn print_rows(
    cli: &Global,
    title: &str,
    load: impl Serialize,
    rows: &[LoadRow],
    by_case: Option<Vec<CaseOverSeeds>>,
) -> Result<(), String> {
    let (held, cases, every_seed) = match &by_case {
        Some(c) => {
            let n = c.first().map_or(1, |c| c.seeds);
            let held = c.iter().filter(|c| c.held_seeds == c.seeds).count();
            (held, c.len(), (n > 1).then_some(n))
        }
        None => (
            rows.iter().filter(|r| r.outcome.held).count(),
            rows.len(),
            None,
        ),
    };
    if cli.json {
        return print_json(&LoadReport {
            load,
            held_cases: held,
            cases: rows,
            by_case,
        });
    }
    out!("{title}");
    match (every_seed, &by_case) {
        (Some(_), Some(by_case)) => {
            out!(
                "{:<9} {:<4} {:<8} {:>9} {:>16} {:>8} {:>9}  {}",
                "direction",
                "gear",
                "robot",
                "held",
                "excursion median",
                "max",
                "end stop",
                "final gears (seeds)"
            );
            for c in by_case {
                let finals: Vec<String> = c
                    .final_gears
                    .iter()
                    .map(|f| format!("{} {}", f.gear, f.seeds))
                    .collect();
                out!(
                    "{:<9} {:<4} {:<8} {:>9} {:>16.4} {:>8.4} {:>9}  {}",
                    c.direction,
                    c.gear,
                    robot_word(c.robot_attached),
                    format!("{}/{}", c.held_seeds, c.seeds),
                    c.excursion_deg_median,
                    c.excursion_deg_max,
                    format!("{}-{}", c.end_stop_hits_min, c.end_stop_hits_max),
                    finals.join(", ")
                );
            }
        }
        _ => {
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
                    robot_word(o.robot_attached),
                    if o.held { "yes" } else { "NO" },
                    o.final_gear,
                    o.excursion_deg,
                    o.end_stop_hits
                );
            }
        }
    }
    out!(
        "{held} of {cases} cases held their gear{}{}",
        every_seed.map_or(String::new(), |n| format!(" under all {n} seeds")),
        if held < cases && every_seed.is_none() {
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
    let rows = run_all(
        &thread_pool(None)?,
        &cfg,
        detent,
        &signals,
        None,
        a.load.after,
    )?;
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
        None,
    )
}

pub fn vibration(cli: &Global, a: &VibrationArgs) -> Result<(), String> {
    let last_seed = a.seed.checked_add(a.seeds - 1).ok_or_else(|| {
        format!(
            "--seed {} with --seeds {} runs past the largest seed, {}",
            a.seed,
            a.seeds,
            u64::MAX
        )
    })?;
    if a.seeds > 1 && a.write_signal.is_some() {
        return Err(format!(
            "--write-signal writes one seed's signal, and --seeds {} asks for {}: give it without --seeds",
            a.seeds, a.seeds
        ));
    }
    let psd = match &a.psd {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            Psd::parse_csv(&text, &path.display().to_string())?
        }
        None => Psd::iso_16750_3_vehicle_body(),
    };
    let (cfg, detent) = (cli.config()?, cli.detent()?);
    let dirs = directions(&a.load, &["+x", "+y"])?;
    let (pool, mut rows) = (thread_pool(None)?, Vec::new());
    for seed in a.seed..=last_seed {
        // one seed's signals at a time: a signal is 16 bytes a sample
        let series = psd.synthesize(a.duration, a.sample_rate, seed)?;
        if let Some(path) = &a.write_signal {
            let signal = BaseSignal::along(&series, a.sample_rate, dirs[0].1, 0.0);
            write_signal(path, &signal)?;
            eprintln!("wrote {} ({} samples)", path.display(), series.len() + 2);
        }
        let signals: Vec<(String, BaseSignal)> = dirs
            .iter()
            .map(|(n, d)| {
                (
                    n.clone(),
                    BaseSignal::along(&series, a.sample_rate, *d, 0.0),
                )
            })
            .collect();
        rows.extend(run_all(
            &pool,
            &cfg,
            detent.clone(),
            &signals,
            Some(seed),
            a.load.after,
        )?);
    }
    let gears: Vec<String> = detent.gears.iter().map(|g| g.name.to_string()).collect();
    let by_case = over_seeds(&rows, &gears);
    let (lo, hi) = psd.band();
    let seeds = if a.seeds == 1 {
        format!("seed {}", a.seed)
    } else {
        format!("seeds {} to {last_seed}", a.seed)
    };
    print_rows(
        cli,
        &format!(
            "Random vibration: {lo}-{hi} Hz, {:.2} m/s2 rms, {} s at {} Hz ({seeds}), the lever at rest in each gear",
            psd.rms(),
            a.duration,
            a.sample_rate,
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
            seeds: a.seeds,
            after_s: a.load.after,
        },
        &rows,
        Some(by_case),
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
