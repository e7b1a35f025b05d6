#!/usr/bin/env bash
# The main job: build ShiftRobot.fmu and run the paper's scenarios (MODEL.md section 8, Fig. 8,
# 10, 11) through it with fmpy; prints the tables and writes the figures to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/venv.sh
cargo run --release -p fmu-build
python scripts/paper_fmu.py --fmu target/fmu/ShiftRobot.fmu --out "${OUT:-out}"
