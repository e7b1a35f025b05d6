//! The FMI 2.0 C shell (Co-Simulation and Model Exchange), generic over the model: the C types
//! ([`abi`]), the exported functions ([`ffi`]) over the version-neutral engine
//! ([`crate::fmu`]) and the shared C-ABI scaffold (`crate::fmu::cabi`), the export macro
//! ([`export`]) and the model description ([`xml`]). It knows a model only through
//! [`crate::fmu::FmuModel`] and its table, and does not know the FMI 3.0 shell.

pub mod abi;
pub mod export;
pub mod ffi;
pub mod xml;

pub use ffi::new_instance;
