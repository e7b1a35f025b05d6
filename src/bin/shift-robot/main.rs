//! `shift-robot`: the native command-line tool. Runs the model without FMI: the paper's table,
//! single simulations with a CSV time series, the limit-block sweep of Fig. 11, the rig's test
//! sequence, design studies and the calibration fit. One module per command, each with its
//! arguments and its `run`; this file only parses and dispatches.

/// `println!` for what the tool prints on stdout: [`common::write_stdout`] stops the tool quietly
/// when stdout is closed (`shift-robot paper | head -3`), as a Unix filter does, and with an
/// error message when it cannot be written (a full disk), where `println!` would panic.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::common::write_stdout(format_args!($($arg)*))
    };
}

mod characteristic;
mod common;
mod fit;
mod loads;
mod paper;
mod plate;
mod plot;
mod recorded;
mod report;
mod rig;
mod simulate;
mod study;
mod sweep;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "shift-robot",
    version,
    about = "Shift robot with passive joint and gear shifter (native model, no FMI)",
    after_help = "Exit status: 0 done; 1 an error (said on stderr); 2 a usage error; 3 a verdict \
                  that FAILS its --spec (characteristic, rig, report), with everything written."
)]
struct Cli {
    #[command(flatten)]
    global: common::Global,
    #[command(subcommand)]
    command: Command,
}

// `defer`: only the command invoked builds its arguments (the others only their names and
// descriptions, for the help), which was most of the tool's start-up. Each command's description
// is its variant's doc comment below; the commands' argument structs carry plain comments, since
// a deferred struct's doc comment would replace its variant's in the command's help.
#[derive(Subcommand)]
#[command(defer = true)]
enum Command {
    /// The plate's gears (notch, depth), crests, travel and RigController's crest parameters for
    /// the shifter's ball.
    Plate(plate::PlateArgs),
    /// The force-travel characteristic (a quasi-static push from the first notch to the last)
    /// and each transition's metrics: peak, most assisting effort, snap ratio, climb work.
    Characteristic(characteristic::CharacteristicArgs),
    /// The table of docs/model.md section 8: PR, RN, ND, DS with and without the robot.
    Paper(paper::PaperArgs),
    /// One passive process, or an active push followed by the passive process.
    Simulate(simulate::SimulateArgs),
    /// ND with the limit block at a range or list of lever angles (the paper's Fig. 11).
    SweepLimit(sweep::SweepArgs),
    /// The rig's test sequence (P to S) with the rig controller coupled in-process: one row per
    /// shift (released at, peak effort, shift displacement, gear reached, gear-skip, settle time).
    Rig(rig::RigArgs),
    /// A design study (TOML): a grid of block positions or parameters under sampled tolerances,
    /// run on every core; writes the results table and the summary.
    Study(study::StudyArgs),
    /// Fit detent_k, detent_x0, mu and detent_offset to a rig's measured quasi-static push
    /// (CSV lever_angle_deg,effort_Nm,direction), and run the paper's table on the fitted model.
    Fit(fit::FitArgs),
    /// The test report (DIR/report.html) of a run recorded in a system tool: DIR's rig.json,
    /// rig.csv and characteristic.csv (scripts/shiftrig.py --report DIR writes them).
    Report(recorded::RecordedArgs),
    /// A half-sine shock on the base (default ISO 16750-3's 500 m/s2, 6 ms, along +-X and +-Y)
    /// with the lever at rest in each gear, alone and with the robot: per gear, whether the
    /// lever held it, its largest excursion from the notch and the end-stop impacts.
    Shock(loads::ShockArgs),
    /// Random vibration of the base from an acceleration PSD (default ISO 16750-3's vehicle
    /// body), synthesized with a seed, with the lever at rest in each gear: the shock's outcomes.
    Vibration(loads::VibrationArgs),
}

impl Command {
    /// For a command that integrates nothing, its name and what it does instead: the
    /// integrator's tolerances cannot apply to it. (`report` takes them: they are the recorded
    /// run's, for its report's parameter table.)
    fn integrates_nothing(&self) -> Option<(&'static str, &'static str)> {
        match self {
            Command::Plate(_) => Some(("plate", "it reads the plate's geometry")),
            Command::Characteristic(a) if a.report.is_none() => Some((
                "characteristic",
                "its push is quasi-static (with --report, the rig's run takes them)",
            )),
            _ => None,
        }
    }
}

/// The exit status of a command whose verdict against its `--spec` is FAIL, with its table,
/// JSON and report written all the same: a script tells a failed shifter from a failed run
/// (status 1, an error; 2, clap's usage error) and from a pass (0).
const SPEC_FAILS: u8 = 3;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let g = &cli.global;
    let result = match cli.command.integrates_nothing() {
        Some((command, instead)) => g.refuse_tolerances(command, instead),
        None => Ok(()),
    }
    .and_then(|()| match &cli.command {
        Command::Characteristic(a) => characteristic::run(g, a),
        Command::Rig(a) => rig::run(g, a),
        Command::Report(a) => recorded::run(g, a),
        Command::Plate(a) => plate::run(g, a).map(|()| None),
        Command::Paper(a) => paper::run(g, a).map(|()| None),
        Command::Simulate(a) => simulate::run(g, a).map(|()| None),
        Command::SweepLimit(a) => sweep::run(g, a).map(|()| None),
        Command::Study(a) => study::run(g, a).map(|()| None),
        Command::Fit(a) => fit::run(g, a).map(|()| None),
        Command::Shock(a) => loads::shock(g, a).map(|()| None),
        Command::Vibration(a) => loads::vibration(g, a).map(|()| None),
    });
    match result {
        Ok(Some(false)) => ExitCode::from(SPEC_FAILS),
        Ok(_) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("shift-robot: error: {e}");
            ExitCode::FAILURE
        }
    }
}
