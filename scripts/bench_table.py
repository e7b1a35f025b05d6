"""The performance table of docs/validation.md from one `cargo bench` run: each benchmark's median
(criterion's estimate in target/criterion), as a ratio to the integration alone (one ND passive
process at rel_tol 1e-8, `nd_process_rel_tol_1e-8`; for a study, its time per run), and in runs
per second where a benchmark runs a study, and the paired ratio of the shipped study to its grid
without tolerances (target/criterion/paired, written by the bench). Prints the Markdown table; run
it after `cargo bench --bench model`.

Usage: python scripts/bench_table.py [--criterion target/criterion]
"""

import argparse
import json
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent

# (criterion id, what it measures, study runs per iteration or None, per-item divisor)
ROWS = [
    ("rhs_evaluation", "one right-hand-side evaluation", None, 1),
    ("nd_process_rel_tol_1e-8", "one ND passive process, `rel_tol = 1e-8` (the integration alone)", None, 1),
    ("paper_table_8_runs", "the eight runs of the paper table", None, 1),
    ("do_step_1ms_x300_nd_moving", "`fmi2DoStep` at 1 ms, mean over the first 300 ms of ND (the lever moving, events)", None, 300),
    ("rig_sequence_prnds_1ms_native", "the rig's whole P→R→N→D→S sequence natively, 1 ms steps (8.98 s simulated)", None, 1),
    ("rig_controller_do_step", "one RigController `fmi2DoStep`", None, 1),
    ("detent_setup_offset_sweep", "detent set-up from the 801-point plate (offset-curve sweep, the nodes near the extrema, gears)", None, 1),
    ("radius_table_offset_sweep_every_node", "its radius table with every node computed", None, 1),
    ("detent_setup_measured_plate_5um", "the same with a measured plate's smoothing spline (σ = 5 µm)", None, 1),
    ("slow/radius_table_direct_minimum", "the direct minimum over contacts the sweep replaced (table only)", None, 1),
    ("detent_setup_new_ball_offset_rule", "detent set-up for a new ball from the grid ball's table by the offset rule (nodes computed when read, gears; the plate's dimensions found once, as a study and the FMU do)", None, 1),
    ("detent_setup_new_ball_offset_rule_previous_memory", "the same in the memory of the table before, its computed nodes cleared (as a study's runs on one thread)", None, 1),
    ("radius_table_new_ball_offset_rule_every_node", "the same table with every node computed", None, 1),
    ("study_100_nd_runs_shared_table_1_thread", "100 study runs of ND, plate and ball shared, 1 thread", 100, 1),
    ("study_100_nd_runs_shared_table_2_thread", "the same on 2 threads", 100, 1),
    ("study_100_nd_runs_new_ball_each_run_1_thread", "100 study runs of ND, a new ball (offset rule) in every run, 1 thread", 100, 1),
    ("study_100_nd_runs_new_ball_each_run_2_thread", "the same on 2 threads", 100, 1),
    ("runs_per_second/shipped_study_1_thread", "the shipped study (studies/limit_block.toml, 6000 runs, each its own ball), 1 thread", 6000, 1),
    ("runs_per_second/shipped_study_2_thread", "the same on 2 threads", 6000, 1),
    ("runs_per_second/shipped_grid_without_tolerances_1_thread", "its grid without the tolerances (6000 nominal runs), 1 thread", 6000, 1),
    ("runs_per_second/shipped_grid_without_tolerances_2_thread", "the same on 2 threads", 6000, 1),
    ("fmu_nd_run_50ms_steps", "one study run through the FMI instance layer (reset, parameters, 50 ms steps)", 1, 1),
    ("fmu_nd_run_50ms_steps_new_ball_each_run", "the same with a new ball in every run, as the Dask path runs the shipped study", 1, 1),
]


def median_ns(base: pathlib.Path, ident: str) -> float:
    path = base / ident / "new" / "estimates.json"
    try:
        return json.loads(path.read_text())["median"]["point_estimate"]
    except FileNotFoundError:
        raise SystemExit(f"{path}: missing; run `cargo bench --bench model` first")


def time(ns: float) -> str:
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def ratio(x: float) -> str:
    return f"{x:.3g}" if x < 1000 else f"{x:,.0f}".replace(",", " ")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--criterion", type=pathlib.Path, default=ROOT / "target" / "criterion")
    args = ap.parse_args()
    integration = median_ns(args.criterion, "nd_process_rel_tol_1e-8")
    print("| benchmark | median | runs/s | to the integration alone (a study: per run) |")
    print("|---|---|---|---|")
    for ident, what, runs, per in ROWS:
        ns = median_ns(args.criterion, ident) / per
        rate = f"{runs / (ns * 1e-9):,.0f}".replace(",", " ") if runs else ""
        print(f"| {what} | {time(ns)} | {rate} | {ratio(ns / (runs or 1) / integration)} |")
    paired = args.criterion / "paired" / "shipped_study_over_grid.json"
    if paired.exists():
        p = json.loads(paired.read_text())
        print()
        print(
            f"The shipped study against its grid without tolerances, one after the other in "
            f"alternating order on 1 thread (`paired/shipped_study_then_its_grid_1_thread`): "
            f"{p['median']:.3g} times the per-run time by the median of {p['pairs']} pairs "
            f"({p['min']:.3g} to {p['max']:.3g})."
        )


if __name__ == "__main__":
    main()
