//! The FMI 2.0 Co-Simulation layer: model description, instance and call-sequence state
//! machine, and the exported C ABI. Knows the model only through [`model_api::CoSimModel`] and
//! the variable table.

pub mod ffi;
pub mod instance;
pub mod model_api;
pub mod xml;
