//! Design studies (docs/model.md section 11): a grid of block positions or parameters, each under
//! sampled part tolerances and release angles, run natively on every core or through the FMU by
//! any other runner, and summarized as probabilities with confidence intervals. Knows the model
//! and the ShiftRobot variable table (study files name the FMU's parameters), nothing of FMI.

pub mod run;
pub mod spec;
pub mod summary;

pub use run::{check, plan, run_native, settings_of, PlannedRun, RunOutcome};
pub use spec::{range_values, Distribution, Study, BLOCK_AXIS};
pub use summary::{plan_csv, read_results, results_csv, summarize, Summary};

/// Read and parse a study file.
pub fn load(path: &std::path::Path) -> Result<Study, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    Study::parse(&text, &path.display().to_string())
}
