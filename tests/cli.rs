//! The native command-line tool as a user runs it: the paper table, JSON, CSV, sweep, and the
//! errors for bad values and broken profiles.

use std::process::Command;

mod plates;
mod scratch;
use scratch::scratch;

fn cli(args: &[&str]) -> (bool, String, String) {
    let (status, out, err) = cli_status(args);
    (status == Some(0), out, err)
}

/// The exit status (None when killed by a signal), stdout and stderr of the tool run with `args`.
fn cli_status(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_shift-robot"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The exit status of a command whose verdict FAILS its spec, its output written all the same.
const SPEC_FAILS: Option<i32> = Some(3);

#[test]
fn each_commands_help_opens_with_its_description_and_lists_the_global_options_apart() {
    // the commands' arguments are built only for the command invoked (clap's defer): its
    // help must still say what the top-level list says of it, and list its own options
    let (ok, top, _) = cli(&["--help"]);
    assert!(ok);
    let list = top
        .split("Commands:")
        .nth(1)
        .unwrap()
        .split("\n\n")
        .next()
        .unwrap();
    let commands: Vec<(&str, &str)> = list
        .lines()
        .filter_map(|l| l.trim().split_once(' '))
        .map(|(name, about)| (name, about.trim()))
        .filter(|(name, _)| *name != "help")
        .collect();
    assert_eq!(commands.len(), 11, "{list}");
    for (name, about) in commands {
        let (ok, help, err) = cli(&[name, "--help"]);
        assert!(ok, "{name}: {err}");
        assert_eq!(help.lines().next(), Some(about), "{name}");
        assert!(
            help.contains(&format!("Usage: shift-robot {name} [OPTIONS]")),
            "{name}: {help}"
        );
        // the global options under their own heading, after the command's own
        let (own, global) = help
            .split_once("\nGlobal options:\n")
            .unwrap_or_else(|| panic!("{name}: a heading for the global options: {help}"));
        for flag in [
            "--json",
            "--shifter",
            "--profile ",
            "--profile-noise",
            "--min-detent-depth",
            "--rel-tol",
            "--abs-tol",
        ] {
            let listed = |part: &str| part.lines().any(|l| l.trim_start().starts_with(flag));
            assert!(listed(global), "{name}: {flag} is global: {help}");
            assert!(!listed(own), "{name}: {flag} among its own: {help}");
        }
        // the defaults the help states are the model's (unset, the model's own apply)
        let tol = shift_robot::model::Config::default().tol;
        let depth = shift_robot::physics::DetentParams::default().min_depth;
        for default in [
            format!("integrator [default: {:e}]", tol.rel),
            format!("integrator [default: {:e}]", tol.abs),
            format!("is a gear [default: {depth}]"),
        ] {
            assert!(global.contains(&default), "{name}: {default}: {help}");
        }
    }
    let (ok, help, _) = cli(&["simulate", "--help"]);
    assert!(
        ok && help.contains("--phi0") && help.contains("--push-speed"),
        "{help}"
    );
}

#[test]
fn paper_prints_the_section_8_table_with_the_nd_gear_skip() {
    let (ok, out, _) = cli(&["paper"]);
    assert!(ok);
    let nd = out.lines().find(|l| l.starts_with("ND")).unwrap();
    assert!(nd.contains("SKIP"), "{nd}");
    assert_eq!(out.matches("SKIP").count(), 1, "{out}");
}

#[test]
fn paper_json_has_eight_outcomes() {
    let (ok, out, _) = cli(&["--json", "paper"]);
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 4);
    let nd = rows.iter().find(|r| r["process"] == "ND").unwrap();
    assert_eq!(nd["with_robot"]["final_gear"], "S");
    assert_eq!(nd["without_robot"]["final_gear"], "D");
}

#[test]
fn simulate_writes_a_csv_with_every_output_column() {
    let dir = scratch("simulate");
    let csv = dir.join("nd.csv");
    let (ok, out, err) = cli(&[
        "simulate",
        "--process",
        "ND",
        "--limit-lever-angle",
        "71.5",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("in D") && out.contains("limit 1"), "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    for v in shift_robot::fmus::shift_robot::variables::VARIABLES
        .iter()
        .filter(|v| v.causality == shift_robot::fmu::schema::Causality::Output)
    {
        assert!(header.contains(&v.name), "{}", v.name);
    }
    let rows = text.lines().count() - 1;
    assert!(rows > 300, "{rows}");
    let first: Vec<&str> = text.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(first.len(), header.len());
}

#[test]
fn simulate_active_push_then_lock_reports_the_nd_outcome() {
    let (ok, out, err) = cli(&[
        "simulate",
        "--process",
        "ND",
        "--push-from",
        "79.2",
        "--push-speed",
        "10",
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("GEAR-SKIP"), "{out}");
}

#[test]
fn sweep_limit_reports_the_best_position() {
    let (ok, out, _) = cli(&[
        "--json",
        "sweep-limit",
        "--from",
        "71",
        "--to",
        "72.5",
        "--step",
        "0.5",
    ]);
    assert!(ok);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rows"].as_array().unwrap().len(), 4);
    assert_eq!(v["best_lever_angle_deg"], 72.0);
}

#[test]
fn bad_values_are_rejected_with_a_message() {
    for args in [
        vec!["simulate", "--process", "XY"],
        vec!["simulate", "--phi0", "abc"],
        vec!["simulate", "--phi0", "120"],
        vec!["--rel-tol", "-1", "paper"],
        vec!["simulate", "--t-end", "0"],
        vec!["simulate", "--process", "ND", "--limit-lever-angle", "80"],
        vec!["simulate", "--no-robot", "--limit-lever-angle", "71"],
        vec!["sweep-limit", "--from", "72", "--to", "71"],
        vec!["sweep-limit", "--angles", "71,inf"],
    ] {
        let (ok, _, err) = cli(&args);
        assert!(!ok, "{args:?} must fail");
        assert!(!err.trim().is_empty(), "{args:?}: a message");
    }
}

#[test]
fn a_series_finer_than_its_time_column_or_too_long_for_memory_is_refused_before_the_run() {
    // the time column has 9 decimals: a finer interval would write rows of one time
    let (ok, _, err) = cli(&["simulate", "--csv", "/dev/null", "--dt", "1e-10"]);
    assert!(
        !ok && err.contains("--dt 1e-10 s is finer than the CSV's time column"),
        "{err}"
    );
    // a mistyped interval over the run would hold billions of points in memory
    let (ok, _, err) = cli(&["simulate", "--plot", "/nowhere", "--dt", "1e-9"]);
    assert!(
        !ok && err.contains("--dt 1e-9 s to --t-end 2 s is 2.000e9 points of the time series, more than 1e7: a larger --dt or a shorter --t-end"),
        "{err}"
    );
    // the rig keeps every communication point
    let (ok, _, err) = cli(&["rig", "--step", "1e-9"]);
    assert!(
        !ok && err.contains("--step 1e-9 s to --t-max 30 s is 3.000e10 points"),
        "{err}"
    );
    let (ok, _, err) = cli(&["rig", "--step", "1e-10", "--t-max", "1e-3"]);
    assert!(!ok && err.contains("--step 1e-10 s is finer"), "{err}");
    // a fine interval over a short run is a series
    let (ok, _, err) = cli(&[
        "simulate",
        "--csv",
        "/dev/null",
        "--dt",
        "1e-5",
        "--t-end",
        "0.01",
    ]);
    assert!(ok, "{err}");
}

#[test]
fn a_load_tests_pulse_and_settling_time_and_a_processs_end_have_a_studys_limits() {
    // a shock study refuses a pulse over 10 s and a settling time over 100 s, a study an end
    // time over 10000 s: so do the commands
    for (args, says) in [
        (
            vec!["shock", "--duration-ms", "1e9"],
            "`1e9` ms is more than 10000 ms, the longest shock pulse",
        ),
        (
            vec!["shock", "--after", "1e6"],
            "`1e6` s is more than 100 s, the longest settling time after a load",
        ),
        (
            vec!["vibration", "--after", "101"],
            "`101` s is more than 100 s, the longest settling time after a load",
        ),
        // and a process's end time a study's
        (
            vec!["simulate", "--t-end", "1e5"],
            "`1e5` s is more than 10000 s, the longest end time of a process",
        ),
    ] {
        assert_refused_saying(&args, says);
    }
}

/// Write `text` to `dir/name`; its path.
fn file_in(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// The tool refuses `args` (a failure status) with a message that holds `says`.
fn assert_refused_saying(args: &[&str], says: &str) {
    let (ok, _, err) = cli(args);
    assert!(!ok, "{args:?} must fail");
    assert!(err.contains(says), "{args:?}: says {says:?}: {err}");
}

#[test]
fn a_spec_with_no_limit_on_what_the_command_judges_is_refused() {
    let dir = scratch("cli-spec-unjudged");
    let only = |name: &str, text: &str| file_in(&dir, name, text);
    let transitions = only(
        "transitions.toml",
        "[transition.all]\nmin_snap_ratio = 1.2\n",
    );
    let shifts = only("shifts.toml", "[shift.all]\nmax_settle_time_s = 0.5\n");
    assert_refused_saying(
        &["rig", "--spec", &transitions],
        "`rig` judges the rig's shifts, and the spec sets no [shift] limit",
    );
    assert_refused_saying(
        &["characteristic", "--spec", &shifts],
        "`characteristic` judges the characteristic's transitions, and the spec sets no [transition] limit",
    );
    // limits for transitions or shifts of other names: a plate of four gears (G1 to G4: the
    // shipped plate without S's notch), a rig sequence that ends before ND
    let shipped = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/detent_profile.csv"),
    )
    .unwrap();
    let four: Vec<&str> = shipped
        .lines()
        .enumerate()
        .filter(|(i, line)| {
            let xy: Vec<f64> = line.split(',').filter_map(|c| c.parse().ok()).collect();
            *i == 0 || f64::atan2(xy[1], xy[0]).to_degrees() >= 46.5
        })
        .map(|(_, line)| line)
        .collect();
    let four = only("four.csv", &(four.join("\n") + "\n"));
    let pr = only("pr.toml", "[transition.PR]\nmin_snap_ratio = 1.0\n");
    let nd = only("nd.toml", "[shift.ND]\nmax_settle_time_s = 1\n");
    assert_refused_saying(
        &["--profile", &four, "characteristic", "--spec", &pr],
        "none of the spec's limits applies: it sets [transition.PR], and what is judged here is the transitions G1G2, G2G3, G3G4",
    );
    assert_refused_saying(
        &["rig", "--shift-order", "PRN", "--spec", &nd],
        "none of the spec's limits applies: it sets [shift.ND], and what is judged here is the shifts PR, RN",
    );
    // with --report both are judged, so either spec applies: it judges, and the exit status is
    // its verdict's
    let report = dir.join("report").display().to_string();
    for args in [
        ["--json", "rig", "--spec", &transitions, "--report", &report],
        [
            "--json",
            "characteristic",
            "--spec",
            &shifts,
            "--report",
            &report,
        ],
    ] {
        let (status, out, err) = cli_status(&args);
        let v: serde_json::Value = serde_json::from_str(&out).expect(&err);
        assert!(!v["checks"].as_array().unwrap().is_empty(), "{args:?}");
        let verdict = if v["pass"] == true {
            Some(0)
        } else {
            SPEC_FAILS
        };
        assert_eq!(status, verdict, "{args:?}: {err}");
    }
}

#[test]
fn a_shifter_that_does_not_snap_gets_its_characteristic_with_no_crest() {
    let dir = scratch("cli-no-snap");
    let shifter = file_in(&dir, "shifter.toml", "mu = 0.45\n");
    let (ok, out, err) = cli(&["--shifter", &shifter, "--json", "characteristic"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let pr = &v["transitions"][0];
    assert_eq!(pr["from"], "P");
    assert!(pr["crest_lever_angle_deg"].is_null(), "{pr}");
    assert!(pr["min_effort_Nm"].as_f64().unwrap() > 0.0);
    assert!(pr["snap_ratio"].as_f64().unwrap() < 1.0);
    let (ok, text, _) = cli(&["--shifter", &shifter, "characteristic"]);
    let line = text.lines().find(|l| l.starts_with("P->R")).unwrap();
    assert!(ok && line.contains(" none "), "{line}");
}

#[test]
fn a_rig_sequence_that_made_no_shift_fails_the_spec_and_keeps_its_table() {
    // mu = 0.45: the first push never turns to assist and the controller faults before any
    // shift; the spec's limits apply to the sequence, which judged nothing and so passed nothing
    let dir = scratch("cli-spec-no-shift");
    let shifter = file_in(&dir, "shifter.toml", "mu = 0.45\n");
    let spec = file_in(&dir, "spec.toml", "[shift.all]\nmax_settle_time_s = 1\n");
    let (status, out, err) = cli_status(&["--shifter", &shifter, "rig", "--spec", &spec]);
    assert_eq!(status, SPEC_FAILS, "{err}");
    assert!(
        out.contains("The sequence stopped with a fault after 0 shifts."),
        "{out}"
    );
    let fails = "No shift was made, so no shift metric was judged: the sequence FAILS the spec.";
    assert!(out.contains(fails), "{out}");
    let (status, out, err) = cli_status(&["--shifter", &shifter, "--json", "rig", "--spec", &spec]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(
        status == SPEC_FAILS && v["pass"] == false && v["checks"] == serde_json::json!([]),
        "{err}"
    );
    // with the report, whose characteristic is judged too (and passes): the same verdict there
    let both = file_in(
        &dir,
        "both.toml",
        "[transition.all]\nmax_climb_work_J = 5\n[shift.all]\nmax_settle_time_s = 1\n",
    );
    let report = dir.join("report");
    let (status, out, err) = cli_status(&[
        "--shifter",
        &shifter,
        "rig",
        "--spec",
        &both,
        "--report",
        &report.display().to_string(),
    ]);
    assert!(status == SPEC_FAILS && out.contains(fails), "{out}{err}");
    let html = std::fs::read_to_string(report.join("report.html")).unwrap();
    assert!(html.contains(fails));
}

#[test]
fn the_help_states_the_exit_status_of_a_failing_verdict_that_the_tool_returns() {
    let (ok, help, _) = cli(&["--help"]);
    let says = format!("{} a verdict that FAILS its --spec", SPEC_FAILS.unwrap());
    assert!(ok && help.contains(&says), "{help}");
    // the shipped spec fails the rig without the limit block (ND skips into S)
    let spec = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/default_shifter.toml");
    let (status, out, _) = cli_status(&["rig", "--spec", spec.to_str().unwrap()]);
    assert!(status == SPEC_FAILS && out.contains("SKIP"), "{out}");
}

#[test]
fn with_a_report_the_verdict_printed_is_the_reports() {
    // the shifts pass and the transitions fail: the report says FAILS, and so must the command
    let dir = scratch("cli-spec-report");
    let spec = file_in(
        &dir,
        "spec.toml",
        "[transition.all]\npeak_effort_Nm = [0.0, 1.0]\n[shift.all]\nmax_settle_time_s = 5\n",
    );
    for command in ["rig", "characteristic"] {
        let report = dir.join(command);
        let (status, out, err) = cli_status(&[
            "--json",
            command,
            "--spec",
            &spec,
            "--report",
            &report.display().to_string(),
        ]);
        assert_eq!(status, SPEC_FAILS, "{command}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let checks = v["checks"].as_array().unwrap();
        // each check says which table of the spec judged it: transitions and shifts share names
        let of = |table: &str, metric: &str| {
            (checks.iter())
                .filter(|k| k["table"] == table && k["metric"] == metric)
                .count()
        };
        assert_eq!(
            of("transition", "peak_effort_Nm"),
            4,
            "{command}: each transition judged"
        );
        assert!(
            of("shift", "settle_time_s") >= 3,
            "{command}: each shift judged"
        );
        assert_eq!(
            of("transition", "peak_effort_Nm") + of("shift", "settle_time_s"),
            checks.len(),
            "{command}: every check is of a transition or a shift, as the spec limited it"
        );
        assert_eq!(v["pass"], false, "{command}");
        let html = std::fs::read_to_string(report.join("report.html")).unwrap();
        assert!(html.contains("Some metric FAILS the spec."), "{command}");
        let (status, text, _) = cli_status(&[
            command,
            "--spec",
            &spec,
            "--report",
            &report.display().to_string(),
        ]);
        assert!(
            status == SPEC_FAILS && text.contains("Some metric FAILS the spec."),
            "{command}: {text}"
        );
    }
}

#[test]
fn a_sweep_of_more_than_a_million_positions_is_refused_before_any_run() {
    // a mistyped step would list a billion positions (8 GB) before running the first
    let (ok, _, err) = cli(&[
        "sweep-limit",
        "--from",
        "71",
        "--to",
        "72",
        "--step",
        "1e-9",
    ]);
    assert!(
        !ok && err
            .contains("--from 71 --to 72 --step 1e-9 is 1000000000 positions, more than a million"),
        "{err}"
    );
}

#[test]
fn a_load_direction_or_a_block_position_given_twice_is_refused_whatever_its_spelling() {
    // one position twice would be one row of the sweep twice
    let (ok, _, err) = cli(&["sweep-limit", "--angles", "72,71.5,72.0"]);
    assert!(!ok && err.contains("--angles lists 72 deg twice"), "{err}");
    for (dirs, again) in [
        ("45,45", "`45` again"),
        ("+x,0", "`+x` again"),
        ("-y,270", "`-y` again"),
        ("0,360", "`0` again"),
    ] {
        for command in ["shock", "vibration"] {
            let (ok, _, err) = cli(&[command, "--direction", dirs]);
            assert!(!ok && err.contains(again), "{command} {dirs}: {err}");
        }
    }
}

#[test]
fn a_base_acceleration_beyond_1000_g_is_refused_by_every_command_that_takes_one() {
    // the FMU's base_ax and base_ay take [-1e4, 1e4] m/s2: so does every native way in
    let dir = scratch("base_range");
    let record = dir.join("record.csv");
    std::fs::write(
        &record,
        "time_s,ax_mps2,ay_mps2\n0,0,0\n0.01,2e4,0\n0.02,0,0\n",
    )
    .unwrap();
    let study = dir.join("shock.toml");
    std::fs::write(
        &study,
        "[study]\nsamples = 2\nseed = 1\nshock = { gear = \"D\", peak = 2e4, duration_ms = 6.0, direction = \"-x\" }\n[fixed]\nrobot_attached = false\n",
    )
    .unwrap();
    for args in [
        vec!["simulate", "--base-ax", "2e4"],
        vec!["simulate", "--base-ay", "-2e4"],
        vec!["simulate", "--base-acceleration", record.to_str().unwrap()],
        vec!["shock", "--peak", "2e4"],
        vec![
            "study",
            study.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
        ],
    ] {
        let (ok, _, err) = cli(&args);
        assert!(!ok, "{args:?} must be refused");
        assert!(
            err.contains("10000") && err.contains("m/s2 (1000 g"),
            "{args:?}: {err}"
        );
    }
    // at the bound, they run
    let (ok, _, err) = cli(&["shock", "--peak", "1e4", "--direction", "+x"]);
    assert!(ok, "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn options_that_cannot_apply_are_refused_not_ignored() {
    let dir = scratch("apply");
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/studies/limit_block.toml");
    let plan = dir.join("plan.csv");
    let plan = plan.to_str().unwrap();
    let runs = dir.join("runs.csv");
    let runs = runs.to_str().unwrap();
    for (args, names) in [
        (vec!["simulate", "--push-speed", "5"], "--push-from"),
        (vec!["simulate", "--dt", "0.01"], "--csv"),
        // the robot's push and its joint's block, to the lever alone
        (
            vec!["simulate", "--no-robot", "--push-from", "95"],
            "--push-from",
        ),
        (
            vec!["simulate", "--no-robot", "--limit-joint-angle", "190"],
            "--limit-joint-angle",
        ),
        (
            vec!["simulate", "--no-robot", "--limit-lever-angle", "72"],
            "--limit-lever-angle",
        ),
        (
            vec!["simulate", "--process", "ND", "--phi0", "76"],
            "--process",
        ),
        (
            vec!["sweep-limit", "--angles", "71", "--step", "0.5"],
            "--step",
        ),
        // what a block's lever angle is for, to a block placed by its joint angle
        (
            vec!["rig", "--limit-joint-angle", "189", "--limit-process", "ND"],
            "--limit-process",
        ),
        (
            vec!["rig", "--limit-joint-angle", "189", "--limit-phi0", "76"],
            "--limit-phi0",
        ),
        // the integrator's tolerances, to a command that integrates nothing
        (vec!["--rel-tol", "1e-6", "plate"], "--rel-tol"),
        (vec!["--abs-tol", "1e-12", "characteristic"], "--abs-tol"),
        // a study's native run's options, to its plan or to another runner's results
        (
            vec!["study", study, "--threads", "2", "--plan", plan],
            "--threads",
        ),
        (
            vec!["study", study, "--plot", runs, "--plan", plan],
            "--plot",
        ),
        (vec!["--json", "study", study, "--plan", plan], "--json"),
        (
            vec!["study", study, "--threads", "2", "--summarize", runs],
            "--threads",
        ),
        (
            vec!["study", study, "--out", runs, "--summarize", runs],
            "--out",
        ),
    ] {
        let (ok, _, err) = cli(&args);
        assert!(!ok, "{args:?} must fail");
        assert!(
            err.contains(names),
            "{args:?}: the message names {names}: {err}"
        );
    }
    assert!(
        !std::path::Path::new(plan).exists(),
        "a refused --plan writes nothing"
    );
    // `report` takes the tolerances (the recorded run's, for its parameter table): it gets as
    // far as the recording it is given
    let (ok, _, err) = cli(&["--rel-tol", "1e-6", "report", runs]);
    assert!(
        !ok && err.contains("rig.json") && !err.contains("--rel-tol"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
    // with what they apply to, they are taken
    let (ok, _, err) = cli(&[
        "simulate",
        "--process",
        "ND",
        "--push-from",
        "79.2",
        "--push-speed",
        "40",
    ]);
    assert!(ok, "{err}");
}

#[test]
fn a_negative_value_meets_the_options_own_rule_not_taken_for_an_option() {
    for (args, says) in [
        (
            vec!["simulate", "--t-end", "-1"],
            "'--t-end <T_END>': `-1` must be > 0",
        ),
        (
            vec!["--profile-noise", "-1e-6", "plate"],
            "'--profile-noise <PROFILE_NOISE>': `-1e-6` must be >= 0",
        ),
        (
            vec!["--rel-tol", "-1", "paper"],
            "'--rel-tol <REL_TOL>': `-1` must be > 0",
        ),
        (
            vec!["vibration", "--seed", "-1"],
            "'-1' for '--seed <SEED>'",
        ),
        (
            vec!["simulate", "--phi0", "-5"],
            "phi0 = -5.0000 deg is outside the lever's travel",
        ),
    ] {
        assert_refused_saying(&args, says);
    }
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/studies/limit_block.toml");
    let (ok, _, err) = cli(&["study", study, "--threads", "0"]);
    assert!(
        !ok && err.contains("'0' for '--threads <THREADS>'"),
        "{err}"
    );
}

/// A command whose threads cannot start (here: each thread's stack, RUST_MIN_STACK, is larger
/// than the address space `ulimit -v` leaves the process) is refused saying so, naming
/// `--threads` where given: not with the system's bare "Resource temporarily unavailable", nor
/// with rayon's panic (shock and vibration, which had no pool of their own).
#[test]
fn a_command_whose_threads_cannot_start_says_so_and_writes_nothing() {
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/studies/limit_block.toml");
    let out_dir = scratch("threads-cannot-start").join("out");
    let out = out_dir.to_str().unwrap();
    let each_core = "cannot start the threads, one for each core: ";
    for (args, says) in [
        (
            vec!["study", study, "--out", out, "--threads", "2"],
            "--threads 2: cannot start the threads: ",
        ),
        (vec!["study", study, "--out", out], each_core),
        (vec!["shock"], each_core),
        (vec!["vibration", "--seeds", "2"], each_core),
    ] {
        let run = Command::new("bash")
            .args(["-c", "ulimit -v 8000000 && exec \"$0\" \"$@\""])
            .arg(env!("CARGO_BIN_EXE_shift-robot"))
            .args(&args)
            .env("RUST_MIN_STACK", (16u64 << 30).to_string())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(run.stdout.is_empty(), "{args:?}");
        assert!(!out_dir.exists(), "{args:?} wrote {out}");
    }
}

#[test]
fn malformed_profile_error_names_the_file_and_line() {
    let dir = scratch("prof");
    let p = dir.join("broken.csv");
    std::fs::write(&p, "x_mm,y_mm\n90,70\n89,71\n88,x72\n87,73\n").unwrap();
    let (ok, _, err) = cli(&["--profile", p.to_str().unwrap(), "paper"]);
    assert!(!ok);
    assert!(err.contains("broken.csv:4:"), "{err}");
    let (ok, _, err) = cli(&["--profile", "/no/such/file.csv", "paper"]);
    assert!(!ok && err.contains("/no/such/file.csv"), "{err}");
}

#[test]
fn rig_json_lists_the_shifts_in_order_with_the_nd_gear_skip_and_how_the_sequence_ended() {
    let (ok, out, err) = cli(&["--json", "rig"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // without the limit block ND skips into S, and the JSON says how the sequence ended
    assert_eq!(v["ended"], "gear-skip", "{v}");
    assert!(v["summary"].as_str().unwrap().contains("(gear-skip)"));
    let shifts = v["shifts"].as_array().unwrap();
    let got: Vec<(String, String, bool)> = shifts
        .iter()
        .map(|s| {
            (
                format!(
                    "{}{}",
                    s["from"].as_str().unwrap(),
                    s["to"].as_str().unwrap()
                ),
                s["gear_reached"].as_str().unwrap().to_string(),
                s["gear_skip"].as_bool().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        got,
        [
            ("PR".to_string(), "R".to_string(), false),
            ("RN".to_string(), "N".to_string(), false),
            ("ND".to_string(), "S".to_string(), true)
        ]
    );
}

#[test]
fn rig_with_the_limit_block_writes_its_csv_and_figures_and_lands_every_shift() {
    let dir = scratch("rig");
    let csv = dir.join("rig.csv");
    let (ok, out, err) = cli(&[
        "rig",
        "--limit-lever-angle",
        "72.25",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        out.contains("All 4 shifts done.") && !out.contains("SKIP"),
        "{out}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.starts_with("time,phi1,phi1_dot,joint_angle,robot_torque,gear,x,locked,stage,shift")
    );
    assert!(text.lines().count() > 8000);
    for f in ["rig_effort_vs_lever_angle.png", "rig_lever_angle.png"] {
        assert!(dir.join(f).exists(), "{f}");
    }
}

#[test]
fn rig_refuses_a_shift_order_that_is_not_one_gear_at_a_time() {
    let (ok, _, err) = cli(&["rig", "--shift-order", "PNS"]);
    assert!(!ok);
    assert!(err.contains("P to N"), "{err}");
}

/// A measured push made by the model with known parameters (k 13000 N/m, x0 4.2 mm, mu 0.16,
/// offset 23.2 deg), toward S and back, with 0.05 N m of seeded noise.
fn measured_push_file(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("push.csv");
    std::fs::write(&path, measured_push_text()).unwrap();
    path
}

/// The text of [`measured_push_file`] (also `resources/sample_push.csv`).
fn measured_push_text() -> String {
    use shift_robot::model::calibration::push_effort;
    use shift_robot::physics::{
        default_resources_dir, load_detent, DetentParams, RobotParams, DEG,
    };
    let truth = DetentParams {
        k: 13_000.0,
        x0: 0.0042,
        mu: 0.16,
        offset: 23.2 * DEG,
        ..Default::default()
    };
    let det = load_detent(&default_resources_dir().join("detent_profile.csv"), truth).unwrap();
    let mut rng = shift_robot::random::Random::new(11);
    let mut text = String::from("lever_angle_deg,effort_Nm,direction\n");
    for d in [-1.0, 1.0] {
        for i in 0..=400 {
            let q = 69.0 + 0.06 * i as f64;
            let e = push_effort(&RobotParams::default(), &det, q * DEG, d).unwrap();
            text += &format!("{q},{},{d}\n", e + 0.05 * rng.normal());
        }
    }
    text
}

#[test]
fn the_shipped_sample_push_is_the_synthetic_push_of_a_known_shifter() {
    // UPDATE_SAMPLE_PUSH=1 rewrites it
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/sample_push.csv");
    let text = measured_push_text();
    if std::env::var_os("UPDATE_SAMPLE_PUSH").is_some() {
        std::fs::write(&path, &text).unwrap();
    }
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
}

#[test]
fn fit_writes_a_shifter_within_2_percent_of_the_truth_that_every_command_takes() {
    let dir = scratch("fitw");
    let push = measured_push_file(&dir);
    let shifter = dir.join("fitted.toml");
    let (ok, _, err) = cli(&[
        "fit",
        "--effort",
        push.to_str().unwrap(),
        "--noise",
        "0.05",
        "--write-shifter",
        shifter.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let table: toml::Table = std::fs::read_to_string(&shifter).unwrap().parse().unwrap();
    for (name, truth) in [
        ("detent_k", 13_000.0),
        ("detent_x0", 0.0042),
        ("mu", 0.16),
        ("detent_offset", 23.2f64.to_radians()),
    ] {
        let got = table[name].as_float().unwrap();
        assert!(
            (got / truth - 1.0).abs() < 0.02,
            "{name} = {got}, truth {truth}"
        );
    }
    let (ok, out, err) = cli(&["--json", "--shifter", shifter.to_str().unwrap(), "plate"]);
    assert!(ok, "{err}");
    assert!(out.contains("\"crest_ND\""));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `fit` of the push in `push` from the shifter file `given`, writing the fitted one to `to`.
fn fit_writing_shifter(
    given: &str,
    push: &std::path::Path,
    to: &std::path::Path,
) -> (bool, String, String) {
    cli(&[
        "--shifter",
        given,
        "fit",
        "--effort",
        push.to_str().unwrap(),
        "--write-shifter",
        to.to_str().unwrap(),
    ])
}

#[test]
fn a_fitted_shifter_written_beside_its_plate_still_runs_when_their_directory_moves() {
    let root = scratch("fit-moved");
    let dir = root.join("mine");
    std::fs::create_dir_all(&dir).unwrap();
    let shipped =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/detent_profile.csv");
    std::fs::copy(shipped, dir.join("plate.csv")).unwrap();
    let given = file_in(&dir, "shifter.toml", "profile = \"plate.csv\"\n");
    let push = measured_push_file(&root);
    let fitted = dir.join("fitted.toml");
    let (ok, _, err) = fit_writing_shifter(&given, &push, &fitted);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&fitted).unwrap();
    assert!(text.contains("\nprofile = \"plate.csv\"\n"), "{text}");
    let paper = |shifter: &std::path::Path| {
        let (ok, out, err) = cli(&["--shifter", shifter.to_str().unwrap(), "paper"]);
        assert!(ok, "{err}");
        out
    };
    let before = paper(&fitted);
    let moved = root.join("sent");
    std::fs::rename(&dir, &moved).unwrap();
    assert_eq!(paper(&moved.join("fitted.toml")), before);
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn fit_warns_of_a_fitted_shifter_whose_preload_the_given_one_did_not_warn_of() {
    // detent_R0 0.5 mm above R in P: within a tenth of the given detent_x0 (8 mm), so the given
    // shifter is silent; the push's spring has x0 + R0 = 4.2 mm + R in P, so the fitted x0 is
    // about 3.7 mm, whose tenth R0 is off by more: the fit says so, as its written file does
    let dir = scratch("fit-preload");
    let push = measured_push_file(&dir);
    let given = file_in(
        &dir,
        "given.toml",
        "detent_x0 = 0.008\ndetent_R0 = 0.11961\n",
    );
    let (ok, _, err) = cli(&["--shifter", &given, "plate"]);
    assert!(ok && !err.contains("warning"), "{err}");
    let fitted = dir.join("fitted.toml").display().to_string();
    let (ok, _, err) = fit_writing_shifter(&given, &push, std::path::Path::new(&fitted));
    assert!(ok, "{err}");
    let said = |err: &str| {
        let lines: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
        assert_eq!(lines.len(), 1, "{err}");
        let w = lines[0]
            .split("detent_profile.csv: ")
            .nth(1)
            .unwrap()
            .to_string();
        assert!(w.starts_with("detent_R0 = 119.6100 mm"), "{w}");
        w
    };
    let by_fit = said(&err);
    assert!(err.contains("warning: the fitted shifter: "), "{err}");
    let (ok, _, err) = cli(&["--shifter", &fitted, "plate"]);
    assert!(ok, "{err}");
    assert_eq!(by_fit, said(&err), "the fit warns as its shifter file does");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn fit_refuses_a_push_with_its_effort_sign_flipped_and_a_residual_far_above_the_noise() {
    let dir = scratch("fitf");
    let flipped: String = measured_push_text()
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 0 {
                return format!("{l}\n");
            }
            let f: Vec<&str> = l.split(',').collect();
            let e: f64 = f[1].parse().unwrap();
            format!("{},{},{}\n", f[0], -e, f[2])
        })
        .collect();
    let path = dir.join("flipped.csv");
    std::fs::write(&path, flipped).unwrap();
    let (ok, _, err) = cli(&["fit", "--effort", path.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("wrong sign for the direction"), "{err}");
    let push = measured_push_file(&dir);
    let (ok, _, err) = cli(&[
        "fit",
        "--effort",
        push.to_str().unwrap(),
        "--noise",
        "0.005",
    ]);
    assert!(!ok);
    assert!(err.contains("times the stated noise"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn fit_json_gives_the_fitted_parameters_under_their_own_names_and_the_paper_outcomes() {
    let dir = scratch("fit");
    let file = measured_push_file(&dir);
    let plots = dir.join("plots");
    let (ok, out, err) = cli(&[
        "--json",
        "fit",
        "--effort",
        file.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let near = |name: &str, want: f64| {
        let got = v[name].as_f64().unwrap_or_else(|| panic!("{name} in {v}"));
        assert!(
            ((got - want) / want).abs() < 0.01,
            "{name} = {got}, want {want}"
        );
        assert!(v["std_errors"][name].as_f64().unwrap() > 0.0);
    };
    near("detent_k", 13_000.0);
    near("detent_x0", 0.0042);
    near("mu", 0.16);
    near("detent_offset", 23.2f64.to_radians());
    let paper = v["paper"].as_array().unwrap();
    assert_eq!(paper.len(), 4);
    assert!(
        paper
            .iter()
            .all(|r| r["with_robot"]["final_gear"].is_string()),
        "every run of the fitted shifter lands: {paper:?}"
    );
    assert!((v["rms_residual_nm"].as_f64().unwrap() / 0.05 - 1.0).abs() < 0.15);
    assert!(
        plots
            .join("fit_effort_vs_lever_angle.png")
            .metadata()
            .unwrap()
            .len()
            > 1000
    );
    // the text report names the parameters too
    let (ok, out, _) = cli(&["fit", "--effort", file.to_str().unwrap()]);
    assert!(
        ok && out.contains("detent_k") && out.contains("ND"),
        "{out}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn fit_refuses_a_malformed_effort_file_with_its_line() {
    let dir = scratch("fit_bad");
    let path = dir.join("bad.csv");
    std::fs::write(
        &path,
        "lever_angle_deg,effort_Nm,direction\n80,1.0,-1\n79.9,1.1,sideways\n",
    )
    .unwrap();
    let (ok, out, err) = cli(&["fit", "--effort", path.to_str().unwrap()]);
    assert!(!ok && out.is_empty());
    assert!(
        err.contains("bad.csv:3:") && err.contains("direction"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_noisy_profile_warns_once_about_its_noise_notches_and_profile_noise_fits_it() {
    let dir = scratch("noisy");
    let text = plates::noisy_profile_text(5e-6, 5);
    let path = dir.join("measured.csv");
    std::fs::write(&path, text).unwrap();
    let (ok, out, err) = cli(&["--profile", path.to_str().unwrap(), "paper"]);
    assert!(ok, "{err}");
    assert_eq!(err.matches("warning").count(), 1, "{err}");
    assert!(
        err.contains("measured.csv") && err.contains("not gears"),
        "{err}"
    );
    assert!(
        out.lines()
            .any(|l| l.starts_with("ND") && l.contains("SKIP")),
        "{out}"
    );
    let (ok, _, err) = cli(&[
        "--profile",
        path.to_str().unwrap(),
        "--profile-noise",
        "5e-6",
        "paper",
    ]);
    assert!(ok && !err.contains("warning"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn study_json_recommends_a_block_position_and_refuses_a_bad_file_with_its_line() {
    let dir = scratch("study");
    let file = dir.join("s.toml");
    std::fs::write(
        &file,
        "[study]\nprocess = \"ND\"\nsamples = 8\nseed = 3\n\n[grid]\nlimit_block_lever_angle_deg = [71.5, 72.0]\n\n\
         [uncertain]\nmu = { distribution = \"uniform\", low = 0.13, high = 0.17 }\n",
    )
    .unwrap();
    let out_dir = dir.join("out");
    let (ok, out, err) = cli(&[
        "--json",
        "study",
        file.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--threads",
        "2",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rec = v["recommended_lever_angle_deg"].as_f64().unwrap();
    assert!(rec == 71.5 || rec == 72.0, "{v}");
    assert_eq!(v["points"].as_array().unwrap().len(), 2);
    let runs = std::fs::read_to_string(out_dir.join("runs.csv")).unwrap();
    assert_eq!(runs.lines().count(), 1 + 16);
    assert!(out_dir.join("summary.json").exists());
    // the summary of its own table is the same
    let (ok, again, _) = cli(&[
        "--json",
        "study",
        file.to_str().unwrap(),
        "--summarize",
        out_dir.join("runs.csv").to_str().unwrap(),
    ]);
    assert!(ok && again == out);
    // a misspelt parameter names the line
    std::fs::write(
        &file,
        std::fs::read_to_string(&file)
            .unwrap()
            .replace("mu =", "muu ="),
    )
    .unwrap();
    let (ok, _, err) = cli(&["study", file.to_str().unwrap()]);
    assert!(
        !ok && err.contains("s.toml:10:") && err.contains("muu"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_rig_sequence_cut_by_t_max_says_so_in_json_too() {
    let (ok, out, err) = cli(&["--json", "rig", "--t-max", "5"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["ended"], "t-max", "{v}");
    assert_eq!(v["summary"], "The sequence did not end within --t-max 5 s.");
    assert!(v["shifts"].as_array().unwrap().len() < 4);
}

#[test]
fn sweep_limit_takes_the_process_or_its_start_angle_and_names_the_target_gear() {
    let (ok, nd, err) = cli(&["--json", "sweep-limit", "--angles", "72.0,72.25"]);
    assert!(ok, "{err}");
    let (ok, by_phi0, err) = cli(&[
        "--json",
        "sweep-limit",
        "--angles",
        "72.0,72.25",
        "--phi0",
        "76.3",
    ]);
    assert!(ok, "{err}");
    assert_eq!(nd, by_phi0, "ND is the process from 76.3 deg");
    let (ok, ds, err) = cli(&["sweep-limit", "--process", "DS", "--angles", "66.0,66.5"]);
    assert!(ok, "{err}");
    assert!(ds.starts_with("DS with the limit block"), "{ds}");
    assert!(ds.contains("closest to S"), "{ds}");
    let (ok, _, err) = cli(&["sweep-limit", "--process", "ND", "--phi0", "76.3"]);
    assert!(!ok && err.contains("cannot be used with"), "{err}");
}

#[test]
fn the_rigs_block_by_lever_angle_takes_the_process_it_is_for() {
    let (ok, a, err) = cli(&["--json", "rig", "--limit-lever-angle", "72.25"]);
    assert!(ok, "{err}");
    let (ok, b, err) = cli(&[
        "--json",
        "rig",
        "--limit-lever-angle",
        "72.25",
        "--limit-process",
        "ND",
    ]);
    assert!(ok, "{err}");
    assert_eq!(a, b);
    let (ok, c, err) = cli(&[
        "--json",
        "rig",
        "--limit-lever-angle",
        "72.25",
        "--limit-phi0",
        "80",
    ]);
    assert!(ok, "{err}");
    assert_ne!(
        a, c,
        "the same lever angle from another start is another joint angle"
    );
    let (ok, _, err) = cli(&["rig", "--limit-phi0", "76.3"]);
    assert!(!ok && err.contains("--limit-lever-angle"), "{err}");
}

#[test]
fn the_tool_loads_no_system_library_beyond_the_c_runtime_and_draws_with_its_embedded_font() {
    let exe = env!("CARGO_BIN_EXE_shift-robot");
    let out = Command::new("ldd").arg(exe).output().unwrap();
    let libs = String::from_utf8_lossy(&out.stdout);
    for line in libs.lines() {
        let name = line.split_whitespace().next().unwrap_or("");
        assert!(
            [
                "linux-vdso",
                "libgcc_s",
                "libm.",
                "libc.",
                "/lib64/ld-linux",
                "ld-linux"
            ]
            .iter()
            .any(|ok| name.starts_with(ok)),
            "shift-robot links {name}:\n{libs}"
        );
    }
    // a figure still has its text: the embedded font renders it
    // (into a directory --plot creates)
    let dir = scratch("font");
    let figures = dir.join("figures");
    let (ok, _, err) = cli(&["plate", "--plot", figures.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(figures.join("plate_radius.png").metadata().unwrap().len() > 20_000);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn in_the_shipped_study_a_gear_skip_ends_past_the_target_and_a_fall_back_before_it() {
    // (into a directory --out creates)
    let root = scratch("outcomes");
    let dir = root.join("study");
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/studies/limit_block.toml");
    let (ok, out, err) = cli(&["study", study, "--out", dir.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains("P(fall-back)"), "{out}");
    let text = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|c| *c == n).unwrap();
    let (g, t, skip, back) = (
        col("gear"),
        col("target_gear"),
        col("gear_skip"),
        col("fall_back"),
    );
    let (mut skips, mut backs) = (0, 0);
    for line in lines {
        let c: Vec<&str> = line.split(',').collect();
        let (gear, target): (i32, i32) = (c[g].parse().unwrap(), c[t].parse().unwrap());
        if c[skip] == "1" {
            skips += 1;
            assert!(gear > target, "{line}");
        }
        if c[back] == "1" {
            backs += 1;
            assert!(gear < target, "{line}");
        }
        assert!(!(c[skip] == "1" && c[back] == "1"));
    }
    // both happen in the shipped study: blocks too low let shifters skip, early releases fall back
    assert!(skips > 0 && backs > 0, "{skips} {backs}");
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn a_limit_block_placed_by_its_lever_angle_is_refused_alike_by_simulate_rig_sweep_limit_and_a_study(
) {
    // behind the end stop (the lever never gets there) and above the start (the self-lock
    // block's side): the same refusal, in the same words, whichever command places the block
    let dir = scratch("block_refused");
    for q in [63.3, 80.0] {
        let study = dir.join(format!("block_{q}.toml"));
        std::fs::write(
            &study,
            format!("[study]\nprocess = \"ND\"\nsamples = 2\nseed = 1\n[grid]\nlimit_block_lever_angle_deg = [72.0, {q}]\n"),
        )
        .unwrap();
        let plan = dir.join("plan.csv");
        let out = dir.join("out");
        let said: Vec<String> = [
            vec![
                "simulate",
                "--phi0",
                "76.3",
                "--limit-lever-angle",
                &q.to_string(),
            ],
            vec![
                "rig",
                "--limit-process",
                "ND",
                "--limit-lever-angle",
                &q.to_string(),
            ],
            vec!["sweep-limit", "--angles", &format!("72,{q}")],
            vec![
                "study",
                study.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
            vec![
                "study",
                study.to_str().unwrap(),
                "--plan",
                plan.to_str().unwrap(),
            ],
        ]
        .iter()
        .map(|args| {
            let (ok, _, err) = cli(args);
            assert!(!ok, "{args:?} must be refused");
            let why = err
                .split_once("a limit block at lever angle ")
                .unwrap_or_else(|| panic!("{args:?}: {err}"))
                .1;
            why.trim().to_string()
        })
        .collect();
        assert!(
            said[0].starts_with(&format!("{q:.4} deg is outside the lever's travel from phi0 = 76.3000 deg to the end stop at")),
            "{}",
            said[0]
        );
        assert!(said.iter().all(|s| *s == said[0]), "{said:#?}");
        // nothing was run or written
        assert!(!out.exists() && !plan.exists());
    }
}

#[test]
fn values_converted_to_another_unit_read_in_the_text_as_they_were_given() {
    // 3e-5 m is 0.03 mm and 1e-7 s is 0.0001 ms, without the conversion's last-bit rounding
    let (ok, out, err) = cli(&["--min-detent-depth", "3e-5", "plate"]);
    assert!(ok, "{err}");
    assert!(
        out.lines()
            .next()
            .unwrap()
            .ends_with("with a ball of 1.5 mm (gears: notches at least 0.03 mm deep)"),
        "{out}"
    );
    let (ok, out, err) = cli(&["rig", "--step", "1e-7", "--t-max", "1e-4"]);
    assert!(ok, "{err}");
    assert!(
        out.starts_with("Rig test sequence PRNDS (communication step 0.0001 ms, no limit block)"),
        "{out}"
    );
}

#[test]
fn a_closed_pipe_ends_the_tool_quietly_and_a_full_disk_is_an_error_not_a_panic() {
    // `shift-robot paper | head -1` once head has gone: the pipe's reading end is closed before
    // the tool starts, so its first line meets a closed pipe whatever the timing; the tool ends
    // as a filter killed by SIGPIPE would, with nothing on stderr
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let out = Command::new(env!("CARGO_BIN_EXE_shift-robot"))
        .arg("paper")
        .stdout(writer)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(141));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
    // stdout on a full device: the command's error, no panic
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_shift-robot"))
        .arg("paper")
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(
        err.trim(),
        "shift-robot: error: writing to stdout: No space left on device (os error 28)"
    );
}

#[test]
fn a_study_that_places_a_limit_block_on_the_lever_alone_is_refused_before_any_run() {
    // the block stops the robot's passive joint: with `robot_attached = false` it cannot apply,
    // whether the grid places it by lever angle or the study by its joint angle
    let dir = scratch("block_no_robot");
    for (axis, by) in [
        (
            "limit_block_lever_angle_deg = [71.5, 72.0]",
            "`limit_block_lever_angle_deg` places a limit block",
        ),
        (
            "limit_block_joint_angle = [3.30, 3.32]",
            "`limit_block_joint_angle` places a limit block",
        ),
    ] {
        let study = dir.join("alone.toml");
        std::fs::write(
            &study,
            format!("[study]\nprocess = \"ND\"\nsamples = 2\nseed = 1\n[fixed]\nrobot_attached = false\n[grid]\n{axis}\n"),
        )
        .unwrap();
        let (plan, out) = (dir.join("plan.csv"), dir.join("out"));
        for run in [
            ["--out", out.to_str().unwrap()],
            ["--plan", plan.to_str().unwrap()],
        ] {
            let (ok, _, err) = cli(&["study", study.to_str().unwrap(), run[0], run[1]]);
            assert!(!ok, "{axis} {run:?} must be refused");
            assert!(
                err.contains(by)
                    && err.contains("limit_block_enabled = true")
                    && err.contains("robot_attached = false"),
                "{err}"
            );
        }
        assert!(
            !out.exists() && !plan.exists(),
            "nothing was run or written"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_study_whose_runs_fail_says_how_many_and_why_the_first_did() {
    // a release angle spread wide enough that some samples start off the lever's travel
    let dir = scratch("study_failures");
    let study = dir.join("wide.toml");
    std::fs::write(
        &study,
        "[study]\nprocess = \"ND\"\nsamples = 20\nseed = 2026\n[grid]\nlimit_block_lever_angle_deg = [72.25]\n\
         [uncertain]\nphi0 = { distribution = \"normal\", std = 0.15 }\n",
    )
    .unwrap();
    let out = dir.join("out");
    let (ok, _, err) = cli(&[
        "study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let failed: Vec<(&str, &str)> = runs
        .lines()
        .skip(1)
        .filter_map(|l| {
            let (run, rest) = l.split_once(',')?;
            let why = rest.rsplit(',').next()?;
            (!why.is_empty()).then_some((run, why))
        })
        .collect();
    assert!(!failed.is_empty() && failed.len() < 20, "{runs}");
    let (run, why) = failed[0];
    let warning = format!(
        "shift-robot: warning: {} of 20 runs have no outcome (the results' error column says why); run {run}: ",
        failed.len()
    );
    let said = err
        .lines()
        .find_map(|l| l.strip_prefix(&warning))
        .unwrap_or_else(|| panic!("{warning}: {err}"));
    // the table's column has the message with its commas as semicolons
    assert_eq!(said.replace(',', ";"), why);
    // a study whose runs all start: no warning
    std::fs::write(&study, "[study]\nprocess = \"ND\"\nsamples = 2\nseed = 1\n").unwrap();
    let (ok, _, err) = cli(&[
        "study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok && !err.contains("warning"), "{err}");
}

#[test]
fn a_plate_of_ones_own_with_the_shipped_r0_left_warns_and_plate_prints_the_spring_in_p() {
    let dir = scratch("own-plate");
    file_in(&dir, "plate.csv", &plates::scaled_profile_text(0.9));
    let left = file_in(&dir, "left.toml", "profile = \"plate.csv\"\n");
    // the shipped shifter: no warning, and x0 is the deformation in P
    let (ok, out, err) = cli(&["--json", "plate"]);
    assert!(ok && err.is_empty(), "{err}");
    let shipped: serde_json::Value = serde_json::from_str(&out).unwrap();
    let deformation = shipped["spring"]["deformation_mm"].as_f64().unwrap();
    assert!((deformation - 4.0).abs() < 1e-5, "{deformation}");
    // the plate of another shifter, 0.9 times the radius, with the shipped R0 left: warned
    let (ok, out, err) = cli(&["--shifter", &left, "plate"]);
    assert!(ok, "{err}");
    assert!(
        err.starts_with(&format!("shift-robot: warning: {}: detent_R0 = 119.1100 mm, but the ball centre in P is at R = ", dir.join("plate.csv").display())),
        "{err}"
    );
    let spring = out
        .lines()
        .find(|l| l.starts_with("spring in P: deformation x0 + R0 - R = "))
        .unwrap_or_else(|| panic!("{out}"));
    let (ok, json, _) = cli(&["--shifter", &left, "--json", "plate"]);
    assert!(ok);
    let own: serde_json::Value = serde_json::from_str(&json).unwrap();
    let s = &own["spring"];
    let mm = |k: &str| s[k].as_f64().unwrap();
    assert_eq!(s["gear"], "P");
    assert_eq!(
        mm("radius_mm"),
        own["gears"][0]["radius_mm"].as_f64().unwrap()
    );
    assert!(
        (mm("deformation_mm") - (mm("detent_x0_mm") + mm("detent_r0_mm") - mm("radius_mm"))).abs()
            < 1e-9
    );
    assert!(mm("deformation_mm") > 15.0, "{spring}");
    assert!(
        spring.contains(&format!("= {:.4} mm", mm("deformation_mm"))),
        "{spring}"
    );
    // the R0 the warning gives: x0 is the deformation in P, and no warning
    let r0 = err
        .split("Set detent_R0 = ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .unwrap();
    let set = file_in(
        &dir,
        "set.toml",
        &format!("profile = \"plate.csv\"\ndetent_R0 = {r0}\n"),
    );
    let (ok, json, err) = cli(&["--shifter", &set, "--json", "plate"]);
    assert!(ok && err.is_empty(), "{err}");
    let set: serde_json::Value = serde_json::from_str(&json).unwrap();
    let deformation = set["spring"]["deformation_mm"].as_f64().unwrap();
    assert!((deformation - 4.0).abs() < 1e-4, "{deformation}");
}

#[test]
fn a_push_that_ends_before_the_effort_turns_to_assist_names_the_overtravel_and_rig_takes_a_longer_one(
) {
    let (ok, json, _) = cli(&["--json", "plate"]);
    assert!(ok);
    let plate: serde_json::Value = serde_json::from_str(&json).unwrap();
    let crest = plate["crests"][0]["lever_angle_deg"].as_f64().unwrap();
    // a tenth of a degree past P-R's crest, the effort has not turned yet
    let (ok, out, err) = cli(&["rig", "--overtravel", "0.1"]);
    assert!(ok, "{err}");
    assert!(
        err.contains(&format!(
            "shift 1 reached the end of its push at {:.3} deg, overtravel = 0.100 deg past crest_PR = {crest:.3} deg, without the effort turning to assist; the actuators hold (a longer push: a larger overtravel)",
            crest - 0.1
        )),
        "{err}"
    );
    assert!(
        out.contains("The sequence stopped with a fault after 0 shifts."),
        "{out}"
    );
    // nearly the longest push the crests allow: the sequence ends as at the default 2 deg
    // (ND skips into S without a limit block), the release rule ending each push
    let last = |out: &str| out.lines().last().unwrap_or_default().to_string();
    let (ok, default, _) = cli(&["rig"]);
    assert!(ok);
    let (ok, out, err) = cli(&["rig", "--overtravel", "5.5"]);
    assert!(ok && !err.contains("end of its push"), "{err}");
    assert!(
        out.contains("P->R ") && last(&out) == last(&default),
        "{out}"
    );
    // past the gap between two crests: refused, in the option's degrees too
    assert_refused_saying(
        &["rig", "--overtravel", "10"],
        "rad (10.000 deg) must be below the smallest gap between crests",
    );
}

#[test]
fn the_rigs_report_lists_the_robot_and_the_controller_as_the_sequence_ran_them() {
    // the robot starts in P's notch with the limit block the rig fits, and the controller
    // pushes with the rig's options: the report's tables say so, not the global defaults
    let dir = scratch("cli-report-as-run");
    let (ok, plate, err) = cli(&["--json", "plate"]);
    assert!(ok, "{err}");
    let plate: serde_json::Value = serde_json::from_str(&plate).unwrap();
    let p_notch = plate["gears"][0]["notch_deg"].as_f64().unwrap();
    let row = |html: &str, name: &str| -> String {
        let at = format!("<tr><td><code>{name}</code></td><td class=\"v\">");
        let from = html.find(&at).unwrap_or_else(|| panic!("no row {name}")) + at.len();
        html[from..].split('<').next().unwrap().to_string()
    };
    let report = dir.join("rig");
    let (ok, _, err) = cli(&[
        "rig",
        "--limit-joint-angle",
        "188.5",
        "--slider-speed",
        "30",
        "--overtravel",
        "3",
        "--release-torque",
        "0.2",
        "--step",
        "5e-4",
        "--report",
        &report.display().to_string(),
    ]);
    assert!(ok, "{err}");
    let html = std::fs::read_to_string(report.join("report.html")).unwrap();
    assert_eq!(row(&html, "phi0"), format!("{p_notch:.4} deg"));
    assert_eq!(row(&html, "limit_block_enabled"), "true");
    assert_eq!(row(&html, "limit_block_joint_angle"), "188.5000 deg");
    assert_eq!(row(&html, "slider_speed"), "0.03 m/s");
    assert_eq!(row(&html, "overtravel"), "3.0000 deg");
    assert_eq!(row(&html, "release_torque"), "0.2 N.m");
    // a value without a display unit reads as the FMU takes it, with its unit, and a small one
    // as a number, not a row of zeros
    assert_eq!(row(&html, "detent_k"), "12700 N/m");
    assert_eq!(row(&html, "rel_tol"), "1e-8");
    let crest = |k: usize| {
        format!(
            "{:.4} deg",
            plate["crests"][k]["lever_angle_deg"].as_f64().unwrap()
        )
    };
    assert_eq!(row(&html, "crest_PR"), crest(0));
    assert_eq!(row(&html, "crest_DS"), crest(3));
    assert!(
        html.contains("Communication step between controller and robot: 0.5 ms."),
        "{html}"
    );
    // characteristic's report runs the rig at its defaults: no limit block, the default push
    let report = dir.join("characteristic");
    let (ok, _, err) = cli(&["characteristic", "--report", &report.display().to_string()]);
    assert!(ok, "{err}");
    let html = std::fs::read_to_string(report.join("report.html")).unwrap();
    assert_eq!(row(&html, "phi0"), format!("{p_notch:.4} deg"));
    assert_eq!(row(&html, "limit_block_enabled"), "false");
    assert_eq!(row(&html, "slider_speed"), "0.04 m/s");
    assert_eq!(row(&html, "overtravel"), "2.0000 deg");
    assert!(html.contains("Communication step between controller and robot: 1 ms."));
}

#[test]
fn a_slow_push_that_outlasts_the_controllers_timeout_names_it_and_rig_takes_a_longer_one() {
    // at 5 mm/s the first push takes longer than the 5 s a phase may: the fault says the
    // timeout, and --timeout lets the same push run to its release
    let (ok, out, err) = cli(&["rig", "--slider-speed", "5"]);
    assert!(ok, "{err}");
    assert!(
        out.contains("The sequence stopped with a fault after 0 shifts."),
        "{out}"
    );
    assert!(
        err.contains("the Push phase of shift 1 took longer than timeout = 5.0 s")
            && err.contains("a larger timeout"),
        "{err}"
    );
    let (ok, out, err) = cli(&[
        "--json",
        "rig",
        "--slider-speed",
        "5",
        "--timeout",
        "20",
        "--t-max",
        "120",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_ne!(v["ended"], "fault", "{out}");
    assert_eq!(v["shifts"][0]["gear_reached"], "R", "{out}");
    // the controller's other options are checked as RigController checks its parameters
    for (option, value, says) in [
        ("--dwell", "-1", "dwell = -1.0 must be finite and >= 0"),
        ("--hold-time", "0", "must be > 0"),
        ("--rest-speed", "-0.2", "must be > 0"),
    ] {
        let (ok, _, err) = cli(&["rig", option, value]);
        assert!(!ok && err.contains(says), "{option} {value}: {err}");
    }
}

#[test]
fn shock_and_vibration_json_carry_the_load_their_title_names_and_how_many_cases_held() {
    let json = |args: &[&str]| -> serde_json::Value {
        let (ok, out, err) = cli(&[&["--json"], args].concat());
        assert!(ok, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    // the held count is the text's "N of M cases held their gear"
    let held_line = |args: &[&str]| -> String {
        let (ok, out, err) = cli(args);
        assert!(ok, "{err}");
        out.lines().last().unwrap().to_string()
    };
    let shock = [
        "shock",
        "--peak",
        "300",
        "--duration-ms",
        "4",
        "--after",
        "0.3",
        "--direction",
        "-x",
    ];
    let v = json(&shock);
    assert_eq!(
        v["load"],
        serde_json::json!({"shape": "half-sine", "peak_m_s2": 300.0, "duration_ms": 4.0, "after_s": 0.3})
    );
    let cases = v["cases"].as_array().unwrap();
    let held = cases.iter().filter(|c| c["held"] == true).count();
    assert_eq!(cases.len(), 10, "5 gears, with the robot and without");
    assert_eq!(v["held_cases"], held);
    assert!(held_line(&shock).starts_with(&format!("{held} of 10 cases held their gear")));
    // the default PSD by its name, a PSD file by its path; the signal as synthesized
    let vibration = [
        "vibration",
        "--duration",
        "0.5",
        "--seed",
        "7",
        "--direction",
        "+y",
    ];
    let v = json(&vibration);
    let load = &v["load"];
    assert_eq!(
        load["psd"],
        "ISO 16750-3 test IV, passenger car, sprung masses (vehicle body)"
    );
    assert_eq!(load["band_hz"], serde_json::json!([10.0, 1000.0]));
    assert!((load["rms_m_s2"].as_f64().unwrap() - 27.8).abs() < 0.05);
    assert_eq!(
        (&load["duration_s"], &load["seed"], &load["sample_rate_hz"]),
        (
            &serde_json::json!(0.5),
            &serde_json::json!(7),
            &serde_json::json!(8192.0)
        )
    );
    let held = v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["held"] == true)
        .count();
    assert_eq!(v["held_cases"], held);
    assert!(held_line(&vibration).starts_with(&format!("{held} of 10 cases held their gear")));
    let dir = scratch("cli-vibration-psd");
    let psd = dir.join("flat.csv");
    std::fs::write(&psd, "frequency_hz,psd_m2_s4_per_hz\n20,0.5\n200,0.5\n").unwrap();
    let v = json(&[
        "vibration",
        "--psd",
        psd.to_str().unwrap(),
        "--duration",
        "0.5",
        "--direction",
        "+x",
    ]);
    assert_eq!(v["load"]["psd"], psd.to_str().unwrap());
    assert_eq!(v["load"]["band_hz"], serde_json::json!([20.0, 200.0]));
    // a flat PSD of 0.5 (m/s2)^2/Hz over 180 Hz: 90 (m/s2)^2, rms sqrt(90)
    assert!((v["load"]["rms_m_s2"].as_f64().unwrap() - 90f64.sqrt()).abs() < 1e-9);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn vibration_over_several_seeds_runs_each_seeds_signal_and_counts_each_case_over_them() {
    let json = |args: &[&str]| -> serde_json::Value {
        let (ok, out, err) = cli(&[
            &[
                "--json",
                "vibration",
                "--duration",
                "1",
                "--direction",
                "+x",
            ],
            args,
        ]
        .concat());
        assert!(ok, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    let v = json(&["--seed", "2", "--seeds", "3"]);
    assert_eq!(
        (&v["load"]["seed"], &v["load"]["seeds"]),
        (&serde_json::json!(2), &serde_json::json!(3))
    );
    // the cases are those of the three seeds run one at a time
    let one_by_one: Vec<serde_json::Value> = ["2", "3", "4"]
        .iter()
        .flat_map(|s| json(&["--seed", s])["cases"].as_array().unwrap().clone())
        .collect();
    assert_eq!(v["cases"].as_array().unwrap(), &one_by_one);
    assert!(one_by_one.iter().all(|r| r["seed"].is_u64()));
    // each case over its seeds
    let by_case = v["by_case"].as_array().unwrap();
    assert_eq!(by_case.len(), 10, "5 gears, with the robot and without");
    for c in by_case {
        let runs: Vec<&serde_json::Value> = one_by_one
            .iter()
            .filter(|r| r["gear"] == c["gear"] && r["robot_attached"] == c["robot_attached"])
            .collect();
        assert_eq!(runs.len(), 3);
        assert_eq!(c["seeds"], 3);
        assert_eq!(
            c["held_seeds"],
            runs.iter().filter(|r| r["held"] == true).count()
        );
        let mut exc: Vec<f64> = runs
            .iter()
            .map(|r| r["excursion_deg"].as_f64().unwrap())
            .collect();
        exc.sort_by(f64::total_cmp);
        assert_eq!(
            (
                c["excursion_deg_median"].as_f64(),
                c["excursion_deg_max"].as_f64()
            ),
            (Some(exc[1]), Some(exc[2]))
        );
        let hits: Vec<u64> = runs
            .iter()
            .map(|r| r["end_stop_hits"].as_u64().unwrap())
            .collect();
        assert_eq!(c["end_stop_hits_min"].as_u64(), hits.iter().min().copied());
        assert_eq!(c["end_stop_hits_max"].as_u64(), hits.iter().max().copied());
        let finals = c["final_gears"].as_array().unwrap();
        for f in finals {
            let n = runs.iter().filter(|r| r["final_gear"] == f["gear"]).count();
            assert_eq!(f["seeds"], n, "{c}");
        }
        assert_eq!(
            finals
                .iter()
                .map(|f| f["seeds"].as_u64().unwrap())
                .sum::<u64>(),
            3
        );
    }
    let held = by_case.iter().filter(|c| c["held_seeds"] == 3).count();
    assert_eq!(v["held_cases"], held);
    let (ok, out, err) = cli(&[
        "vibration",
        "--duration",
        "1",
        "--direction",
        "+x",
        "--seed",
        "2",
        "--seeds",
        "3",
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("(seeds 2 to 4)"), "{out}");
    assert_eq!(
        out.lines().last(),
        Some(format!("{held} of 10 cases held their gear under all 3 seeds").as_str())
    );
    // what cannot apply is refused
    for (args, says) in [
        (
            vec!["vibration", "--seeds", "0"],
            "`0` is not a number of seeds from 1 to 10000",
        ),
        (
            vec!["vibration", "--seeds", "10001"],
            "`10001` is not a number of seeds from 1 to 10000",
        ),
        (
            vec!["vibration", "--seeds", "2", "--write-signal", "/dev/null"],
            "--write-signal writes one seed's signal, and --seeds 2 asks for 2",
        ),
        (
            vec![
                "vibration",
                "--seed",
                "18446744073709551615",
                "--seeds",
                "2",
            ],
            "runs past the largest seed",
        ),
    ] {
        assert_refused_saying(&args, says);
    }
}

#[test]
fn under_the_default_vibration_along_x_the_bare_lever_in_d_holds_it_with_seeds_1_to_4_not_5() {
    // docs/model.md section 13: one seed is one sample of the random load
    let (ok, out, err) = cli(&["--json", "vibration", "--seeds", "5", "--direction", "+x"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let held: Vec<(u64, bool, &str)> = v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["gear"] == "D" && r["robot_attached"] == false)
        .map(|r| {
            (
                r["seed"].as_u64().unwrap(),
                r["held"] == true,
                r["final_gear"].as_str().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        held,
        [
            (1, true, "D"),
            (2, true, "D"),
            (3, true, "D"),
            (4, true, "D"),
            (5, false, "S")
        ]
    );
}
