//! The binary of an FMU: fmu-build builds this cdylib once per model of its registry, with
//! `FMU_MODEL` naming the model, and copies it to `binaries/<platform>/<modelIdentifier>.so` of
//! the FMI 2.0 FMU and `binaries/<platform tuple>/` of the FMI 3.0 one: the library exports both
//! versions' functions.

include!(concat!(env!("OUT_DIR"), "/export.rs"));
