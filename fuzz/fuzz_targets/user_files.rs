//! Every text file a user writes for the tool, other than the plate (`profile_csv`): a study, a
//! shift-quality spec, a shifter, a measured push, a base-acceleration signal and a vibration
//! PSD. Any text gives what the file says or an error naming the file; nothing panics. What a
//! study or shifter accepts goes on to what every command does with it first: a study's plan,
//! a shifter's settings and their validation.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shift_robot::model::vehicle::{BaseSignal, Psd};
use shift_robot::model::{calibration, quality, Settings};
use shift_robot::study::{plan, Study};
use std::path::Path;

fn names_the_file<T>(result: Result<T, String>, file: &str) -> Option<T> {
    result
        .map_err(|e| assert!(e.contains(file), "an error that does not name {file}: {e}"))
        .ok()
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Some(study) = names_the_file(Study::parse(text, "study.toml"), "study.toml") {
        // a plan of many runs is only slow, not wrong: the parser bounds it (MAX_RUNS)
        if study.grid_points().saturating_mul(study.samples) <= 10_000 {
            let runs = plan(&study);
            assert_eq!(runs.len(), study.grid_points() * study.samples);
        }
    }
    names_the_file(quality::Spec::parse(text, "spec.toml"), "spec.toml");
    names_the_file(calibration::parse_effort(text, "push.csv"), "push.csv");
    names_the_file(BaseSignal::parse_csv(text, "base.csv"), "base.csv");
    names_the_file(Psd::parse_csv(text, "psd.csv"), "psd.csv");
    let file = Path::new("/nonexistent/shifter.toml");
    let parsed = shift_robot::fmus::shift_robot::shifter::Shifter::parse(text, file);
    if let Some(shifter) = names_the_file(parsed, "shifter.toml") {
        let mut settings = Settings::default();
        names_the_file(shifter.apply(&mut settings), "shifter.toml");
    }
});
