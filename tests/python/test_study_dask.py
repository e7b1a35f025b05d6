"""A design study through ShiftRobot.fmu on Dask (scripts/study_dask.py) gives the native
runner's table row for row and the same summary, on a LocalCluster and on an existing
scheduler (--scheduler)."""

import csv
import json
import subprocess
import sys

from conftest import ROOT

STUDY = """
[study]
name = "small"
process = "ND"
samples = 16
seed = 5

[grid]
limit_block_lever_angle_deg = [71.25, 71.75, 72.25]

[uncertain]
detent_k = { distribution = "normal", std = 381.0 }
mu = { distribution = "uniform", low = 0.13, high = 0.17 }
restitution = { distribution = "truncated_normal", std = 0.05, low = 0.4, high = 0.7 }
detent_ball_radius = { distribution = "normal", std = 5.0e-6 }
detent_offset = { distribution = "normal", std = 1.745e-3 }
phi0 = { distribution = "normal", std = 5.236e-3 }
"""
CLI = str(ROOT / "target" / "release" / "shift-robot")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def same_cell(a, b):
    if a == b:
        return True
    try:
        return float(a) == float(b)
    except ValueError:
        return False


def native(study, out):
    res = subprocess.run([CLI, "--json", "study", str(study), "--out", str(out)],
                         capture_output=True, text=True, check=True)
    return json.loads(res.stdout)


def dask(study, out, *extra):
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "study_dask.py"), str(study), "--out", str(out),
                          "--json", "--batch", "10", *extra], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "Completed" in res.stderr, "Dask's progress report"
    return json.loads(res.stdout)


def assert_same_tables(a, b):
    ta, tb = rows(a), rows(b)
    assert ta[0] == tb[0], "the same columns"
    assert len(ta) == len(tb) == 1 + 48
    for ra, rb in zip(ta[1:], tb[1:]):
        assert all(same_cell(x, y) for x, y in zip(ra, rb)), (ra, rb)


def test_the_fmu_on_a_local_dask_cluster_gives_the_native_outcomes_row_for_row(tmp_path):
    study = tmp_path / "small.toml"
    study.write_text(STUDY)
    ref = native(study, tmp_path / "native")
    got = dask(study, tmp_path / "dask", "--workers", "2")
    assert_same_tables(tmp_path / "native" / "runs.csv", tmp_path / "dask" / "runs.csv")
    assert got == ref
    assert ref["recommended_lever_angle_deg"] in (71.25, 71.75, 72.25)
    # the runs vary: not every shifter lands the same way
    settle = {r[-2] for r in rows(tmp_path / "native" / "runs.csv")[1:]}
    assert len(settle) > 40


def test_the_fmu_path_runs_on_an_existing_scheduler(tmp_path):
    from dask.distributed import LocalCluster
    study = tmp_path / "small.toml"
    study.write_text(STUDY)
    ref = native(study, tmp_path / "native")
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        got = dask(study, tmp_path / "dask", "--scheduler", cluster.scheduler_address)
    assert got == ref
    assert_same_tables(tmp_path / "native" / "runs.csv", tmp_path / "dask" / "runs.csv")
