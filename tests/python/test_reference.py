"""The FMU (Co-Simulation and Model Exchange) against the independent Python implementation of
docs/model.md in tests/reference/: the eight runs of the paper's table and the limit-block sweep.
Tolerances are the ones of the issue: final angles within 0.01 deg, settle times within 2 ms,
the same outcomes, and the lever angle within 1e-4 rad along the trajectory."""

import pathlib
import sys

import fmpy
import numpy as np
import pytest

from conftest import DEG, GEARS, PROCESSES, joint_angle_for_lever

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "reference"))
from shift_robot_ref import Model  # noqa: E402

OUT = ["phi1", "gear", "target_gear", "settled", "gear_skip", "settle_time", "limit_hits", "lock_hits"]


@pytest.fixture(scope="module")
def reference():
    return Model()


def fmu_run(fmu_path, kind, stop, **start):
    extra = dict(solver="CVode", relative_tolerance=1e-8, record_events=False) if kind == "ModelExchange" else {}
    return fmpy.simulate_fmu(fmu_path, fmi_type=kind, start_values=start, stop_time=stop, output_interval=1e-3,
                             output=OUT, **extra)


def compare(ref, r):
    last = r[-1]
    assert last["settled"] == (ref.settle_time is not None)
    assert last["gear"] == ref.gear and last["target_gear"] == ref.target
    assert bool(last["gear_skip"]) == ref.gear_skip
    assert last["limit_hits"] == ref.limit_hits and last["lock_hits"] == ref.lock_hits
    assert abs(last["phi1"] - ref.final_angle) / DEG < 0.01
    assert abs(last["settle_time"] - ref.settle_time) < 2e-3
    n = min(len(r), len(ref.t))
    assert np.allclose(r["time"][:n], ref.t[:n])
    worst = np.max(np.abs(r["phi1"][:n] - ref.q[:n]))
    assert worst < 1e-4, f"lever angle differs by up to {worst} rad"
    return worst


def test_reference_itself_conserves_energy_plus_dissipation(reference):
    for phi0 in PROCESSES.values():
        assert reference.run(phi0 * DEG).energy_error < 1e-7


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("process", list(PROCESSES))
@pytest.mark.parametrize("robot", [True, False])
def test_fmu_agrees_with_the_independent_reference_on_the_paper_table(fmu_path, reference, kind, process, robot):
    phi0 = PROCESSES[process] * DEG
    ref = reference.run(phi0, robot, t_end=1.5)
    compare(ref, fmu_run(fmu_path, kind, 1.5, phi0=phi0, robot_attached=robot))


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("lever_deg", [71.0, 71.5, 72.0, 72.5])
def test_fmu_agrees_with_the_independent_reference_on_the_limit_block_sweep(fmu_path, reference, kind, lever_deg):
    phi0 = 76.3 * DEG
    theta = joint_angle_for_lever(lever_deg * DEG, phi0)
    ref = reference.run(phi0, True, limit_joint_angle=theta, t_end=1.0)
    assert GEARS[ref.gear] == "D"
    compare(ref, fmu_run(fmu_path, kind, 1.0, phi0=phi0, limit_block_enabled=True, limit_block_joint_angle=theta))
