"""The shifter in a vehicle through its SSP in libcosim: target/fmu/ShiftInVehicle.ssp holds
ShiftRobot.fmu (component `robot`, the lever alone at rest in D's notch) and a vehicle FMU
from another exporter (component `vehicle`; the shipped one is scripts/vehicle/car.py built by
PythonFMU: a car that crosses a bump and brakes hard) whose outputs feed the robot's
`base_ax` and `base_ay`. Runs the SSP as shipped to its stop time and prints whether the lever
held its gear, its largest excursion from the notch and the end-stop impacts.

Usage: python scripts/shiftinvehicle.py [--ssp target/fmu/ShiftInVehicle.ssp] [--step 0.001]
                                        [--stop 5.0] [--csv FILE]

Your own vehicle model in its place (an FMI 2.0 Co-Simulation FMU with two Real outputs, the
acceleration at the shifter's mount along the lever plane's X and Y in m/s²):
    cargo run --release -p fmu-build -- --vehicle my_car.fmu --vehicle-ax a_long --vehicle-ay a_vert
    python scripts/shiftinvehicle.py
"""

import argparse
import math
import pathlib
import sys

import checks
import shiftrig

ROOT = pathlib.Path(__file__).resolve().parent.parent
NS = 1_000_000_000
GEARS = ["P", "R", "N", "D", "S"]


def run(ssp, step=1e-3, stop=5.0):
    """Run the SSP in libcosim: one row (t, phi1, gear, base_ax, base_ay, end_stop_hits) per step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * NS)))
    robot = ex.slave_index_from_instance_name("robot")
    var = {v.name.decode(): v.reference for v in ex.slave_variables(robot)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rows = []
    for k in range(int(round(stop / step))):
        assert ex.step(), f"libcosim step failed at t = {k * step:.3f} s"
        q, ax, ay = obs.last_real_values(robot, [var["phi1"], var["base_ax"], var["base_ay"]])
        gear, hits = obs.last_integer_values(robot, [var["gear"], var["end_stop_hits"]])
        rows.append(((k + 1) * step, q, gear, ax, ay, hits))
    return rows


def stop_time(text):
    """argparse type of --stop: seconds, finite and > 0."""
    stop = float(text)
    if not (math.isfinite(stop) and stop > 0):
        raise argparse.ArgumentTypeError(f"{text} s is not a stop time (a finite time > 0)")
    return stop


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ssp", default=str(ROOT / "target" / "fmu" / "ShiftInVehicle.ssp"))
    ap.add_argument("--step", type=shiftrig.communication_step, default=1e-3, help="communication step (s)")
    ap.add_argument("--stop", type=stop_time, default=5.0, help="stop time (s)")
    ap.add_argument("--csv", help="write the time series to this file")
    args = ap.parse_args()
    checks.refuse_unusable(ap, args, ssp=("SSP", "target/fmu/ShiftInVehicle.ssp"), csv="file")
    steps = args.stop / args.step
    if steps < 1:
        ap.error(f"--stop {args.stop:g} s is shorter than one --step ({args.step:g} s)")
    # every step is a row held until the run ends, as the command line's series
    if steps > shiftrig.MAX_STEPS:
        ap.error(f"--stop {args.stop:g} s at --step {args.step:g} s is {steps:.3e} steps, more than "
                 f"{shiftrig.MAX_STEPS:.0e}: a larger --step or a shorter --stop")
    # a value of the SSP's parameter set an FMU refuses, in the FMU's words before the run:
    # libcosim would abort the process on it
    refused = shiftrig.refusal(args.ssp, [])
    if refused:
        ap.error(f"{args.ssp}: {refused}")
    rows = run(args.ssp, args.step, args.stop)
    start = rows[0][2]
    # the robot starts at rest in its gear's notch of the SSP's shifter (fmu-build --ssp-shifter
    # may have written another plate than the shipped one): its start angle, phi0
    notch = shiftrig.robot_parameters(args.ssp)["phi0"]
    left = [r for r in rows if r[2] != start]
    excursion = max(abs(r[1] - notch) for r in rows)
    print(f"The shifter in a vehicle through {args.ssp} in libcosim, {args.stop:g} s, step {args.step * 1e3:g} ms")
    print(f"largest base acceleration: |ax| {max(abs(r[3]) for r in rows):.2f} m/s2, "
          f"|ay| {max(abs(r[4]) for r in rows):.2f} m/s2")
    verdict = "held its gear" if not left else f"jumped out of its gear at t = {left[0][0]:.3f} s"
    print(f"the lever in {GEARS[start]} {verdict}: largest excursion from the notch "
          f"{excursion * 57.29577951308232:.3f} deg, end-stop impacts {rows[-1][5]}, "
          f"final gear {GEARS[rows[-1][2]]}")
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("time_s,phi1_rad,gear,base_ax_mps2,base_ay_mps2,end_stop_hits\n")
            for r in rows:
                f.write(",".join(f"{v:.9g}" for v in r) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
