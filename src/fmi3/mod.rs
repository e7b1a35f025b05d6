//! FMI 3.0 over any [`crate::fmu::FmuModel`]: the model description ([`xml`]) and the C ABI
//! ([`ffi`]). The engine is the version-neutral instance of [`crate::fmi2::instance`] (life cycle,
//! stepping, Model Exchange, FMU states, call-sequence masks); this module adds FMI 3.0's
//! functions, types and names.

pub mod ffi;
pub mod xml;
