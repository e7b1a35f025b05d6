//! ShiftRobot: the dynamics of a gear-shifter test robot with a passive joint, and the gear shifter
//! it tests (see MODEL.md). Layers, with dependencies pointing one way:
//! [`physics`] → [`ode`] → [`model`] → [`fmi2`].
#![deny(unsafe_code)]

pub mod fmi2;
pub mod model;
pub mod ode;
pub mod physics;
