#!/usr/bin/env bash
# The main job: the paper's scenarios (MODEL.md section 8) and figures.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out}
mkdir -p "$out"
cargo build --release
./target/release/shift-robot paper --plot "$out"
./target/release/shift-robot sweep-limit --from 71 --to 72.5 --step 0.25 --plot "$out"
