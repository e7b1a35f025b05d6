//! The study's summary (per grid point: probabilities with Wilson intervals, the settle-time
//! spread, the recommended point) and its results table (CSV, one row per run), written by the
//! native runner and read back from any other runner (the FMU on a Dask cluster).

use super::run::{PlannedRun, RunOutcome};
use super::spec::{Study, BLOCK_AXIS};
use serde::Serialize;

/// A probability estimated from `hits` of `n`, with its 95 % Wilson score interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Proportion {
    pub p: f64,
    pub low: f64,
    pub high: f64,
}

impl Proportion {
    pub fn of(hits: usize, n: usize) -> Proportion {
        if n == 0 {
            return Proportion {
                p: f64::NAN,
                low: 0.0,
                high: 1.0,
            };
        }
        let z = 1.959_963_984_540_054;
        let (k, n) = (hits as f64, n as f64);
        let p = k / n;
        let denom = 1.0 + z * z / n;
        let centre = (p + z * z / (2.0 * n)) / denom;
        let half = z / denom * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt();
        Proportion {
            p,
            low: (centre - half).max(0.0),
            high: (centre + half).min(1.0),
        }
    }
}

/// Distribution of the settle time over the runs that settled (s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Spread {
    pub mean: f64,
    pub p05: f64,
    pub median: f64,
    pub p95: f64,
    pub max: f64,
}

impl Spread {
    fn of(mut v: Vec<f64>) -> Option<Spread> {
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let q = |p: f64| {
            // linear interpolation between order statistics
            let x = p * (v.len() - 1) as f64;
            let (i, f) = (x.floor() as usize, x - x.floor());
            v[i] + (v[(i + 1).min(v.len() - 1)] - v[i]) * f
        };
        Some(Spread {
            mean: v.iter().sum::<f64>() / v.len() as f64,
            p05: q(0.05),
            median: q(0.5),
            p95: q(0.95),
            max: v[v.len() - 1],
        })
    }
}

/// One grid point's summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PointSummary {
    pub grid_point: usize,
    /// The grid's values by axis name.
    pub values: Vec<(String, f64)>,
    pub runs: usize,
    /// Runs without an outcome (parameters refused, the lever left the plate).
    pub failed: usize,
    pub target_gear: Proportion,
    /// At rest past the target gear.
    pub gear_skip: Proportion,
    /// At rest before the target gear: released too early, the lever fell back or stayed.
    pub fall_back: Proportion,
    pub secondary_collision: Proportion,
    /// Exactly one impact on the limit block and at rest in the target gear.
    pub single_hit_in_target: Proportion,
    pub settle_time: Option<Spread>,
    /// A shock study: the lever left its gear.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_out: Option<Proportion>,
    /// A shock study: the largest distance from the notch (deg) over the runs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub excursion_deg: Option<Spread>,
}

/// The whole summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub study: String,
    /// The process, or the shock test, every run is.
    pub process: String,
    pub samples: usize,
    pub seed: u64,
    pub points: Vec<PointSummary>,
    /// The grid point with the highest probability of a single hit in the target gear (ties:
    /// the higher lower bound, then the later point: on an ascending block axis the position
    /// closest to the gear, sweep-limit's rule).
    pub recommended: Option<usize>,
    /// Its block position, when the grid sweeps `limit_block_lever_angle_deg`.
    pub recommended_lever_angle_deg: Option<f64>,
    /// The same position as the passive-joint angle the block is set at
    /// (`limit_block_joint_angle`, for the process's nominal start).
    pub recommended_joint_angle_deg: Option<f64>,
}

/// Summarize the outcomes (in the plan's order).
pub fn summarize(study: &Study, runs: &[PlannedRun], outcomes: &[RunOutcome]) -> Summary {
    let mut points = Vec::new();
    for g in 0..study.grid_points() {
        let here: Vec<&RunOutcome> = runs
            .iter()
            .zip(outcomes)
            .filter(|(r, _)| r.grid_point == g)
            .map(|(_, o)| o)
            .collect();
        let ok: Vec<&&RunOutcome> = here.iter().filter(|o| o.error.is_none()).collect();
        let n = here.len();
        let count = |f: &dyn Fn(&RunOutcome) -> bool| here.iter().filter(|o| f(o)).count();
        points.push(PointSummary {
            grid_point: g,
            values: study
                .grid
                .iter()
                .map(|a| a.name.clone())
                .zip(study.grid_values(g))
                .collect(),
            runs: n,
            failed: n - ok.len(),
            target_gear: Proportion::of(
                count(&|o| o.error.is_none() && o.gear == o.target_gear),
                n,
            ),
            gear_skip: Proportion::of(count(&|o| o.error.is_none() && o.gear_skip), n),
            fall_back: Proportion::of(count(&|o| o.error.is_none() && o.fall_back), n),
            secondary_collision: Proportion::of(
                count(&|o| o.error.is_none() && o.secondary_collision),
                n,
            ),
            single_hit_in_target: Proportion::of(count(&|o| o.single_hit_in_target()), n),
            settle_time: Spread::of(
                ok.iter()
                    .filter(|o| o.settled && o.settle_time >= 0.0)
                    .map(|o| o.settle_time)
                    .collect(),
            ),
            jump_out: study
                .shock
                .as_ref()
                .map(|_| Proportion::of(count(&|o| o.error.is_none() && !o.held), n)),
            excursion_deg: study
                .shock
                .as_ref()
                .and_then(|_| Spread::of(ok.iter().map(|o| o.excursion_deg).collect())),
        });
    }
    // a shock study recommends the point least likely to jump out (ties: the lower upper bound)
    let least_jump = points
        .iter()
        .filter_map(|p| p.jump_out.map(|j| (p.grid_point, j)))
        .min_by(|a, b| {
            (a.1.p, a.1.high)
                .partial_cmp(&(b.1.p, b.1.high))
                .expect("finite")
        })
        .map(|(g, _)| g);
    let recommended = points
        .iter()
        .filter(|p| p.single_hit_in_target.p > 0.0 && study.shock.is_none())
        .fold(None::<&PointSummary>, |best, p| match best {
            Some(b)
                if (b.single_hit_in_target.p, b.single_hit_in_target.low)
                    > (p.single_hit_in_target.p, p.single_hit_in_target.low) =>
            {
                Some(b)
            }
            _ => Some(p),
        })
        .map(|p| p.grid_point)
        .or(least_jump);
    let axis = study.grid.iter().position(|a| a.name == BLOCK_AXIS);
    let lever = recommended.zip(axis).map(|(g, k)| study.grid_values(g)[k]);
    let base = &study.base.config;
    Summary {
        recommended_joint_angle_deg: lever.map(|q| {
            crate::model::scenario::joint_angle_for_lever(base, base.phi0, q * crate::physics::DEG)
                / crate::physics::DEG
        }),
        study: study.name.clone(),
        process: match (&study.process, &study.shock) {
            (Some(p), _) => p.name().to_string(),
            (None, Some(s)) => s.title(),
            (None, None) => String::new(),
        },
        samples: study.samples,
        seed: study.seed,
        recommended_lever_angle_deg: lever,
        recommended,
        points,
    }
}

/// The results table's columns: run, grid point, sample, the grid's axes, then every FMU start
/// value the runs set (their start values, phi0 always), then the study's outcomes and `error`.
pub fn header(study: &Study, runs: &[PlannedRun]) -> Vec<String> {
    let mut h: Vec<String> = ["run", "grid_point", "sample"].map(String::from).to_vec();
    h.extend(study.grid.iter().map(|a| a.name.clone()));
    h.extend(value_columns(study, runs).iter().map(|n| n.to_string()));
    h
}

/// The start-value columns: the FMU variables the runs set, less the grid's axes.
fn value_columns(study: &Study, runs: &[PlannedRun]) -> Vec<&'static str> {
    super::run::start_value_names(study, runs)
        .into_iter()
        .filter(|n| !study.grid.iter().any(|a| a.name == *n))
        .collect()
}

fn outcome_cells(study: &Study, o: &RunOutcome) -> Vec<String> {
    study
        .outcomes
        .iter()
        .map(|k| match *k {
            "gear" => o.gear.to_string(),
            "target_gear" => o.target_gear.to_string(),
            "gear_skip" => (o.gear_skip as u8).to_string(),
            "fall_back" => (o.fall_back as u8).to_string(),
            "limit_hits" => o.limit_hits.to_string(),
            "secondary_collision" => (o.secondary_collision as u8).to_string(),
            "settled" => (o.settled as u8).to_string(),
            "settle_time" => format!("{:?}", o.settle_time),
            "held" => (o.held as u8).to_string(),
            "excursion" => format!("{:?}", o.excursion_deg),
            _ => format!("{:?}", o.final_angle_deg),
        })
        .collect()
}

fn input_cells(study: &Study, r: &PlannedRun, columns: &[&str]) -> Vec<String> {
    let mut c = vec![
        r.run.to_string(),
        r.grid_point.to_string(),
        r.sample.to_string(),
    ];
    c.extend(r.grid.iter().map(|v| format!("{v:?}")));
    c.extend(super::run::start_values(study, r, columns));
    c
}

/// A cell of the plan must survive CSV as it is.
fn check_cells(cells: &[String]) -> Result<(), String> {
    match cells.iter().find(|c| c.contains([',', '"', '\n', '\r'])) {
        Some(c) => Err(format!(
            "the value `{c}` has a comma, quote or line break, which the plan's CSV cannot hold (a plate's path, say: move the file)"
        )),
        None => Ok(()),
    }
}

/// Why a shock study has no plan for another runner, and reads no other runner's results.
const NATIVE_ONLY: &str = "a shock study runs natively (shift-robot study): its runs drive the base acceleration between the FMU's steps, which the plan for another runner does not carry";

/// The plan as CSV (inputs only): what another runner needs to run the study.
pub fn plan_csv(study: &Study, runs: &[PlannedRun]) -> Result<String, String> {
    if study.shock.is_some() {
        return Err(NATIVE_ONLY.into());
    }
    let columns = value_columns(study, runs);
    let mut out = header(study, runs).join(",") + "\n";
    for r in runs {
        let cells = input_cells(study, r, &columns);
        check_cells(&cells)?;
        out += &cells.join(",");
        out.push('\n');
    }
    Ok(out)
}

/// The results table as CSV: inputs and outcomes, one row per run.
pub fn results_csv(study: &Study, runs: &[PlannedRun], outcomes: &[RunOutcome]) -> String {
    let mut h = header(study, runs);
    h.extend(study.outcomes.iter().map(|s| {
        if *s == "final_angle" || *s == "excursion" {
            format!("{s}_deg")
        } else {
            s.to_string()
        }
    }));
    h.push("error".into());
    let columns = value_columns(study, runs);
    let mut out = h.join(",") + "\n";
    for (r, o) in runs.iter().zip(outcomes) {
        let mut cells = input_cells(study, r, &columns);
        cells.extend(outcome_cells(study, o));
        cells.push(o.error.as_deref().unwrap_or("").replace([',', '\n'], ";"));
        out += &cells.join(",");
        out.push('\n');
    }
    out
}

/// Read the outcomes back from a results table of this study (written by any runner), checking
/// that its runs are the plan's; errors name the file and line.
pub fn read_results(
    study: &Study,
    runs: &[PlannedRun],
    text: &str,
    file: &str,
) -> Result<Vec<RunOutcome>, String> {
    if study.shock.is_some() {
        return Err(NATIVE_ONLY.into());
    }
    let plan_header = header(study, runs);
    let columns = value_columns(study, runs);
    let mut lines = text.lines().enumerate();
    let (_, head) = lines
        .next()
        .ok_or_else(|| format!("{file}: file is empty"))?;
    let cols: Vec<&str> = head.split(',').collect();
    let col = |name: &str| {
        cols.iter()
            .position(|c| *c == name)
            .ok_or_else(|| format!("{file}:1: no column `{name}`"))
    };
    let need = [
        "gear",
        "target_gear",
        "gear_skip",
        "limit_hits",
        "settled",
        "settle_time",
    ];
    let idx: Vec<usize> = need.iter().map(|n| col(n)).collect::<Result<_, _>>()?;
    let (c_run, c_angle, c_err) = (col("run")?, col("final_angle_deg").ok(), col("error")?);
    let mut out = Vec::with_capacity(runs.len());
    for (i, line) in lines {
        let at = |m: String| format!("{file}:{}: {m}", i + 1);
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != cols.len() {
            return Err(at(format!(
                "{} cells, the header has {}",
                cells.len(),
                cols.len()
            )));
        }
        let run: usize = cells[c_run]
            .parse()
            .map_err(|_| at(format!("run `{}`", cells[c_run])))?;
        // the run's inputs are the plan's, cell for cell: a table of another study (another
        // process, seed, grid, plate or tolerance) is refused
        if let Some(r) = runs.get(run) {
            for (name, want) in plan_header.iter().zip(input_cells(study, r, &columns)) {
                let got = cols
                    .iter()
                    .position(|c| c == name)
                    .map(|k| cells[k])
                    .ok_or_else(|| {
                        format!("{file}:1: no column `{name}`: not a table of this study")
                    })?;
                let same = got == want
                    || matches!((got.parse::<f64>(), want.parse::<f64>()), (Ok(a), Ok(b)) if a == b);
                if !same {
                    return Err(at(format!(
                        "run {run} has {name} = {got}, this study's plan has {want}: a results table of another study"
                    )));
                }
            }
        }
        if run != out.len() || run >= runs.len() {
            return Err(at(format!(
                "run {run} out of the plan's order (expected {})",
                out.len()
            )));
        }
        let num = |k: usize| -> Result<f64, String> {
            cells[k]
                .parse::<f64>()
                .map_err(|_| at(format!("`{}` is not a number", cells[k])))
        };
        let v: Vec<f64> = idx.iter().map(|&k| num(k)).collect::<Result<_, _>>()?;
        let error = Some(cells[c_err].to_string()).filter(|e| !e.is_empty());
        out.push(RunOutcome {
            gear: v[0] as i32,
            target_gear: v[1] as i32,
            // both from the gears, so a table without the columns reads the same
            gear_skip: v[4] != 0.0 && v[0] > v[1],
            fall_back: v[4] != 0.0 && v[0] < v[1],
            limit_hits: v[3] as i32,
            secondary_collision: v[3] > 1.0,
            settled: v[4] != 0.0,
            settle_time: v[5],
            final_angle_deg: match c_angle {
                Some(k) => num(k)?,
                None => f64::NAN,
            },
            held: false,
            excursion_deg: -1.0,
            error,
        });
    }
    if out.len() != runs.len() {
        return Err(format!(
            "{file}: {} runs, the plan has {}",
            out.len(),
            runs.len()
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_interval_matches_the_textbook_values() {
        // 8 of 10: 0.8 in [0.4902, 0.9433] (Wilson 1927; Newcombe 1998, table I)
        let p = Proportion::of(8, 10);
        assert!(
            (p.low - 0.4902).abs() < 1e-4 && (p.high - 0.9433).abs() < 1e-4,
            "{p:?}"
        );
        let p = Proportion::of(0, 20);
        assert_eq!(p.low, 0.0);
        assert!((p.high - 0.1611).abs() < 1e-4, "{p:?}");
    }

    #[test]
    fn spread_interpolates_between_order_statistics() {
        let s = Spread::of((0..=100).map(|i| i as f64).collect()).unwrap();
        assert_eq!(
            (s.p05, s.median, s.p95, s.max, s.mean),
            (5.0, 50.0, 95.0, 100.0, 50.0)
        );
    }
}
