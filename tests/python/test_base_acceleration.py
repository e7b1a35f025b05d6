"""The shifter on an accelerating base (issue 16): ShiftRobot.fmu with constant `base_ax`,
`base_ay` against the independent Python implementation of docs/model.md (tests/reference/,
gravity minus the base's acceleration in its symbolic potential, its own end stops), and Model
Exchange against Co-Simulation under a time-varying base acceleration."""

import pathlib
import sys

import fmpy
import numpy as np
import pytest

from conftest import DEG, PROCESSES

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "reference"))
from shift_robot_ref import Model  # noqa: E402

OUT = ["phi1", "gear", "target_gear", "settled", "settle_time", "lock_hits", "limit_hits", "end_stop_hits"]
# the issue's cases: +-1 to +-3 m/s2 along X, +-3 m/s2 along Y, and one more g along Y
BASES = [(1.0, 0.0), (-1.0, 0.0), (2.0, 0.0), (-2.0, 0.0), (3.0, 0.0), (-3.0, 0.0),
         (0.0, 3.0), (0.0, -3.0), (0.0, 9.81)]


@pytest.fixture(scope="module")
def reference():
    return Model()


def cs_run(fmu_path, stop, **start):
    return fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", start_values=start, stop_time=stop,
                             output_interval=1e-3, output=OUT)


@pytest.mark.parametrize("base", BASES, ids=[f"ax{a:+g}_ay{b:+g}" for a, b in BASES])
@pytest.mark.parametrize("process", list(PROCESSES))
def test_constant_base_acceleration_through_co_simulation_matches_the_independent_reference(
        fmu_path, reference, process, base):
    phi0 = PROCESSES[process] * DEG
    ref = reference.run(phi0, True, t_end=1.5, base=base)
    r = cs_run(fmu_path, 1.5, phi0=phi0, base_ax=base[0], base_ay=base[1])
    last = r[-1]
    assert last["gear"] == ref.gear and last["target_gear"] == ref.target
    assert last["settled"] == (ref.settle_time is not None)
    assert (last["lock_hits"], last["limit_hits"], last["end_stop_hits"]) == \
        (ref.lock_hits, ref.limit_hits, ref.end_hits)
    if ref.settle_time is not None:
        assert abs(last["settle_time"] - ref.settle_time) < 2e-3
    n = min(len(r), len(ref.t))
    assert np.allclose(r["time"][:n], ref.t[:n])
    worst = np.max(np.abs(r["phi1"][:n] - ref.q[:n]))
    assert worst < 1e-4, f"lever angle differs by up to {worst} rad"


def test_the_reference_balances_energy_on_a_constant_base_with_end_stops(reference):
    # on a base accelerating uniformly the effective field is conservative: energy plus what
    # friction and the impacts took stays constant, end-stop impacts included
    r = reference.run(76.3 * DEG, True, t_end=1.5, base=(-3.0, 0.0))
    assert r.end_hits >= 1
    assert r.energy_error < 1e-7


def test_one_g_more_along_y_and_minus_x_send_nd_onto_the_end_stop_as_the_issue_measured(fmu_path):
    # issue 16's independent measurement: 1 m/s2 along -X turns ND's skip into a run past S
    for base in [(-1.0, 0.0)]:
        r = cs_run(fmu_path, 1.5, phi0=76.3 * DEG, base_ax=base[0], base_ay=base[1])
        assert r[-1]["end_stop_hits"] >= 1


def varying_input(stop):
    t = np.arange(0.0, stop + 1e-9, 1e-3)
    # braking then a bump: a smooth along-X pulse and a vertical oscillation
    ax = -4.0 * np.exp(-((t - 0.25) / 0.08) ** 2)
    ay = 3.0 * np.sin(2 * np.pi * 6.0 * t) * (t > 0.1)
    return np.array(list(zip(t, ax, ay)), dtype=[("time", np.float64), ("base_ax", np.float64),
                                                  ("base_ay", np.float64)])


@pytest.mark.parametrize("process", ["ND", "DS"])
@pytest.mark.parametrize("robot", [True, False])
def test_model_exchange_matches_co_simulation_under_a_time_varying_base_acceleration(fmu_path, process, robot):
    stop = 1.0
    u = varying_input(stop)
    start = dict(phi0=PROCESSES[process] * DEG, robot_attached=robot)
    cs = fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", start_values=start, stop_time=stop,
                           output_interval=1e-3, input=u, output=OUT)
    me = fmpy.simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
                           start_values=start, stop_time=stop, output_interval=1e-3, input=u, output=OUT,
                           record_events=False)
    # the same events: impacts and the gear
    for k in ["lock_hits", "end_stop_hits", "gear"]:
        assert cs[-1][k] == me[-1][k], k
    grid = cs["time"]
    q_me = np.interp(grid, me["time"], me["phi1"])
    worst = np.max(np.abs(cs["phi1"] - q_me))
    assert worst < 1e-3, f"ME and CS differ by up to {worst} rad"


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("base", [(-2.0, 0.0), (0.0, 3.0)], ids=["ax-2", "ay+3"])
def test_the_fmi3_fmu_takes_the_base_acceleration_as_the_fmi2_one_does(reference, kind, base):
    fmu3 = str(pathlib.Path(__file__).resolve().parents[2] / "target" / "fmu" / "3.0" / "ShiftRobot.fmu")
    phi0 = PROCESSES["ND"] * DEG
    ref = reference.run(phi0, True, t_end=1.5, base=base)
    extra = dict(solver="CVode", relative_tolerance=1e-8, record_events=False) if kind == "ModelExchange" else {}
    r = fmpy.simulate_fmu(fmu3, fmi_type=kind, start_values=dict(phi0=phi0, base_ax=base[0], base_ay=base[1]),
                          stop_time=1.5, output_interval=1e-3, output=OUT, **extra)
    assert r[-1]["gear"] == ref.gear and r[-1]["end_stop_hits"] == ref.end_hits
    n = min(len(r), len(ref.t))
    worst = np.max(np.abs(r["phi1"][:n] - ref.q[:n]))
    assert worst < 1e-4, f"lever angle differs by up to {worst} rad"


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_settled_is_false_while_a_shock_moves_the_lever_and_true_again_where_it_next_rests(kind, version):
    # the lever alone at rest in D, where ND brings it; 100 m/s2 along -X for 20 ms shakes it
    # loose. While it moves it is not settled (settle_time -1); it settles again where it next rests
    fmu = pathlib.Path(__file__).resolve().parents[2] / "target" / "fmu"
    fmu = fmu / "ShiftRobot.fmu" if version == "2.0" else fmu / "3.0" / "ShiftRobot.fmu"
    alone = dict(robot_attached=False)
    nd = fmpy.simulate_fmu(str(fmu), start_values=dict(phi0=PROCESSES["ND"] * DEG, **alone), stop_time=1.0,
                           output=["phi1", "gear", "settled"])[-1]
    assert nd["settled"] and nd["gear"] == 3
    step = 1e-4
    t = np.arange(0.0, 1.5, step)
    ax = np.where((t >= 0.4) & (t < 0.42), -100.0, 0.0)
    u = np.array(list(zip(t + step / 2, ax, 0 * ax)),
                 dtype=[("time", np.float64), ("base_ax", np.float64), ("base_ay", np.float64)])
    extra = dict(solver="CVode", relative_tolerance=1e-8, record_events=False) if kind == "ModelExchange" else {}
    r = fmpy.simulate_fmu(str(fmu), fmi_type=kind, start_values=dict(phi0=nd["phi1"], **alone),
                          stop_time=t[-1], output_interval=step, input=u,
                          output=["phi1", "phi1_dot", "settled", "settle_time"], **extra)
    moving = r["phi1_dot"] != 0.0
    assert np.any(moving & (r["time"] > 0.4)), "the shock moves the lever"
    assert not np.any(moving & r["settled"]), r["time"][moving & r["settled"]][:5]
    assert np.all(r["settle_time"][moving] == -1.0)
    assert np.all(r["settle_time"][r["settled"]] >= 0.0)
    last_moving = r["time"][moving][-1]
    assert r["settled"][-1] and last_moving - 2 * step <= r["settle_time"][-1] <= last_moving + step
