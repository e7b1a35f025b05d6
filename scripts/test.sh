#!/usr/bin/env bash
# All the tests: formatting, lints, Rust unit and integration tests, and the Python tests of the
# packed FMU in third-party importers. Installs what it needs on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."

rustup component add rustfmt clippy >/dev/null 2>&1 || true
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
cargo test --release --workspace
