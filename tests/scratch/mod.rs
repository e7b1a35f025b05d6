//! Scratch directories for the tests that write files: one per test, under cargo's
//! `CARGO_TARGET_TMPDIR` (`target/tmp`), emptied when the test starts. However often the tests
//! run, each leaves at most one directory, where a failed test's files can be read, and nothing
//! in the system's temporary directory (a wine prefix alone is 700 MB).
#![allow(dead_code)]

use std::path::PathBuf;

/// The empty directory `target/tmp/<test crate>/<name>`: a name the crate's tests do not share.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(env!("CARGO_CRATE_NAME"))
        .join(name);
    // what an earlier run of this test left
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir
}
