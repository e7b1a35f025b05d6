//! The hybrid automaton of the shift robot (phases, stick/slip, stops, outcomes; docs/model.md
//! sections 5–7), its settings, and the paper's scenarios. Joins [`crate::physics`] and
//! [`crate::ode`]; knows nothing of FMI.

pub mod calibration;
mod hybrid;
pub mod quality;
pub mod scenario;
mod settings;
pub mod vehicle;

pub use hybrid::{
    check_phi0, Config, Inputs, ModelError, Motion, Outputs, Phase, ShiftRobot, State, Stop,
    EVENT_INDICATORS,
};
pub use settings::{Settings, DEFAULT_PROFILE, MAX_BASE_ACCELERATION};
