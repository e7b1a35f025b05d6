//! The exported models: each is a model module plus its table and its [`crate::fmu::FmuModel`]
//! impl; fmu-build's registry lists them, and the packager builds one binary and FMU each
//! (docs/export-layer.md).

pub mod bouncing_ball;
pub mod rig_controller;
pub mod shift_robot;
