"""The whole native ND process against the independent scipy reference, in one measurement
(issue 18): `target/release/shift-robot simulate --phi0 76.3` as a process, from spawn to exit,
best of 10 (the tool as scripts/build_cli.sh builds it for the main job: statically linked),
against the reference's ND (tests/reference/shift_robot_ref.py: DOP853 at rtol 1e-10 with its
events, to the same 2 s) measured both ways, best of 3: as a process too, from spawn to
exit (Python, its imports, the symbolic set-up and the run: what a user of it waits for), and
its run alone inside Python (the symbolic set-up excluded). Prints the times and the ratios. A
measurement, not a test: run it on a quiet machine.

Usage: python scripts/bench_process.py [--runs 10]
"""

import argparse
import math
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "reference"))


def best(f, n):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=10, help="native runs (best of)")
    args = ap.parse_args()
    from shift_robot_ref import Model

    cli = [str(ROOT / "target" / "release" / "shift-robot"), "simulate", "--phi0", "76.3"]
    headers = subprocess.run(["readelf", "-lW", cli[0]], check=True, capture_output=True, text=True).stdout
    linked = "dynamically" if "INTERP" in headers else "statically"
    native = best(lambda: subprocess.run(cli, check=True, stdout=subprocess.DEVNULL), args.runs)
    spawn = best(lambda: subprocess.run(["true"], check=True), args.runs)
    script = (
        "import math, sys; sys.path.insert(0, sys.argv[1]); from shift_robot_ref import Model; "
        "Model().run(76.3 * math.pi / 180, True, t_end=2.0)"
    )
    ref_cli = [sys.executable, "-c", script, str(ROOT / "tests" / "reference")]
    reference_process = best(lambda: subprocess.run(ref_cli, check=True), 3)
    model = Model()
    reference = best(lambda: model.run(76.3 * math.pi / 180, True, t_end=2.0), 3)
    print(f"native ND process (spawn to exit):    {native * 1e3:.2f} ms, of which spawning `true` takes {spawn * 1e3:.2f} ms")
    print(f"  (the tool is {linked} linked; scripts/build_cli.sh, as the main job, links it statically)")
    print(f"scipy reference ND process (spawn to exit): {reference_process * 1e3:.0f} ms")
    print(f"scipy reference ND run alone:          {reference * 1e3:.0f} ms")
    print(f"process against process: {reference_process / native:.0f}x")
    print(f"process against the reference's run alone: {reference / native:.0f}x ({reference / (native - spawn):.0f}x without the spawn)")

if __name__ == "__main__":
    main()
