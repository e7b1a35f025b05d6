#!/usr/bin/env bash
# Builds the command-line tool, target/release/shift-robot, statically linked (glibc, libm and
# libgcc's unwinder linked in: `-C target-feature=+crt-static`). It then maps no shared library
# at start, which here is 0.4 ms of the 2 ms an ND shift takes as a whole process
# (docs/validation.md, performance). `cargo build --release` builds the same tool dynamically
# linked, with the same results; only this build is static, because rustc drops cdylib outputs
# (the FMUs' binaries) from a crt-static build, so the flag cannot go in RUSTFLAGS or
# .cargo/config.toml. The main job and the tests' Python half use this build. It is also
# linked at a fixed address (`-C relocation-model=static`, not position-independent): a PIE
# relocates itself at start, writing about 20 pages of its data that a fixed-address tool
# maps as they are (0.04 ms here).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo rustc --release --bin shift-robot -- -C target-feature=+crt-static -C relocation-model=static
