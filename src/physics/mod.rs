//! The physics of docs/model.md: parameters, kinematics and dynamics of the robot, and the detent.
//! Pure functions over small values; knows nothing of the solver or of FMI.

pub mod detent;
pub mod jet;
pub mod kinematics;
pub mod params;
pub mod profile;
pub mod radius;
pub mod smoothing;

pub use detent::{Detent, DetentState, Gear};
pub use kinematics::{BaseAccel, Inertia, Mechanism};
pub use params::{DetentParams, ParamError, RobotParams, DEG};
pub use profile::{Dimensions, Profile, ProfileError};

/// Directory of the default shifter data shipped with the crate (`resources/`).
pub fn default_resources_dir() -> std::path::PathBuf {
    std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/resources"))
}

/// Load a plate profile and build the detent with `params`; errors name the file.
pub fn load_detent(profile_path: &std::path::Path, params: DetentParams) -> Result<Detent, String> {
    let profile = Profile::load(profile_path).map_err(|e| e.to_string())?;
    Detent::new(&profile, params)
}
