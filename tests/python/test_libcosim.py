"""ShiftRobot.fmu in the Open Simulation Platform's libcosim (libcosimpy): stepping at 1 ms and
5 ms, and a co-simulation with a controller FMU built by pythonfmu."""

import math

import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import ABS_TOL, DEG, GEARS, PAPER, PROCESSES, REL_TOL, joint_angle_for_lever

NS = 1_000_000_000
log_output_level(CosimLogLevel.WARNING)


def names(ex, index):
    return {v.name.decode(): v.reference for v in ex.slave_variables(index)}


def run_robot(fmu_path, step_s, t_end, reals=(), booleans=()):
    ex = CosimExecution.from_step_size(step_size=int(round(step_s * NS)))
    r = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="robot"))
    v = names(ex, r)
    for name, val in reals:
        ex.real_initial_value(r, v[name], val)
    for name, val in booleans:
        ex.boolean_initial_value(r, v[name], val)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(round(t_end * NS)))
    phi1, settle = obs.last_real_values(r, [v["phi1"], v["settle_time"]])
    gear, hits = obs.last_integer_values(r, [v["gear"], v["limit_hits"]])
    settled, skip = obs.last_boolean_values(r, [v["settled"], v["gear_skip"]])
    return dict(phi1=phi1, settle_time=settle, gear=GEARS[gear], limit_hits=hits, settled=settled, skip=skip)


@pytest.mark.parametrize("process", list(PROCESSES))
@pytest.mark.parametrize("robot", [True, False])
def test_libcosim_steps_of_1_ms_and_5_ms_give_the_same_outcome(fmu_path, native_table, process, robot):
    start = [("phi0", PROCESSES[process] * DEG), ("rel_tol", REL_TOL), ("abs_tol", ABS_TOL)]
    a = run_robot(fmu_path, 1e-3, 1.5, start, [("robot_attached", robot)])
    b = run_robot(fmu_path, 5e-3, 1.5, start, [("robot_attached", robot)])
    ref = native_table[(process, robot)]
    for r in (a, b):
        assert r["settled"] and r["gear"] == PAPER[(process, robot)] == ref["final_gear"]
        assert r["skip"] == (process == "ND" and robot)
        assert abs(r["settle_time"] - ref["settle_time"]) < 1e-7
    assert abs(a["phi1"] - b["phi1"]) < 1e-8


@pytest.mark.parametrize("limit", [None, 71.5])
def test_pythonfmu_controller_pushes_past_the_crest_locks_and_the_lever_ends_in_the_expected_gear(
    fmu_path, controller_fmu, limit
):
    ex = CosimExecution.from_step_size(step_size=int(1e-3 * NS))
    r = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="robot"))
    c = ex.add_local_slave(CosimLocalSlave(fmu_path=controller_fmu, instance_name="controller"))
    rv, cv = names(ex, r), names(ex, c)
    ex.boolean_initial_value(r, rv["locked"], False)
    ex.real_initial_value(r, rv["x"], 0.6779 / math.tan(79.2 * DEG))
    if limit is not None:
        ex.boolean_initial_value(r, rv["limit_block_enabled"], True)
        ex.real_initial_value(r, rv["limit_block_joint_angle"], joint_angle_for_lever(limit * DEG, 76.3 * DEG))
    ex.connect_real_variables(c, cv["x"], r, rv["x"])
    ex.connect_boolean_variables(c, cv["locked"], r, rv["locked"])
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    # during the push the robot resists the lever leaving N: negative effort
    assert ex.simulate_until(target_time=int(0.05 * NS))
    assert obs.last_real_values(r, [rv["robot_torque"]])[0] < 0
    assert not obs.last_boolean_values(r, [rv["settled"]])[0]
    assert ex.simulate_until(target_time=int(2.0 * NS))
    assert obs.last_boolean_values(c, [cv["locked"]]) == [True]
    gear, target, hits = obs.last_integer_values(r, [rv["gear"], rv["target_gear"], rv["limit_hits"]])
    settled, skip = obs.last_boolean_values(r, [rv["settled"], rv["gear_skip"]])
    assert settled and GEARS[target] == "D"
    if limit is None:
        assert GEARS[gear] == "S" and skip, "the robot's ND gear-skip"
    else:
        assert GEARS[gear] == "D" and not skip and hits == 1, "the limit block prevents it"
