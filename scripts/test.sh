#!/usr/bin/env bash
# All the tests: formatting, lints, docs, Rust unit and integration tests (including the C ABI
# driven through the built cdylib), and the packed FMU in fmpy, libcosim, fmutool and pythonfmu.
# Installs what it needs on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
rustup component add rustfmt clippy >/dev/null 2>&1 || true
source scripts/venv.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
cargo test --release --workspace
cargo run --release -p fmu-build
python -m pytest
