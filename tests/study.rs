//! Design studies: the study file, the native runner on every core, the summary, and the
//! results table that other runners (the FMU on Dask) write and the native summary reads.

use shift_robot::model::scenario::{self, Process};
use shift_robot::model::Config;
use shift_robot::physics::{default_resources_dir, load_detent, DetentParams, Profile};
use shift_robot::study::{self, Study};
use std::sync::Arc;

fn plate() -> Profile {
    Profile::load(&default_resources_dir().join("detent_profile.csv")).unwrap()
}

const SMALL: &str = r#"
[study]
process = "ND"
samples = 24
seed = 99

[grid]
limit_block_lever_angle_deg = [71.25, 71.75, 72.25]

[uncertain]
detent_k = { distribution = "normal", std = 381.0 }
mu = { distribution = "uniform", low = 0.13, high = 0.17 }
restitution = { distribution = "truncated_normal", std = 0.05, low = 0.4, high = 0.7 }
detent_ball_radius = { distribution = "normal", std = 5.0e-6 }
phi0 = { distribution = "normal", std = 5.236e-3 }
"#;

fn run_on(threads: usize, s: &Study, runs: &[study::PlannedRun]) -> Vec<study::RunOutcome> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| study::run_native(s, &plate(), runs, &|| {}))
}

#[test]
fn same_seed_same_results_whatever_the_number_of_threads() {
    let s = Study::parse(SMALL, "small.toml").unwrap();
    let runs = study::plan(&s);
    assert_eq!(runs.len(), 72);
    let one = run_on(1, &s, &runs);
    let two = run_on(2, &s, &runs);
    let four = run_on(4, &s, &runs);
    assert_eq!(one, two);
    assert_eq!(one, four);
    assert_eq!(
        study::results_csv(&s, &runs, &one),
        study::results_csv(&s, &runs, &two)
    );
    // and the samples differ from each other but not between grid points (common random numbers)
    assert_ne!(runs[0].parameters, runs[1].parameters);
    let k = |r: &study::PlannedRun| r.parameters.iter().find(|p| p.0 == "detent_k").unwrap().1;
    assert_eq!(k(&runs[3]), k(&runs[24 + 3]));
    // another seed, other draws
    let other = Study::parse(&SMALL.replace("seed = 99", "seed = 100"), "o.toml").unwrap();
    assert_ne!(k(&study::plan(&other)[3]), k(&runs[3]));
}

#[test]
fn a_study_without_uncertainty_is_the_limit_block_sweep_and_recommends_its_best_position() {
    let angles: [f64; 7] = [71.0, 71.25, 71.5, 71.75, 72.0, 72.25, 72.5];
    let list: Vec<String> = angles.iter().map(|a| format!("{a}")).collect();
    let text = format!(
        "[study]\nprocess = \"ND\"\nsamples = 1\nseed = 1\n[grid]\nlimit_block_lever_angle_deg = [{}]\n",
        list.join(", ")
    );
    let s = Study::parse(&text, "nominal.toml").unwrap();
    let runs = study::plan(&s);
    let outcomes = run_on(2, &s, &runs);
    let det = Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            DetentParams::default(),
        )
        .unwrap(),
    );
    let cfg = Config {
        phi0: Process::ND.phi0(),
        ..Default::default()
    };
    let sweep = scenario::sweep_limit(&cfg, det, &angles.map(|a| a.to_radians()), || {}).unwrap();
    for (o, row) in outcomes.iter().zip(&sweep) {
        assert_eq!(o.error, None);
        assert_eq!(
            o.limit_hits as u32, row.outcome.limit_hits,
            "{}",
            row.lever_angle_deg
        );
        assert_eq!(o.gear_skip, row.outcome.gear_skip);
        assert_eq!(o.settle_time, row.outcome.settle_time, "bit for bit");
        assert_eq!(
            o.final_angle_deg, row.outcome.final_angle_deg,
            "bit for bit"
        );
    }
    let summary = study::summarize(&s, &runs, &outcomes);
    let best = scenario::best_position(&sweep).unwrap();
    assert_eq!(
        summary.recommended_lever_angle_deg,
        Some(best.lever_angle_deg)
    );
}

#[test]
fn the_results_table_reads_back_to_the_same_outcomes_and_summary() {
    let s = Study::parse(SMALL, "small.toml").unwrap();
    let runs = study::plan(&s);
    let outcomes = run_on(2, &s, &runs);
    let csv = study::results_csv(&s, &runs, &outcomes);
    let back = study::read_results(&s, &runs, &csv, "runs.csv").unwrap();
    for (a, b) in outcomes.iter().zip(&back) {
        assert_eq!(
            (a.gear, a.target_gear, a.gear_skip, a.limit_hits, a.settled),
            (b.gear, b.target_gear, b.gear_skip, b.limit_hits, b.settled)
        );
        assert_eq!(a.settle_time, b.settle_time);
        assert_eq!(a.final_angle_deg, b.final_angle_deg);
    }
    assert_eq!(
        study::summarize(&s, &runs, &outcomes),
        study::summarize(&s, &runs, &back)
    );
    // a table of another plan is refused with its line
    let mut lines: Vec<&str> = csv.lines().collect();
    lines.remove(5);
    let e = study::read_results(&s, &runs, &lines.join("\n"), "runs.csv").unwrap_err();
    assert!(e.starts_with("runs.csv:6:") && e.contains("order"), "{e}");
}

#[test]
fn the_plan_sets_the_fmu_parameters_by_name_and_a_run_rebuilt_from_them_is_the_same() {
    let s = Study::parse(SMALL, "small.toml").unwrap();
    let runs = study::plan(&s);
    let csv = study::plan_csv(&s, &runs).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(
        &header[..4],
        ["run", "grid_point", "sample", "limit_block_lever_angle_deg"]
    );
    for name in [
        "detent_k",
        "mu",
        "restitution",
        "detent_ball_radius",
        "phi0",
        "limit_block_enabled",
        "limit_block_joint_angle",
    ] {
        assert!(header.contains(&name), "{name} in {header:?}");
    }
    // every other column is an FMU variable of that name
    use shift_robot::fmu::schema::by_name;
    use shift_robot::fmus::shift_robot::variables::VARIABLES;
    for h in &header[4..] {
        assert!(by_name(VARIABLES, h).is_some(), "{h}");
    }
    // the settings of a run are the defaults with exactly those values
    let st = study::settings_of(&s, &runs[5]);
    let p = |n: &str| runs[5].parameters.iter().find(|q| q.0 == n).unwrap().1;
    assert_eq!(st.detent.k, p("detent_k"));
    assert_eq!(st.config.phi0, p("phi0"));
    assert!(st.config.limit_block_enabled);
}

const ND_NO_PHI0: &str = r#"
[study]
name = "nd"
process = "ND"
samples = 3
seed = 7

[uncertain]
mu = { distribution = "uniform", low = 0.13, high = 0.17 }
"#;

#[test]
fn the_plan_holds_every_start_value_a_run_needs_phi0_the_plate_its_noise_and_the_tolerances() {
    let s = Study::parse(ND_NO_PHI0, "nd.toml").unwrap();
    let runs = study::plan(&s);
    let csv = study::plan_csv(&s, &runs).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(
        header,
        ["run", "grid_point", "sample", "phi0", "mu"],
        "phi0 though not sampled"
    );
    let first: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(first[3].parse::<f64>().unwrap(), Process::ND.phi0());
    // on the command line's settings, the plan carries them too, and the runs use them
    let mut base = shift_robot::model::Settings {
        detent_profile: "/data/plates/measured.csv".into(),
        ..Default::default()
    };
    base.detent.profile_noise = 5e-6;
    base.config.tol.rel = 1e-10;
    let s = s.on(base).unwrap();
    let runs = study::plan(&s);
    let csv = study::plan_csv(&s, &runs).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for name in ["detent_profile", "profile_noise", "rel_tol", "phi0", "mu"] {
        assert!(header.contains(&name), "{name} in {header:?}");
    }
    let st = study::settings_of(&s, &runs[0]);
    assert_eq!(
        (st.detent.profile_noise, st.config.tol.rel, st.config.phi0),
        (5e-6, 1e-10, Process::ND.phi0())
    );
    // a cell CSV cannot hold is refused, not mangled
    let base = shift_robot::model::Settings {
        detent_profile: "/data/a,b.csv".into(),
        ..Default::default()
    };
    let s = s.on(base).unwrap();
    assert!(study::plan_csv(&s, &study::plan(&s))
        .unwrap_err()
        .contains("comma"));
}

#[test]
fn a_study_fixing_the_block_s_joint_angle_enables_the_block_and_nd_lands_in_d_with_one_hit() {
    let cfg = shift_robot::model::Config::default();
    let joint = shift_robot::model::scenario::joint_angle_for_lever(
        &cfg,
        Process::ND.phi0(),
        72.25f64.to_radians(),
    );
    let text = format!(
        "[study]\nprocess = \"ND\"\nsamples = 1\nseed = 1\n\n[fixed]\nlimit_block_joint_angle = {joint:?}\n"
    );
    let s = Study::parse(&text, "block.toml").unwrap();
    let runs = study::plan(&s);
    let st = study::settings_of(&s, &runs[0]);
    assert!(
        st.config.limit_block_enabled,
        "the joint angle enables the block"
    );
    let o = &run_on(1, &s, &runs)[0];
    assert_eq!(
        (o.gear, o.target_gear, o.limit_hits, o.gear_skip),
        (3, 3, 1, false),
        "{o:?}"
    );
    // the flag itself is a Boolean a study can fix; a number is refused for it
    let off = text.replace("[fixed]\n", "[fixed]\nlimit_block_enabled = false\n");
    let s = Study::parse(&off, "block.toml").unwrap();
    let o = &run_on(1, &s, &study::plan(&s))[0];
    assert_eq!(o.limit_hits, 0, "{o:?}");
    let bad = text.replace("[fixed]\n", "[fixed]\nmu = true\n");
    assert!(Study::parse(&bad, "block.toml")
        .unwrap_err()
        .contains("not a Boolean parameter"));
}

#[test]
fn a_results_table_of_another_study_is_refused() {
    let s = Study::parse(ND_NO_PHI0, "nd.toml").unwrap();
    let runs = study::plan(&s);
    let outcomes = run_on(1, &s, &runs);
    let csv = study::results_csv(&s, &runs, &outcomes);
    let other = Study::parse(&ND_NO_PHI0.replace("seed = 7", "seed = 8"), "nd.toml").unwrap();
    let e = study::read_results(&other, &study::plan(&other), &csv, "runs.csv").unwrap_err();
    assert!(e.contains("another study") && e.contains("mu"), "{e}");
    let pr = Study::parse(&ND_NO_PHI0.replace("\"ND\"", "\"PR\""), "nd.toml").unwrap();
    let e = study::read_results(&pr, &study::plan(&pr), &csv, "runs.csv").unwrap_err();
    assert!(e.contains("phi0"), "{e}");
}

const SHOCK: &str = r#"
[study]
samples = 30
seed = 5
shock = { gear = "D", peak = 120.0, duration_ms = 6.0, direction = "-x" }

[fixed]
robot_attached = false

[grid]
detent_x0 = [3.0e-3, 4.0e-3, 5.0e-3]

[uncertain]
mu = { distribution = "uniform", low = 0.13, high = 0.17 }
"#;

#[test]
fn a_shock_study_runs_the_shock_test_and_its_jump_out_probability_falls_with_the_preload() {
    let s = Study::parse(SHOCK, "shock.toml").unwrap();
    let runs = study::plan(&s);
    let outcomes = run_on(2, &s, &runs);
    // every run is the shock command's test on that run's shifter
    let det = Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            study::settings_of(&s, &runs[0]).detent,
        )
        .unwrap(),
    );
    let cfg = study::settings_of(&s, &runs[0]).config;
    let pulse = s.shock.as_ref().unwrap().signal();
    let direct = shift_robot::model::vehicle::load_test(&cfg, det, 3, &pulse, 0.5).unwrap();
    assert_eq!(outcomes[0].held, direct.held);
    assert_eq!(outcomes[0].excursion_deg, direct.excursion_deg);
    let summary = study::summarize(&s, &runs, &outcomes);
    let p: Vec<f64> = summary
        .points
        .iter()
        .map(|pt| pt.jump_out.unwrap().p)
        .collect();
    assert!(
        p[0] > 0.9 && p[2] < 0.05 && p[0] >= p[1] && p[1] >= p[2],
        "{p:?}"
    );
    assert_eq!(summary.recommended, Some(2));
    assert!(summary.process.starts_with("shock in D"));
    // the results table carries the shock's outcomes, and another runner gets no plan
    let csv = study::results_csv(&s, &runs, &outcomes);
    assert!(csv.lines().next().unwrap().contains("held,excursion_deg"));
    assert!(study::plan_csv(&s, &runs)
        .unwrap_err()
        .contains("runs natively"));
}

#[test]
fn a_shock_study_refuses_what_cannot_apply_with_the_line() {
    let refused =
        |from: &str, to: &str| Study::parse(&SHOCK.replace(from, to), "s.toml").unwrap_err();
    let e = refused("samples = 30", "process = \"ND\"\nsamples = 30");
    assert!(
        e.contains("either `process`") && e.contains("s.toml:"),
        "{e}"
    );
    let e = refused("[fixed]", "outcomes = [\"gear_skip\"]\n[fixed]");
    assert!(e.contains("not one of a shock study's"), "{e}");
    let e = refused(
        "detent_x0 = [3.0e-3, 4.0e-3, 5.0e-3]",
        "limit_block_lever_angle_deg = [71.0]",
    );
    assert!(e.contains("a shock study has none"), "{e}");
    let e = refused("direction = \"-x\"", "direction = \"sideways\"");
    assert!(e.contains("direction `sideways`"), "{e}");
    let e = refused("peak = 120.0", "peak = -1.0");
    assert!(e.contains("peak = -1"), "{e}");
}

#[test]
fn a_study_grids_a_constant_base_acceleration_as_simulate_runs_it() {
    let s = Study::parse(
        "[study]\nprocess = \"ND\"\nsamples = 1\nseed = 1\n[grid]\nbase_ax = [-1.0, 1.0]\n",
        "braking.toml",
    )
    .unwrap();
    let runs = study::plan(&s);
    let outcomes = run_on(1, &s, &runs);
    let det = Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            DetentParams::default(),
        )
        .unwrap(),
    );
    for (o, ax) in outcomes.iter().zip([-1.0, 1.0]) {
        let signal =
            shift_robot::model::vehicle::BaseSignal::constant(shift_robot::physics::BaseAccel {
                ax,
                ay: 0.0,
            });
        let cfg = Config {
            phi0: Process::ND.phi0(),
            ..Default::default()
        };
        let direct =
            scenario::run_on_base(&cfg, det.clone(), &signal, 3.0, f64::INFINITY, |_| {}).unwrap();
        // the same physics through other step boundaries (the study stops at settling, in
        // chunks): the same to the integrator's tolerance
        let d = (o.final_angle_deg - direct.final_angle_deg).abs();
        assert!(d < 1e-5, "base_ax {ax}: {d} deg");
    }
    // along -X ND runs on into S, along +X it lands in D
    assert_eq!((outcomes[0].gear, outcomes[1].gear), (4, 3));
    // a shock study's acceleration is its pulse: a base input is refused there
    let e = Study::parse(
        &SHOCK.replace("[grid]", "[grid]\nbase_ay = [1.0]"),
        "s.toml",
    )
    .unwrap_err();
    assert!(e.contains("is its [study.shock] pulse"), "{e}");
}
