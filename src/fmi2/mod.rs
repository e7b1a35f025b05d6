//! The FMI 2.0 layer (Co-Simulation and Model Exchange), generic over the model: the C types
//! ([`abi`]), the call-sequence state machine ([`machine`]), the instance ([`instance`], with
//! [`get_set`], [`me`] and [`fmu_state`]), the model description ([`xml`]) and the exported C
//! ABI ([`ffi`]). It knows a model only through [`crate::fmu::FmuModel`] and its table.

pub mod abi;
pub mod ffi;
pub mod fmu_state;
pub mod get_set;
pub mod instance;
pub mod machine;
pub mod me;
pub mod xml;
