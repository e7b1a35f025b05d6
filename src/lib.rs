//! ShiftRobot: the dynamics of a gear-shifter test robot with a passive joint, the gear shifter
//! it tests, and the rig that runs its test sequence (docs/model.md). Layers, with dependencies
//! pointing one way: [`physics`] → [`ode`] → [`model`] (and [`rig`]); the version-neutral FMU
//! engine [`fmu`] (with the C-ABI scaffold both shells share) → the C shells [`fmi2`] and [`fmi3`];
//! [`fmus`] joins each model to the export layer.
#![deny(unsafe_code)]

pub mod csv_file;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod fmus;
pub mod model;
pub mod number;
pub mod ode;
pub mod physics;
pub mod random;
pub mod rig;
pub mod study;
pub mod toml_file;
