#!/usr/bin/env bash
# The main job: build ShiftRobot.fmu, RigController.fmu and the rig's ShiftRig.ssp; run the rig's
# whole P-R-N-D-S test sequence through the SSP in libcosim (with the limit block of the SSP's
# parameter set, then without it: the ND gear-skip), printing the test report and writing the
# rig's figures, and with the characteristic (ShiftCharacteristic.ssp) the HTML test report
# judged against the shipped spec (out/rig/report.html); then the paper's scenarios (docs/model.md section 8, Fig. 8, 10, 11) through
# ShiftRobot.fmu in fmpy; then the limit-block design study under part tolerances
# (studies/limit_block.toml) natively on every core; then the shifter in a vehicle: the lever in D
# on a car from another exporter (PythonFMU) through ShiftInVehicle.ssp in libcosim, the shock
# test in every gear, and the jump-out study (studies/jump_out.toml). Figures go to out/ (or $OUT).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/venv.sh
source scripts/cross.sh
OUT="${OUT:-out}"
pythonfmu build -f scripts/vehicle/car.py -d target/vehicle >/dev/null
cargo run --release -p fmu-build -- --vehicle target/vehicle/Car.fmu
bash scripts/build_cli.sh
python scripts/shiftrig.py --ssp target/fmu/ShiftRig.ssp --tool libcosim --out "$OUT/rig" \
    --report "$OUT/rig" --spec specs/default_shifter.toml
python scripts/shiftrig.py --ssp target/fmu/ShiftRig.ssp --tool libcosim --no-limit-block --out "$OUT/rig-no-limit-block"
python scripts/paper_fmu.py --fmu target/fmu/ShiftRobot.fmu --out "$OUT"
target/release/shift-robot study studies/limit_block.toml --out "$OUT/study" --plot "$OUT/study"
target/release/shift-robot shock
target/release/shift-robot study studies/jump_out.toml --out "$OUT/jump-out"
python scripts/shiftinvehicle.py --ssp target/fmu/ShiftInVehicle.ssp --csv "$OUT/vehicle.csv"
