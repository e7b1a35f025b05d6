//! Only tests: see `tests/load.rs` (ShiftRobot.fmu in the `fmi` importer crate).
