//! The physics of MODEL.md: parameters, kinematics and dynamics of the robot, and the detent.
//! Pure functions over small values; knows nothing of the solver or of FMI.

pub mod detent;
pub mod jet;
pub mod kinematics;
pub mod params;
pub mod profile;

pub use detent::{Detent, DetentState, Gear};
pub use kinematics::{Inertia, Mechanism};
pub use params::{DetentParams, ParamError, RobotParams, DEG};
pub use profile::{Profile, ProfileError};
