//! The hybrid automaton of MODEL.md sections 5–7 (phases, stick/slip, stops, outcomes), the
//! paper's scenarios, and the variable table. Joins [`crate::physics`] and [`crate::ode`];
//! knows nothing of FMI.

mod hybrid;
pub mod scenario;
pub mod snapshot;
pub mod variables;

pub use hybrid::{
    Config, Inputs, ModelError, Motion, Outputs, Phase, ShiftRobot, State, Stop, EVENT_INDICATORS,
};
