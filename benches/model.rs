//! Criterion benchmarks: one right-hand-side evaluation, one ND passive process at rel_tol 1e-8,
//! the eight runs of the paper's table, fmi2DoStep at 1 ms communication steps (through the
//! FMI instance layer), the rig: its whole test sequence natively and one controller step, and
//! the detent's set-up from the plate. Run with `cargo bench`; the README reports the figures as ratios.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use shift_robot::fmu::instance::Instance;
use shift_robot::model::scenario::{self, Process};
use shift_robot::model::{Config, Inputs, ShiftRobot};
use shift_robot::physics::{default_resources_dir, load_detent, Detent, DetentParams, DEG};
use std::sync::Arc;
use std::time::{Duration, Instant};

fn shifter() -> Arc<Detent> {
    Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            DetentParams::default(),
        )
        .unwrap(),
    )
}

fn model(c: &mut Criterion) {
    let det = shifter();
    let cfg = Config {
        phi0: Process::ND.phi0(),
        ..Default::default()
    };
    let m = ShiftRobot::new(cfg.clone(), det.clone(), Inputs::default()).unwrap();
    let y = [74.0 * DEG, -1.0, 0.0];
    c.bench_function("rhs_evaluation", |b| {
        b.iter(|| m.passive_rhs(black_box(-1.0), black_box(&y)).unwrap())
    });

    let nd = scenario::run_process(&cfg, det.clone(), Process::ND, true).unwrap();
    eprintln!(
        "ND process with the robot: {} right-hand-side evaluations",
        nd.rhs_evals
    );
    c.bench_function("nd_process_rel_tol_1e-8", |b| {
        b.iter(|| scenario::run_process(black_box(&cfg), det.clone(), Process::ND, true).unwrap())
    });
    let total: u64 = scenario::paper_table(&cfg, det.clone())
        .unwrap()
        .iter()
        .map(|(_, a, b)| a.rhs_evals + b.rhs_evals)
        .sum();
    eprintln!("paper table (8 runs): {total} right-hand-side evaluations");
    c.bench_function("paper_table_8_runs", |b| {
        b.iter(|| scenario::paper_table(black_box(&cfg), det.clone()).unwrap())
    });
}

/// An initialized instance running ND, with the resources of the crate.
fn nd_instance() -> Instance<ShiftRobot> {
    let uri = format!("file://{}", default_resources_dir().display());
    let mut inst = shift_robot::fmi2::new_instance::<ShiftRobot>(
        "bench",
        shift_robot::fmu::instance::FmuKind::CoSimulation,
        &shift_robot::fmi2::xml::guid::<shift_robot::model::ShiftRobot>(),
        Some(&uri),
        false,
    )
    .unwrap();
    inst.set_real(&[14], &[Process::ND.phi0()]).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

fn do_step(c: &mut Criterion) {
    // worst case over a whole ND process: every step timed on its own
    let mut inst = nd_instance();
    let mut worst = 0.0f64;
    let mut times = Vec::with_capacity(1000);
    for k in 0..1000 {
        let t0 = Instant::now();
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        let dt = t0.elapsed().as_secs_f64();
        worst = worst.max(dt);
        times.push(dt);
    }
    times.sort_by(|a, b| a.partial_cmp(b).unwrap());
    eprintln!(
        "fmi2DoStep at 1 ms over the ND process: median {:.2} us, worst {:.2} us (moving and settled steps)",
        times[500] * 1e6,
        worst * 1e6
    );
    // criterion: the first 300 steps (the lever moves, events occur)
    c.bench_function("do_step_1ms_x300_nd_moving", |b| {
        b.iter_batched(
            nd_instance,
            |mut inst| {
                for k in 0..300 {
                    inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
                }
                inst
            },
            criterion::BatchSize::SmallInput,
        )
    });
}

/// The rig's whole P-R-N-D-S sequence natively (controller and robot coupled in-process at
/// 1 ms, the limit block at 72.25 deg in ND), and one controller step through the FMI instance.
fn rig(c: &mut Criterion) {
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    use shift_robot::rig::{system, RigController, RigParams};
    let det = shifter();
    let cfg = Config::default();
    let limit = scenario::joint_angle_for_lever(&cfg, Process::ND.phi0(), 72.25 * DEG);
    let params = RigParams {
        crests: det.crests.clone().try_into().unwrap(),
        ..RigParams::default()
    };
    let sequence = || {
        let mut robot = system::robot_at_start(&cfg, det.clone(), 0, Some(limit)).unwrap();
        let mut ctrl = RigController::new(params.clone(), 0.0, robot.outputs().phi1).unwrap();
        system::run(&mut robot, &mut ctrl, 1e-3, 30.0, |_| {}).unwrap();
        assert_eq!(ctrl.records.len(), 4);
        ctrl.time()
    };
    eprintln!("rig sequence: {:.3} s simulated", sequence());
    c.bench_function("rig_sequence_prnds_1ms_native", |b| b.iter(sequence));
    let uri = format!("file://{}", default_resources_dir().display());
    let mut inst = shift_robot::fmi2::new_instance::<RigControllerFmu>(
        "bench",
        shift_robot::fmu::instance::FmuKind::CoSimulation,
        &shift_robot::fmi2::xml::guid::<RigControllerFmu>(),
        Some(&uri),
        false,
    )
    .unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut k = 0u64;
    c.bench_function("rig_controller_do_step", |b| {
        b.iter(|| {
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            k += 1;
        })
    });
}

/// Building the detent from the 801-point plate (spline, R(alpha) table, gears), against one ND
/// process: the offset-curve sweep, a new ball by the offset rule, the direct minimum the sweep
/// replaced, and a measured plate.
fn setup(c: &mut Criterion) {
    use shift_robot::physics::detent::RadiusTable;
    use shift_robot::physics::Profile;
    let profile = Profile::load(&default_resources_dir().join("detent_profile.csv")).unwrap();
    let p = DetentParams::default();
    // the set-up computes the nodes near the extrema of R; a run computes those it reads
    c.bench_function("detent_setup_offset_sweep", |b| {
        b.iter(|| Detent::new(black_box(&profile), p).unwrap())
    });
    c.bench_function("radius_table_offset_sweep_every_node", |b| {
        b.iter(|| {
            RadiusTable::new(black_box(&profile), p.ball_radius)
                .unwrap()
                .r_values()
        })
    });
    // a new ball on the same plate: the table from the shared one by the offset rule (its nodes
    // computed when read), then the gears; and the same with every node computed
    let base = Arc::new(RadiusTable::new(&profile, p.ball_radius).unwrap());
    let ball = DetentParams {
        ball_radius: p.ball_radius + 5e-6,
        ..p
    };
    // the plate's dimensions are found once for a study's runs, and once for an FMU's plate
    let dims = profile.dimensions();
    c.bench_function("detent_setup_new_ball_offset_rule", |b| {
        b.iter(|| {
            let t =
                Detent::plate_table_from(&base, black_box(&profile), &dims, &ball, None).unwrap();
            Detent::from_table(t, ball, "bench").unwrap()
        })
    });
    // as a study's runs on one thread: each table in the memory of the one before
    let mut spare = None;
    c.bench_function("detent_setup_new_ball_offset_rule_previous_memory", |b| {
        b.iter(|| {
            let t =
                Detent::plate_table_from(&base, black_box(&profile), &dims, &ball, spare.take())
                    .unwrap();
            let detent = Arc::new(Detent::from_table(t, ball, "bench").unwrap());
            spare = detent.into_memory();
        })
    });
    c.bench_function("radius_table_new_ball_offset_rule_every_node", |b| {
        b.iter(|| {
            base.for_ball(black_box(ball.ball_radius))
                .unwrap()
                .r_values()
        })
    });
    let mut noisy = profile.clone();
    let mut rng = shift_robot::random::Random::new(1);
    for q in noisy.points.iter_mut() {
        q.y += 5e-6 * rng.normal();
    }
    let smoothed = DetentParams {
        profile_noise: 5e-6,
        ..p
    };
    c.bench_function("detent_setup_measured_plate_5um", |b| {
        b.iter(|| Detent::new(black_box(&noisy), smoothed).unwrap())
    });
    let mut group = c.benchmark_group("slow");
    group.sample_size(10);
    group.bench_function("radius_table_direct_minimum", |b| {
        b.iter(|| RadiusTable::new_direct(black_box(&profile), p.ball_radius).unwrap())
    });
    group.finish();
}

/// Design studies: runs per second per core natively (the table shared, and a new ball in every
/// run), the shipped study against its grid without tolerances, the scaling from one thread to
/// two, and one run through the FMU's instance layer (reset, parameters, initialization, 50 ms
/// steps until the lever settles) against the native run.
fn study(c: &mut Criterion) {
    use shift_robot::physics::Profile;
    use shift_robot::study::{self, Study};
    let plate = Profile::load(&default_resources_dir().join("detent_profile.csv")).unwrap();
    let text = |ball: &str| {
        format!(
            "[study]\nprocess = \"ND\"\nsamples = 100\nseed = 1\n[grid]\nlimit_block_lever_angle_deg = [71.625]\n\
             [uncertain]\ndetent_k = {{ distribution = \"normal\", std = 381.0 }}\n\
             mu = {{ distribution = \"uniform\", low = 0.13, high = 0.17 }}\n\
             phi0 = {{ distribution = \"normal\", std = 5.236e-3 }}\n{ball}"
        )
    };
    let shared = Study::parse(&text(""), "shared").unwrap();
    let new_ball = Study::parse(
        &text("detent_ball_radius = { distribution = \"normal\", std = 5.0e-6 }\n"),
        "ball",
    )
    .unwrap();
    let pool = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let (one, two) = (pool(1), pool(2));
    for (name, s) in [("shared_table", &shared), ("new_ball_each_run", &new_ball)] {
        let runs = study::plan(s);
        for (threads, p) in [(1, &one), (2, &two)] {
            c.bench_function(&format!("study_100_nd_runs_{name}_{threads}_thread"), |b| {
                b.iter(|| p.install(|| study::run_native(s, &plate, black_box(&runs), &|| {})))
            });
        }
    }
    // the shipped study (studies/limit_block.toml: 15 block positions, 400 samples of the part
    // tolerances each, every run with its own ball) against the same grid without its
    // tolerances (the file up to its [uncertain] table: one nominal run per position), in runs
    // per second
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/studies/limit_block.toml");
    let text = std::fs::read_to_string(file).unwrap();
    let grid_only = &text[..text.find("[uncertain]").unwrap()];
    let shipped = [
        (
            "shipped_study",
            Study::parse(&text, "limit_block.toml").unwrap(),
        ),
        (
            "shipped_grid_without_tolerances",
            Study::parse(grid_only, "limit_block.toml up to [uncertain]").unwrap(),
        ),
    ];
    for (name, s) in &shipped {
        let runs = study::plan(s);
        let mut group = c.benchmark_group("runs_per_second");
        group.sample_size(10);
        group.throughput(criterion::Throughput::Elements(runs.len() as u64));
        for (threads, p) in [(1, &one), (2, &two)] {
            group.bench_function(format!("{name}_{threads}_thread"), |b| {
                b.iter(|| p.install(|| study::run_native(s, &plate, black_box(&runs), &|| {})))
            });
        }
        group.finish();
    }
    // the two one after the other, in alternating order, so that the machine's drift over a
    // benchmark's samples (here up to a third between the two benchmarks above) falls on both
    // alike: the per-run ratio of each pair (the two plan as many runs), written for
    // scripts/bench_table.py
    let [(_, tolerances), (_, grid)] = &shipped;
    let plans = [study::plan(tolerances), study::plan(grid)];
    assert_eq!(plans[0].len(), plans[1].len());
    let ratios = std::cell::RefCell::new(Vec::new());
    let mut group = c.benchmark_group("paired");
    group.sample_size(10);
    group.bench_function("shipped_study_then_its_grid_1_thread", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for k in 0..iters {
                let mut time = |i: usize| {
                    let s = [tolerances, grid][i];
                    let t = Instant::now();
                    one.install(|| study::run_native(s, &plate, black_box(&plans[i]), &|| {}));
                    let elapsed = t.elapsed();
                    total += elapsed;
                    elapsed.as_secs_f64()
                };
                let (t, g) = if k % 2 == 0 {
                    let t = time(0);
                    (t, time(1))
                } else {
                    let g = time(1);
                    (time(0), g)
                };
                ratios.borrow_mut().push(t / g);
            }
            total
        })
    });
    group.finish();
    let mut ratios = ratios.into_inner();
    if !ratios.is_empty() {
        ratios.sort_by(f64::total_cmp);
        let median = ratios[ratios.len() / 2];
        println!(
            "shipped study over its grid without tolerances, per run, 1 thread: {median:.3} \
             (median of {} pairs, {:.3} to {:.3})",
            ratios.len(),
            ratios[0],
            ratios[ratios.len() - 1]
        );
        // where criterion writes its estimates (CRITERION_HOME, else the cargo target
        // directory's criterion/), for bench_table.py to find beside them
        let criterion_dir = std::env::var_os("CRITERION_HOME")
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| {
                std::env::var_os("CARGO_TARGET_DIR")
                    .map(std::path::PathBuf::from)
                    .unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/target").into())
                    .join("criterion")
            });
        let dir = criterion_dir.join("paired");
        std::fs::create_dir_all(&dir).unwrap();
        let json = format!(
            "{{\"median\": {median}, \"pairs\": {}, \"min\": {}, \"max\": {}}}\n",
            ratios.len(),
            ratios[0],
            ratios[ratios.len() - 1]
        );
        std::fs::write(dir.join("shipped_study_over_grid.json"), json).unwrap();
    }
    // the same runs through the FMI instance layer, as the Dask path drives the FMU: with the
    // shared ball and with a new ball each run
    let vr = |n: &str| {
        shift_robot::fmu::schema::by_name(shift_robot::fmus::shift_robot::variables::VARIABLES, n)
            .unwrap()
            .vr
    };
    let settled = vr("settled");
    for (name, s) in [("", &shared), ("_new_ball_each_run", &new_ball)] {
        let runs = study::plan(s);
        let mut inst = nd_instance();
        let mut k = 0;
        c.bench_function(&format!("fmu_nd_run_50ms_steps{name}"), |b| {
            b.iter(|| {
                let run = &runs[k % runs.len()];
                k += 1;
                inst.reset().unwrap();
                for (name, v) in &run.parameters {
                    if name == "limit_block_enabled" {
                        inst.set_boolean(&[vr(name)], &[*v != 0.0]).unwrap();
                    } else {
                        inst.set_real(&[vr(name)], &[*v]).unwrap();
                    }
                }
                inst.setup_experiment(None, 0.0, None).unwrap();
                inst.enter_initialization_mode().unwrap();
                inst.exit_initialization_mode().unwrap();
                let mut t = 0.0;
                let mut done = [false];
                while t < 10.0 && !done[0] {
                    inst.do_step(t, 0.05).unwrap();
                    t += 0.05;
                    inst.get_boolean(&[settled], &mut done).unwrap();
                }
            })
        });
    }
}

criterion_group!(benches, model, do_step, rig, setup, study);
criterion_main!(benches);
