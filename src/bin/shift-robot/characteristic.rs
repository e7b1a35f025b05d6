//! `shift-robot characteristic`: the shifter's force–travel characteristic, a quasi-static push
//! from the first gear's notch to the last one's toward S, and each transition's metrics (peak
//! effort, most assisting effort, force drop, snap ratio, crest, climb work), judged against a
//! spec with `--spec`.

use crate::common::*;
use crate::plot;
use clap::Args;
use serde::Serialize;
use shift_robot::model::quality::{characteristic, Check, Spec, Transition};
use shift_robot::physics::DEG;
use std::path::PathBuf;

// The force–travel characteristic and its metrics per transition.
#[derive(Args)]
pub struct CharacteristicArgs {
    /// Judge every metric against this spec (TOML: [transition.<PR|RN|ND|DS|all>] limits);
    /// with --report, the rig's shifts too, as the report does. Exit status 3 when some metric
    /// FAILS (the output is written all the same).
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
    /// Write the characteristic with its metrics marked (PNG) into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Write the test report, DIR/report.html, with the rig's sequence at its defaults beside
    /// the characteristic.
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
}

#[derive(Serialize)]
struct Report<'a> {
    transitions: &'a [Transition],
    /// Every judged metric (with --spec).
    checks: Vec<Check>,
    /// Whether every judged metric passed (null without --spec).
    pass: Option<bool>,
    units: std::collections::BTreeMap<&'static str, &'static str>,
}

/// The command's verdict against its `--spec` (None without one): the exit status says it.
pub fn run(cli: &Global, a: &CharacteristicArgs) -> Result<Option<bool>, String> {
    let judged = if a.report.is_some() {
        Judged::Both
    } else {
        Judged::Transitions
    };
    let spec = load_spec(a.spec.as_deref(), judged)?;
    let detent = cli.detent()?;
    let robot = cli.config()?.robot;
    let c = characteristic(&robot, &detent)?;
    // with --report, the verdict is the report's: the shifts of the rig run at its defaults
    // are judged too
    let rig_run = match &a.report {
        Some(_) => Some(crate::rig::run_sequence(
            &cli.config()?,
            detent,
            &crate::rig::default_args(),
        )?),
        None => None,
    };
    let checks = match (&spec, &rig_run) {
        (None, _) => Vec::new(),
        (Some(s), Some(run)) => crate::rig::all_checks(Some(s), &c, &run.rows),
        (Some(s), None) => s.judge_transitions(&c.transitions),
    };
    let pass = verdict(
        a.spec.as_deref().zip(spec.as_ref()),
        &checks,
        &c.transitions,
        rig_run.as_ref().map(|r| &r.rows[..]),
    )?;
    if let (Some(dir), Some(run)) = (&a.report, &rig_run) {
        let path = crate::rig::write_report(
            &cli.settings()?,
            &cli.profile_path()?,
            dir,
            &run.sequence(),
            &c,
            &checks,
            a.spec.as_deref().zip(pass),
        )?;
        eprintln!("wrote {}", path.display());
    }
    if cli.json {
        print_json(&Report {
            transitions: &c.transitions,
            checks,
            pass,
            units: [
                ("peak_effort_Nm", "N.m"),
                ("min_effort_Nm", "N.m"),
                ("force_drop_Nm", "N.m"),
                ("snap_ratio", "1"),
                ("climb_work_J", "J"),
                ("peak_lever_angle_deg", "deg"),
                ("crest_lever_angle_deg", "deg"),
            ]
            .into_iter()
            .collect(),
        })?;
    } else {
        out!("Force-travel characteristic (quasi-static push toward S; effort positive where it resists)");
        out!("shift  peak (N m)  at (deg)  min (N m)  drop (N m)  snap ratio  crest (deg)  climb work (J)");
        for t in &c.transitions {
            out!(
                "{}->{}  {:>10.3}  {:>8.3}  {:>9.3}  {:>10.3}  {:>10.3}  {:>11}  {:>14.4}",
                t.from,
                t.to,
                t.peak_effort_nm,
                t.peak_lever_angle_deg,
                t.min_effort_nm,
                t.force_drop_nm,
                t.snap_ratio,
                crest_text(t),
                t.climb_work_j
            );
        }
        print_checks(&checks, pass);
    }
    if let Some(dir) = &a.plot {
        let pts: Vec<(f64, f64)> = c.points.iter().map(|p| (p.0 / DEG, p.1)).collect();
        let f = plot::characteristic_figure(dir, &pts, &c.transitions)?;
        if !cli.json {
            out!("wrote {}", f.display());
        }
    }
    Ok(pass)
}

/// A transition's crest (deg, 3 decimals), or "none" where the effort never turns to assist.
pub fn crest_text(t: &Transition) -> String {
    t.crest_lever_angle_deg
        .map_or_else(|| "none".to_string(), |c| format!("{c:.3}"))
}

/// What a command's verdict judges: the characteristic's transitions (`characteristic`), the
/// rig's shifts (`rig`), or both (a report).
#[derive(Clone, Copy, PartialEq)]
pub enum Judged {
    Transitions,
    Shifts,
    Both,
}

/// Read `--spec FILE` for a verdict on `judged`. A spec that sets no limit on what is judged is
/// refused, naming the file: its verdict would pass with nothing judged.
pub fn load_spec(path: Option<&std::path::Path>, judged: Judged) -> Result<Option<Spec>, String> {
    let Some(path) = path else { return Ok(None) };
    let spec = Spec::load(path)?;
    let unjudged = match judged {
        Judged::Transitions if spec.transition.is_empty() => Some((
            "`characteristic` judges the characteristic's transitions",
            "[transition]",
            "[shift] limits judge the rig's shifts: `rig --spec`, or with `--report`",
        )),
        Judged::Shifts if spec.shift.is_empty() => Some((
            "`rig` judges the rig's shifts",
            "[shift]",
            "[transition] limits judge the characteristic: `characteristic --spec`, or with `--report`",
        )),
        _ => None,
    };
    match unjudged {
        Some((judges, section, others)) => Err(format!(
            "{}: {judges}, and the spec sets no {section} limit ({others})",
            path.display()
        )),
        None => Ok(Some(spec)),
    }
}

/// Whether every judged metric passed (None without a spec): the `transitions` and, where the
/// command judges them, the rig's `shifts`. A sequence that made no shift against a spec with
/// shift limits FAILS: a shift test that could not shift. A spec none of whose limits met a
/// metric otherwise is refused, naming its tables and what was judged: its verdict would pass
/// with nothing judged (`[transition.PR]` for a plate whose gears are not P, R, N, D, S, or
/// `[shift.ND]` for a rig order without ND).
pub fn verdict(
    spec: Option<(&std::path::Path, &Spec)>,
    checks: &[Check],
    transitions: &[Transition],
    shifts: Option<&[crate::rig::ShiftRow]>,
) -> Result<Option<bool>, String> {
    let Some((path, spec)) = spec else {
        return Ok(None);
    };
    let no_shift = shifts.is_some_and(|s| s.is_empty()) && !spec.shift.is_empty();
    if checks.is_empty() && !no_shift {
        let tables: Vec<String> = (spec.transition.keys().map(|k| format!("[transition.{k}]")))
            .chain(spec.shift.keys().map(|k| format!("[shift.{k}]")))
            .collect();
        let names = |kind: &str, of: Vec<(&String, &String)>| {
            (!of.is_empty()).then(|| {
                let names: Vec<String> = of.iter().map(|(f, t)| format!("{f}{t}")).collect();
                format!("the {kind} {}", names.join(", "))
            })
        };
        let judged: Vec<String> = [
            names(
                "transitions",
                transitions.iter().map(|t| (&t.from, &t.to)).collect(),
            ),
            names(
                "shifts",
                shifts
                    .unwrap_or_default()
                    .iter()
                    .map(|r| (&r.from, &r.to))
                    .collect(),
            ),
        ]
        .into_iter()
        .flatten()
        .collect();
        return Err(format!(
            "{}: none of the spec's limits applies: it sets {}, and what is judged here is {}",
            path.display(),
            tables.join(", "),
            judged.join(" and ")
        ));
    }
    Ok(Some(!no_shift && checks.iter().all(|k| k.pass)))
}

/// The verdict in words, for the text and the report: `pass` false while every judged metric
/// passed means the sequence made no shift ([`verdict`]).
pub fn verdict_text(checks: &[Check], pass: bool) -> &'static str {
    if pass {
        "Every metric passes the spec."
    } else if checks.iter().all(|k| k.pass) {
        "No shift was made, so no shift metric was judged: the sequence FAILS the spec."
    } else {
        "Some metric FAILS the spec."
    }
}

/// The spec's verdicts in text.
pub fn print_checks(checks: &[Check], pass: Option<bool>) {
    let Some(pass) = pass else { return };
    for k in checks {
        out!(
            "  {:<10} {:<3} {:<17} {:>10.4}  {:<14} {}",
            k.table,
            k.of,
            k.metric,
            k.value,
            k.limit,
            if k.pass { "pass" } else { "FAIL" }
        );
    }
    out!("{}", verdict_text(checks, pass));
}
