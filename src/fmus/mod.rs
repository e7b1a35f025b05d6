//! The exported models: each is a model module plus its table and its [`crate::fmu::FmuModel`]
//! impl. The binaries are the thin cdylib crates under `fmus/` (one `export_fmi2!` each).

pub mod rig_controller;
pub mod shift_robot;
