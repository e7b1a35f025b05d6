//! The runs of a study: the plan (every run's parameter values, drawn from keyed random streams
//! so that run `i` is the same whatever the thread or the machine that runs it) and the native
//! runner (rayon over every core; the radius tables that runs share are built once).

use super::spec::{set, Study, BLOCK_AXIS};
use crate::fmu::schema::by_name;
use crate::fmus::shift_robot::variables::VARIABLES;
use crate::model::scenario::{self, joint_angle_for_lever};
use crate::model::Settings;
use crate::physics::detent::{GridKey, GridTables, NodeMemory, RadiusTable};
use crate::physics::{Detent, Dimensions, Profile, DEG};
use crate::random::Random;
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::Arc;

/// One run: where it sits in the study and the FMU parameter values it sets (by name, SI).
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedRun {
    pub run: usize,
    pub grid_point: usize,
    pub sample: usize,
    /// The grid's values (the block axis in deg), in the study's axis order.
    pub grid: Vec<f64>,
    /// Every FMU parameter the run sets, in a fixed order: the fixed ones, the grid's, the
    /// uncertain ones, and `limit_block_enabled` / `limit_block_joint_angle` for the block axis.
    pub parameters: Vec<(String, f64)>,
}

/// How one run ended (the FMU's outputs of the same names; `final_angle` is `phi1` in deg).
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutcome {
    pub gear: i32,
    pub target_gear: i32,
    /// At rest past the target gear.
    pub gear_skip: bool,
    /// At rest before the target gear (fell back or stayed).
    pub fall_back: bool,
    pub limit_hits: i32,
    pub secondary_collision: bool,
    pub settled: bool,
    pub settle_time: f64,
    pub final_angle_deg: f64,
    /// A shock study: the lever stayed in its gear (`gear`, `target_gear` are the final gear and
    /// the gear tested).
    pub held: bool,
    /// A shock study: the largest distance from the gear's notch (deg); -1 in a process study.
    pub excursion_deg: f64,
    /// Why the run has no outcome (parameters refused, the lever left the plate).
    pub error: Option<String>,
}

impl RunOutcome {
    fn failed(e: String) -> RunOutcome {
        RunOutcome {
            gear: -1,
            target_gear: -1,
            gear_skip: false,
            fall_back: false,
            limit_hits: 0,
            secondary_collision: false,
            settled: false,
            settle_time: -1.0,
            final_angle_deg: f64::NAN,
            held: false,
            excursion_deg: -1.0,
            error: Some(e),
        }
    }

    /// Landed in the target gear after exactly one impact on the limit block.
    pub fn single_hit_in_target(&self) -> bool {
        self.error.is_none()
            && self.settled
            && !self.gear_skip
            && self.gear == self.target_gear
            && self.limit_hits == 1
    }
}

/// Every run of the study, grid point by grid point, each with the samples `0..samples`. Sample
/// `i` draws from stream `i` of the seed at every grid point (common random numbers: the grid
/// points are compared on the same shifters).
pub fn plan(study: &Study) -> Vec<PlannedRun> {
    let base = nominal_settings(study);
    let enables_block = names_block_angle(study);
    let draws: Vec<Vec<f64>> = (0..study.samples)
        .map(|i| {
            let mut rng = Random::stream(study.seed, i as u64);
            study
                .uncertain
                .iter()
                .map(|(_, d)| d.sample(&mut rng))
                .collect()
        })
        .collect();
    let mut runs = Vec::with_capacity(study.grid_points() * study.samples);
    for g in 0..study.grid_points() {
        let grid = study.grid_values(g);
        for (i, draw) in draws.iter().enumerate() {
            let mut parameters: Vec<(String, f64)> = study.fixed.clone();
            let mut block = None;
            for (axis, v) in study.grid.iter().zip(&grid) {
                if axis.name == BLOCK_AXIS {
                    block = Some(*v);
                } else {
                    parameters.push((axis.name.clone(), *v));
                }
            }
            for ((name, _), v) in study.uncertain.iter().zip(draw) {
                parameters.push((name.clone(), *v));
            }
            if enables_block {
                parameters.push(("limit_block_enabled".into(), 1.0));
            }
            if let Some(lever) = block {
                // the block is a part on the passive joint: its joint angle follows from the
                // nominal start, and the sampled start (release angle) changes where it engages
                let theta = joint_angle_for_lever(&base.config, base.config.phi0, lever * DEG);
                parameters.push(("limit_block_enabled".into(), 1.0));
                parameters.push(("limit_block_joint_angle".into(), theta));
            }
            runs.push(PlannedRun {
                run: runs.len(),
                grid_point: g,
                sample: i,
                grid: grid.clone(),
                parameters,
            });
        }
    }
    runs
}

/// Whether the study names the block by its joint angle and leaves `limit_block_enabled` to it: a
/// block placed by its joint angle is a block, so the study enables it in every run.
fn names_block_angle(study: &Study) -> bool {
    let names_block = study
        .fixed
        .iter()
        .map(|f| f.0.as_str())
        .chain(study.grid.iter().map(|a| a.name.as_str()))
        .chain(study.uncertain.iter().map(|u| u.0.as_str()))
        .any(|n| n == "limit_block_joint_angle");
    names_block && !study.fixed.iter().any(|f| f.0 == "limit_block_enabled")
}

/// The settings before a run's own values: the study's base with its fixed parameters (the
/// nominal shifter, from whose start the grid places the block).
fn nominal_settings(study: &Study) -> Settings {
    let mut base = study.base.clone();
    for (name, v) in &study.fixed {
        set(&mut base, name, *v);
    }
    base
}

/// What the study asks of its shifter, checked before any run on the nominal one (the base and
/// the fixed parameters on `plate`), whichever runner runs it: that it starts (a fixed block
/// inside the lever's travel, say), every block position of the grid inside the lever's travel
/// from the process's start ([`scenario::limit_block_for_lever`], as sweep-limit's), and the
/// shock's gear one of the plate's. A sampled start or part may still move a run out of it:
/// that run fails alone, with its reason.
pub fn check(study: &Study, plate: &Profile) -> Result<(), String> {
    let s = nominal_settings(study);
    s.validate().map_err(|e| e.to_string())?;
    // the block the runs have where the nominal has none: by the grid's lever angles, or by its
    // joint angle (an option of every run: a block without the robot is refused here, once)
    let placed_by = if study.grid.iter().any(|a| a.name == BLOCK_AXIS) {
        Some(format!("`{BLOCK_AXIS}` places a limit block"))
    } else {
        names_block_angle(study).then(|| "`limit_block_joint_angle` places a limit block".into())
    };
    if let Some(by) = placed_by {
        let with_block = crate::model::Config {
            limit_block_enabled: true,
            ..s.config.clone()
        };
        with_block
            .validate_relations()
            .map_err(|e| format!("{by}: {e}"))?;
    }
    let detent = Arc::new(Detent::new(plate, s.detent)?);
    match &study.shock {
        Some(shock) => {
            shock_gear(shock, &detent)?;
        }
        None => {
            crate::model::ShiftRobot::new(s.config.clone(), detent.clone(), s.inputs)
                .map_err(|e| e.to_string())?;
        }
    }
    for axis in study.grid.iter().filter(|a| a.name == BLOCK_AXIS) {
        for &v in &axis.values {
            scenario::limit_block_for_lever(&s.config, &detent, s.config.phi0, v * DEG)
                .map_err(|e| format!("`{BLOCK_AXIS}` = {v}: {e}"))?;
        }
    }
    Ok(())
}

/// The index of a shock study's gear on `detent`'s plate, or why it has none.
fn shock_gear(shock: &super::spec::Shock, detent: &Detent) -> Result<usize, String> {
    detent
        .gears
        .iter()
        .position(|g| g.name == shock.gear)
        .ok_or_else(|| {
            let names: Vec<&str> = detent.gears.iter().map(|g| g.name.as_str()).collect();
            format!(
                "gear `{}` is not one of the plate's gears ({})",
                shock.gear,
                names.join(", ")
            )
        })
}

/// The settings of one run: the study's base (the process's start and the command line's plate,
/// noise and tolerances), then the run's parameters. The native runner runs exactly these, and
/// the plan hands another runner every one of them that differs from the FMU's start values
/// ([`start_values`]): the two cannot drift apart.
pub fn settings_of(study: &Study, run: &PlannedRun) -> Settings {
    let mut s = study.base.clone();
    for (name, v) in &run.parameters {
        set(&mut s, name, *v);
    }
    s
}

/// The FMU variables a study's runs set, in table order: every setting that the study's base
/// or any run's parameters take from the FMU's start value, and `phi0` always (the process).
pub fn start_value_names(study: &Study, runs: &[PlannedRun]) -> Vec<&'static str> {
    let default = Settings::default();
    VARIABLES
        .iter()
        .filter(|v| v.is_setting())
        .filter(|v| {
            v.name == "phi0"
                || !v.same_setting(&study.base, &default)
                || runs
                    .first()
                    .is_some_and(|r| r.parameters.iter().any(|p| p.0 == v.name))
        })
        .map(|v| v.name)
        .collect()
}

/// The start values of `names` for a run, as the model description writes them (a Real in its
/// shortest exact form, a Boolean as `true`/`false`, a String as it is).
pub fn start_values(study: &Study, run: &PlannedRun, names: &[&str]) -> Vec<String> {
    let s = settings_of(study, run);
    names
        .iter()
        .map(|n| {
            by_name(VARIABLES, n)
                .and_then(|v| v.setting_text(&s))
                .unwrap_or_default()
        })
        .collect()
}

/// The key of a run's radius table: the ball and the measurement noise (nothing else changes it;
/// the plate is the study's).
fn table_key(s: &Settings) -> (u64, u64) {
    (
        s.detent.ball_radius.to_bits(),
        s.detent.profile_noise.to_bits(),
    )
}

/// At most this many distinct tables are built ahead and shared by every thread; a study with
/// more (an uncertain ball) gives each run its own, from a base table of its plate and noise by
/// the offset rule ([`RadiusTable::for_ball`]).
const SHARED_TABLES: usize = 64;

/// The tables runs share: by (ball, noise), or the grid ball's table a run's comes from
/// ([`Detent::plate_table`]).
struct Tables {
    shared: HashMap<(u64, u64), Arc<RadiusTable>>,
    bases: GridTables,
    /// The study's plate's dimensions, which every run's ball is checked against.
    dims: Dimensions,
}

/// Run one planned run natively, with its table from `tables` (shared, or from a base). A
/// table of its own keeps its nodes in `spare`, the memory of the thread's previous run's own
/// table, and leaves its own there for the next.
fn run_one(
    study: &Study,
    profile: &Profile,
    run: &PlannedRun,
    tables: &Tables,
    spare: &mut Option<NodeMemory>,
) -> RunOutcome {
    let s = settings_of(study, run);
    if let Err(e) = s.validate() {
        return RunOutcome::failed(e.to_string());
    }
    let key = table_key(&s);
    let table = match tables.shared.get(&key) {
        Some(t) => Ok(t.clone()),
        None => tables
            .bases
            .table(profile, &tables.dims, &s.detent, spare.take()),
    };
    let table = match table {
        Ok(t) => t,
        Err(e) => return RunOutcome::failed(e),
    };
    let detent = match Detent::from_table(table, s.detent, &profile.source) {
        Ok(d) => Arc::new(d),
        Err(e) => return RunOutcome::failed(e),
    };
    let outcome = match &study.shock {
        Some(shock) => shock_run(shock, &s, detent.clone()),
        None => passive_run(study, &s, detent.clone()),
    };
    if let Some(memory) = detent.into_memory() {
        *spare = Some(memory);
    }
    outcome
}

/// One run of a passive study: the passive process from the run's lever angle.
fn passive_run(study: &Study, s: &Settings, detent: Arc<Detent>) -> RunOutcome {
    match scenario::run_passive_on(
        &s.config,
        detent.clone(),
        s.inputs.base,
        study.t_end,
        f64::INFINITY,
        |_| {},
    ) {
        Ok(o) => RunOutcome {
            gear: detent.gear_index(o.final_angle_deg * DEG) as i32,
            target_gear: detent.target_gear(s.config.phi0) as i32,
            gear_skip: o.gear_skip,
            fall_back: o.fall_back,
            limit_hits: o.limit_hits as i32,
            secondary_collision: o.limit_hits > 1,
            settled: o.settled,
            settle_time: o.settle_time,
            final_angle_deg: o.final_angle_deg,
            held: false,
            excursion_deg: -1.0,
            error: None,
        },
        Err(e) => RunOutcome::failed(e.to_string()),
    }
}

/// One run of a shock study: the shock test in the study's gear on this run's shifter.
fn shock_run(shock: &super::spec::Shock, s: &Settings, detent: Arc<Detent>) -> RunOutcome {
    let gear = match shock_gear(shock, &detent) {
        Ok(g) => g,
        Err(e) => return RunOutcome::failed(e),
    };
    match crate::model::vehicle::load_test(
        &s.config,
        detent.clone(),
        gear,
        &shock.signal(),
        shock.after,
    ) {
        Ok(o) => RunOutcome {
            gear: detent.gear_index(o.final_angle_deg * DEG) as i32,
            target_gear: gear as i32,
            gear_skip: false,
            fall_back: false,
            limit_hits: 0,
            secondary_collision: false,
            settled: o.settled,
            settle_time: -1.0,
            final_angle_deg: o.final_angle_deg,
            held: o.held,
            excursion_deg: o.excursion_deg,
            error: None,
        },
        Err(e) => RunOutcome::failed(e.to_string()),
    }
}

/// Run every planned run on the current rayon pool; `progress` is called after each run.
/// The outcomes are in the plan's order, whatever the number of threads.
pub fn run_native(
    study: &Study,
    profile: &Profile,
    runs: &[PlannedRun],
    progress: &(dyn Fn() + Sync),
) -> Vec<RunOutcome> {
    // one base table per grid ball and noise, built once (in parallel), from the first run
    // there whose table builds: every other table of the study follows from one of them
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut group_of: HashMap<GridKey, usize> = HashMap::new();
    let mut keys: Vec<((u64, u64), usize)> = Vec::new();
    for (i, r) in runs.iter().enumerate() {
        let s = settings_of(study, r);
        let g = *group_of.entry(GridKey::of(&s.detent)).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push(i);
        let key = table_key(&s);
        if keys.len() <= SHARED_TABLES && !keys.iter().any(|k| k.0 == key) {
            keys.push((key, i));
        }
    }
    let build = |i: usize| {
        let s = settings_of(study, &runs[i]);
        s.validate().ok()?;
        let table = Detent::plate_table(profile, &s.detent).ok()?;
        Some((s.detent, Arc::new(table)))
    };
    let built: Vec<_> = groups
        .par_iter()
        .filter_map(|members| members.iter().find_map(|&i| build(i)))
        .collect();
    let mut tables = Tables {
        bases: GridTables::new(built.len()),
        shared: HashMap::new(),
        dims: profile.dimensions(),
    };
    for (params, table) in &built {
        tables.bases.keep(params, table);
    }
    // few distinct tables: each made once, from its base, and shared by every thread
    if keys.len() <= SHARED_TABLES {
        tables.shared = keys
            .par_iter()
            .filter_map(|&(key, i)| {
                let s = settings_of(study, &runs[i]);
                s.validate().ok()?;
                let table = tables.bases.table(profile, &tables.dims, &s.detent, None);
                table.ok().map(|t| (key, t))
            })
            .collect();
    }
    runs.par_iter()
        .map_init(
            || None,
            |spare, run| {
                let o = run_one(study, profile, run, &tables, spare);
                progress();
                o
            },
        )
        .collect()
}
