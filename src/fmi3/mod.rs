//! The FMI 3.0 C shell (Co-Simulation with early return and Event Mode, Model Exchange), generic
//! over the model: the C types ([`abi`]), the exported functions ([`ffi`], the getters and
//! setters in [`get_set`]) over the version-neutral engine ([`crate::fmu`]) and the shared C-ABI
//! scaffold (`crate::fmu::cabi`), the export macro ([`export`]) and the model description
//! ([`xml`]). It knows a model only through [`crate::fmu::FmuModel`] and its table, and does not
//! know the FMI 2.0 shell.

pub mod abi;
pub mod export;
pub mod ffi;
pub mod get_set;
pub mod xml;

pub use ffi::new_instance;

/// Every exported function's generic shim and the C types, for the export macro.
#[doc(hidden)]
pub mod exported {
    pub use super::ffi::*;
    pub use super::get_set::*;
}
