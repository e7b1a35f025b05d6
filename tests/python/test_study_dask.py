"""A design study through ShiftRobot.fmu on Dask (scripts/study_dask.py) gives the native
runner's table row for row and the same summary, on a LocalCluster and on an existing
scheduler (--scheduler)."""

import csv
import json
import math
import os
import subprocess
import sys

import pytest

from conftest import ROOT, assert_fmpy_still_logs_after, assert_refused_in_the_tools_words, noisy_plate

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


def dask(study, out, *extra, env=None):
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "study_dask.py"), str(study), "--out", str(out),
                          "--json", "--batch", "10", *extra], capture_output=True, text=True, cwd=ROOT, env=env)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "Completed" in res.stderr, "Dask's progress report"
    return json.loads(res.stdout)


def assert_same_tables(a, b):
    ta, tb = rows(a), rows(b)
    assert ta[0] == tb[0], "the same columns"
    assert len(ta) == len(tb) == 1 + 48
    for ra, rb in zip(ta[1:], tb[1:]):
        assert all(same_cell(x, y) for x, y in zip(ra, rb)), (ra, rb)


def test_the_fmu_on_a_local_dask_cluster_gives_the_native_outcomes_row_for_row_and_leaves_no_fmu_behind(tmp_path):
    study = tmp_path / "small.toml"
    study.write_text(STUDY)
    ref = native(study, tmp_path / "native")
    # each worker unzips the FMU in its own directory, which goes with the worker
    temp = tmp_path / "temp"
    temp.mkdir()
    got = dask(study, tmp_path / "dask", "--workers", "2", env={**os.environ, "TMPDIR": str(temp)})
    left = [p.relative_to(temp) for p in temp.rglob("*") if p.is_file() and p.suffix != ".lock"]
    assert left == [], f"left in the temporary directory: {left}"
    assert_same_tables(tmp_path / "native" / "runs.csv", tmp_path / "dask" / "runs.csv")
    assert got == ref
    assert ref["recommended_lever_angle_deg"] in (71.25, 71.75, 72.25)
    # the runs vary: not every shifter lands the same way
    settle = {r[-2] for r in rows(tmp_path / "native" / "runs.csv")[1:]}
    assert len(settle) > 40


def test_the_fmu_path_runs_on_an_existing_scheduler_and_leaves_its_workers_without_the_fmu(tmp_path):
    from dask.distributed import Client, LocalCluster
    study = tmp_path / "small.toml"
    study.write_text(STUDY)
    ref = native(study, tmp_path / "native")
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        got = dask(study, tmp_path / "dask", "--scheduler", cluster.scheduler_address)
        with Client(cluster) as client:
            plugins = client.run(lambda dask_worker: sorted(dask_worker.plugins))
    assert all("shiftrobot-fmu" not in names for names in plugins.values()), plugins
    assert got == ref
    assert_same_tables(tmp_path / "native" / "runs.csv", tmp_path / "dask" / "runs.csv")


PHI0_NOT_SAMPLED = """
[study]
name = "nd-block"
process = "ND"
samples = 20
seed = 7

[grid]
limit_block_lever_angle_deg = [71.5, 71.75]

[uncertain]
mu = { distribution = "uniform", low = 0.13, high = 0.17 }
detent_ball_radius = { distribution = "normal", std = 5.0e-6 }
"""


def outcome_rows(path):
    t = rows(path)
    col = {n: k for k, n in enumerate(t[0])}
    keys = ["gear", "target_gear", "gear_skip", "limit_hits"]
    return [(tuple(r[col[k]] for k in keys), float(r[col["final_angle_deg"]])) for r in t[1:]]


def test_a_study_that_does_not_sample_phi0_runs_its_process_through_the_fmu_too(tmp_path):
    study = tmp_path / "nd.toml"
    study.write_text(PHI0_NOT_SAMPLED)
    native(study, tmp_path / "native")
    dask(study, tmp_path / "dask", "--workers", "2")
    a, b = outcome_rows(tmp_path / "native" / "runs.csv"), outcome_rows(tmp_path / "dask" / "runs.csv")
    assert len(a) == len(b) == 40
    for (ka, qa), (kb, qb) in zip(a, b):
        assert ka == kb and abs(qa - qb) < 1e-6, ((ka, qa), (kb, qb))
    # ND, as its phi0 says: released at 76.3 deg, every run lands in D
    assert all(k[0] == "3" and k[1] == "3" for k, _ in a), a


def test_a_study_takes_the_command_lines_plate_and_noise_natively_and_through_the_fmu(tmp_path):
    plate = tmp_path / "noisy.csv"
    noisy_plate(plate, 1e-5, 3)
    options = ["--profile", str(plate), "--profile-noise", "1e-5"]
    res = subprocess.run([CLI, "--json", *options, "simulate", "--process", "PR"],
                         capture_output=True, text=True, check=True)
    want = json.loads(res.stdout)["final_angle_deg"]
    study = tmp_path / "pr.toml"
    study.write_text('[study]\nprocess = "PR"\nsamples = 1\nseed = 1\n')
    subprocess.run([CLI, *options, "study", str(study), "--out", str(tmp_path / "native")],
                   capture_output=True, text=True, check=True)
    dask(study, tmp_path / "dask", "--workers", "1", *options)
    for runner in ("native", "dask"):
        (_, angle), = outcome_rows(tmp_path / runner / "runs.csv")
        assert abs(angle - want) < 1e-6, (runner, angle, want)
    # without the noise the unsmoothed plate sticks elsewhere: the option is not ignored
    subprocess.run([CLI, "--profile", str(plate), "study", str(study), "--out", str(tmp_path / "raw")],
                   capture_output=True, text=True, check=True)
    (_, raw), = outcome_rows(tmp_path / "raw" / "runs.csv")
    assert abs(raw - want) > 1e-3, (raw, want)


def test_a_study_takes_a_shifter_file_natively_and_through_the_fmu(tmp_path):
    plate = tmp_path / "noisy.csv"
    noisy_plate(plate, 1e-5, 3)
    shifter = tmp_path / "mine.toml"
    shifter.write_text('profile = "noisy.csv"\nprofile_noise = 1e-5\ndetent_k = 11500.0\nmu = 0.13\n')
    res = subprocess.run([CLI, "--json", "--shifter", str(shifter), "simulate", "--process", "PR"],
                         capture_output=True, text=True, check=True)
    want = json.loads(res.stdout)["final_angle_deg"]
    study = tmp_path / "pr.toml"
    study.write_text('[study]\nprocess = "PR"\nsamples = 1\nseed = 1\n')
    subprocess.run([CLI, "--shifter", str(shifter), "study", str(study), "--out", str(tmp_path / "native")],
                   capture_output=True, text=True, check=True)
    dask(study, tmp_path / "dask", "--workers", "1", "--shifter", str(shifter))
    for runner in ("native", "dask"):
        (_, angle), = outcome_rows(tmp_path / runner / "runs.csv")
        assert abs(angle - want) < 1e-6, (runner, angle, want)
    # the shifter's spring and friction are in force: the default shifter on that plate differs
    res = subprocess.run([CLI, "--json", "--profile", str(plate), "--profile-noise", "1e-5", "simulate",
                          "--process", "PR"], capture_output=True, text=True, check=True)
    assert abs(json.loads(res.stdout)["final_angle_deg"] - want) > 1e-3


def test_a_study_can_fix_the_plate_and_runs_it_natively_and_through_the_fmu_as_with_profile(tmp_path):
    plate = tmp_path / "mine.csv"
    noisy_plate(plate, 2e-6, 3)
    study = tmp_path / "pr.toml"
    study.write_text('[study]\nprocess = "PR"\nsamples = 2\nseed = 1\n[fixed]\ndetent_profile = "mine.csv"\n'
                     'limit_block_enabled = false\n[uncertain]\nmu = { distribution = "uniform", low = 0.13, high = 0.17 }\n')
    flat = tmp_path / "flat.toml"
    flat.write_text('[study]\nprocess = "PR"\nsamples = 2\nseed = 1\n[fixed]\nlimit_block_enabled = false\n'
                    '[uncertain]\nmu = { distribution = "uniform", low = 0.13, high = 0.17 }\n')
    subprocess.run([CLI, "study", str(study), "--out", str(tmp_path / "fixed")], check=True, capture_output=True)
    subprocess.run([CLI, "--profile", str(plate), "study", str(flat), "--out", str(tmp_path / "option")], check=True,
                   capture_output=True)
    dask(study, tmp_path / "dask", "--workers", "1")
    got = [outcome_rows(tmp_path / r / "runs.csv") for r in ("fixed", "option", "dask")]
    assert got[0] == got[1] and len(got[0]) == 2
    # the plate is in force: the shipped plate ends elsewhere
    subprocess.run([CLI, "study", str(flat), "--out", str(tmp_path / "shipped")], check=True, capture_output=True)
    shipped = outcome_rows(tmp_path / "shipped" / "runs.csv")
    assert all(abs(a[1] - b[1]) > 1e-6 for a, b in zip(got[0], shipped))
    for (_, a), (_, b) in zip(got[0], got[2]):
        assert abs(a - b) < 1e-6
    # the plate twice, by the study and the command line, is refused
    res = subprocess.run([CLI, "--profile", str(plate), "study", str(study)], capture_output=True, text=True)
    assert res.returncode != 0 and "give it once" in res.stderr


SHAPES = {
    "grid-over-a-detent-parameter": ('process = "ND"', '[grid]\ndetent_k = [11500.0, 12700.0, 13900.0]\n', []),
    "PR": ('process = "PR"', "", []),
    "RN": ('process = "RN"', "", []),
    "ND": ('process = "ND"', "", []),
    "DS": ('process = "DS"', "", []),
    "changed-tolerances": ('process = "ND"', "", ["--rel-tol", "1e-10", "--abs-tol", "1e-12"]),
    "block-by-joint-angle": ('process = "ND"', "[fixed]\nlimit_block_joint_angle = 3.2903\n", []),
}


@pytest.mark.parametrize("shape", list(SHAPES))
def test_the_fmu_on_dask_gives_the_native_rows_for_every_study_shape(tmp_path, shape):
    process, extra, options = SHAPES[shape]
    study = tmp_path / "shape.toml"
    study.write_text(f'[study]\nname = "{shape}"\n{process}\nsamples = 3\nseed = 11\n\n{extra}\n'
                     '[uncertain]\nmu = { distribution = "uniform", low = 0.13, high = 0.17 }\n')
    subprocess.run([CLI, *options, "study", str(study), "--out", str(tmp_path / "native")],
                   capture_output=True, text=True, check=True)
    dask(study, tmp_path / "dask", "--workers", "1", *options)
    a, b = outcome_rows(tmp_path / "native" / "runs.csv"), outcome_rows(tmp_path / "dask" / "runs.csv")
    assert len(a) == len(b) > 0
    for (ka, qa), (kb, qb) in zip(a, b):
        # a run that leaves the plate (a weak spring skips past S) fails in both, with no angle
        same_angle = abs(qa - qb) < 1e-6 or (math.isnan(qa) and math.isnan(qb))
        assert ka == kb and same_angle, (shape, (ka, qa), (kb, qb))


def test_a_gridded_base_acceleration_reaches_the_fmu_through_dask_as_the_native_runner_runs_it(tmp_path):
    study = tmp_path / "braking.toml"
    study.write_text('[study]\nprocess = "ND"\nsamples = 1\nseed = 1\n\n[grid]\nbase_ax = [-1.0, 1.0]\n')
    subprocess.run([CLI, "study", str(study), "--out", str(tmp_path / "native")], capture_output=True, text=True,
                   check=True)
    dask(study, tmp_path / "dask", "--workers", "1")
    a, b = outcome_rows(tmp_path / "native" / "runs.csv"), outcome_rows(tmp_path / "dask" / "runs.csv")
    assert a == b and a[0][0][0] == "4" and a[1][0][0] == "3", (a, b)


@pytest.mark.parametrize("args, says", [
    (["--workers", "0"], "argument --workers: 0 is not a finite number of at least 1"),
    (["--batch", "-5"], "argument --batch: -5 is not a finite number of at least 1"),
    (["--step", "nan"], "argument --step: nan is not a finite number of at least 1e-09"),
    (["--scheduler", "tcp://127.0.0.1:9", "--workers", "2"], "--workers sizes the LocalCluster"),
    # an FMU that is not there or not an FMU, before fmpy answers it with a traceback
    (["--fmu", "target/fmu/NoSuch.fmu"], "--fmu target/fmu/NoSuch.fmu: no such file (the main job writes "
     "target/fmu/ShiftRobot.fmu"),
    (["--fmu", "target/fmu/ShiftRig.ssp"], "--fmu target/fmu/ShiftRig.ssp: not an FMU (no modelDescription.xml in it)"),
    (["--out", "resources/detent_profile.csv"], "--out resources/detent_profile.csv: it is a file, not a directory"),
    (["--cli", "target/release/no-such-tool"], "--cli target/release/no-such-tool: no such program"),
    (["--cli", "resources/detent_profile.csv"], "--cli resources/detent_profile.csv: not executable"),
])
def test_study_dask_refuses_a_bad_or_inapplicable_option_before_it_plans(tmp_path, args, says):
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "study_dask.py"), str(ROOT / "studies" / "limit_block.toml"),
                          "--out", str(out), *args], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 2 and says in res.stderr, res.stderr
    assert not out.exists(), "nothing planned or written"


@pytest.mark.parametrize("content, says", [
    (None, "cannot read: No such file or directory"),
    ('[study]\nsamples = "many"\n', "study.toml:2: "),
])
def test_study_dask_refuses_a_missing_or_malformed_study_file_in_the_tools_words_not_a_traceback(
        tmp_path, content, says):
    study = tmp_path / "study.toml"
    if content is not None:
        study.write_text(content)
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "study_dask.py"), str(study),
                          "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert_refused_in_the_tools_words(res, says)
    assert not (tmp_path / "out" / "plan.csv").exists()

def test_after_the_fmu_plugins_teardown_an_fmu_on_fmpys_default_callbacks_still_logs_through_fmpy(tmp_path):
    """A worker of an existing cluster lives on after the study unregisters the plugin. The
    plugin's instances log through fmpy's variadic-logger proxy with a logger of their own, freed
    at the teardown; left there, the next FMU message on that worker of an instance on fmpy's
    default callbacks called freed memory. In a process of its own."""
    fmu = ROOT / "target" / "fmu" / "ShiftRobot.fmu"
    setup = f"""
import types
import study_dask
plugin = study_dask.FmuOnWorker(open({str(fmu)!r}, "rb").read())
plugin.setup(types.SimpleNamespace(local_directory={str(tmp_path)!r}))
plugin.instance()
plugin.teardown(None)
del plugin
"""
    assert_fmpy_still_logs_after(setup, fmu, "detent_k", -5.0, "fmi2SetReal: `detent_k`: value -5.0 is outside its range",
                                 tmp_path)


def test_a_worker_on_a_machine_without_the_studys_plate_runs_it_from_the_plate_sent_with_the_fmu(tmp_path):
    """A worker of an existing cluster is often another machine, without the client's files: the
    plate of --profile (or --shifter, or a study's [fixed] detent_profile) travels with the FMU.
    The worker here runs in a mount namespace of its own where the plate's directory is an empty
    tmpfs, as a machine without that directory would see it."""
    import shutil
    import time
    from dask.distributed import Client, LocalCluster
    if shutil.which("unshare") is None or os.geteuid() != 0:
        pytest.skip("a worker that cannot see the plate needs unshare and root (as the test command runs)")
    mine = tmp_path / "mine"
    mine.mkdir()
    noisy_plate(mine / "plate.csv", 5e-6, 11)
    study = tmp_path / "nd.toml"
    study.write_text(PHI0_NOT_SAMPLED)
    options = ["--profile", str(mine / "plate.csv"), "--profile-noise", "5e-6"]
    subprocess.run([CLI, *options, "study", str(study), "--out", str(tmp_path / "native")],
                   capture_output=True, text=True, check=True)
    with LocalCluster(n_workers=0, processes=True, dashboard_address=None) as cluster:
        hidden = f"mount -t tmpfs tmpfs {mine} && exec {sys.executable} -m distributed.cli.dask_worker " \
                 f"{cluster.scheduler_address} --nworkers 1 --nthreads 1 --no-dashboard"
        worker = subprocess.Popen(["unshare", "--mount", "--propagation", "private", "sh", "-c", hidden],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            with Client(cluster) as client:
                client.wait_for_workers(1, timeout=60)
                seen = client.run(lambda: os.path.exists(str(mine / "plate.csv")))
            assert list(seen.values()) == [False], "the worker must not see the plate"
            dask(study, tmp_path / "dask", "--scheduler", cluster.scheduler_address, *options)
        finally:
            worker.terminate()
            worker.wait(timeout=30)
    native_rows, dask_rows = rows(tmp_path / "native" / "runs.csv"), rows(tmp_path / "dask" / "runs.csv")
    assert len(dask_rows) == len(native_rows) == 1 + 40
    errors = dask_rows[0].index("error")
    assert all(r[errors] == "" for r in dask_rows[1:]), dask_rows[1][errors]
    for a, b in zip(native_rows, dask_rows):
        assert all(same_cell(x, y) for x, y in zip(a, b)), (a, b)
