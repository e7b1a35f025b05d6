"""Model Exchange in fmpy with CVode: the section-8 table, the limit-block sweep, and lever-angle
trajectories that agree with the Co-Simulation interface."""

import math

import fmpy
import numpy as np
import pytest

from conftest import DEG, GEARS, PAPER, PROCESSES, TARGET, joint_angle_for_lever

OUT = ["phi1", "gear", "target_gear", "settled", "gear_skip", "settle_time", "limit_hits", "energy",
       "dissipated_energy"]


def me(fmu_path, stop=1.5, **start):
    return fmpy.simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
                             start_values=start, stop_time=stop, output_interval=1e-3, record_events=False,
                             output=OUT)


def cs(fmu_path, stop=1.5, **start):
    return fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", start_values=start, stop_time=stop,
                             output_interval=1e-3, output=OUT)


@pytest.mark.parametrize("process", list(PROCESSES))
@pytest.mark.parametrize("robot", [True, False])
def test_cvode_reproduces_the_paper_table_and_follows_the_co_simulation_trajectory(fmu_path, process, robot):
    start = dict(phi0=PROCESSES[process] * DEG, robot_attached=robot)
    a, b = me(fmu_path, **start), cs(fmu_path, **start)
    last = a[-1]
    assert last["settled"]
    assert GEARS[last["gear"]] == PAPER[(process, robot)]
    assert GEARS[last["target_gear"]] == TARGET[process]
    assert bool(last["gear_skip"]) == (process == "ND" and robot)
    assert np.array_equal(a["time"], b["time"])
    assert np.max(np.abs(a["phi1"] - b["phi1"])) < 1e-4
    assert abs(last["settle_time"] - b[-1]["settle_time"]) < 1e-4
    total = a["energy"] + a["dissipated_energy"]
    assert np.max(np.abs(total - total[0])) < 1e-6 * abs(total[0])


@pytest.mark.parametrize("lever_deg", [71.0, 71.5, 72.0, 72.5])
def test_cvode_reproduces_the_limit_block_sweep(fmu_path, lever_deg):
    phi0 = 76.3 * DEG
    start = dict(phi0=phi0, limit_block_enabled=True,
                 limit_block_joint_angle=joint_angle_for_lever(lever_deg * DEG, phi0))
    a, b = me(fmu_path, stop=1.0, **start), cs(fmu_path, stop=1.0, **start)
    assert a[-1]["limit_hits"] == b[-1]["limit_hits"] == (1 if lever_deg <= 72.0 else 2)
    assert GEARS[a[-1]["gear"]] == "D" and not a[-1]["gear_skip"]
    assert np.max(np.abs(a["phi1"] - b["phi1"])) < 1e-4
    assert abs(a[-1]["settle_time"] - b[-1]["settle_time"]) < 1e-4


def test_limit_block_settle_time_falls_toward_d_in_model_exchange(fmu_path):
    times = []
    for lever_deg in [71.0, 71.5, 72.0]:
        start = dict(phi0=76.3 * DEG, limit_block_enabled=True,
                     limit_block_joint_angle=joint_angle_for_lever(lever_deg * DEG, 76.3 * DEG))
        times.append(me(fmu_path, stop=1.0, **start)[-1]["settle_time"])
    assert times[0] > times[1] > times[2]


def test_model_exchange_with_fmpy_euler_solver_still_finds_the_gear_skip(fmu_path):
    r = fmpy.simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="Euler", step_size=1e-5,
                          start_values=dict(phi0=76.3 * DEG), stop_time=1.0, output_interval=1e-3,
                          output=["gear", "gear_skip", "settled"])
    assert r[-1]["settled"] and GEARS[r[-1]["gear"]] == "S" and r[-1]["gear_skip"]


PUSH_RUN = """
import json, math, sys
import fmpy, numpy as np
DEG = math.pi / 180

def push_signal(t_lock=0.3, rate=10.0, q0=79.2, stop=1.2, H=0.6779):
    # the lock is a step of the discrete input, given as a repeated time point so that fmpy
    # handles it as a time event
    ta = np.linspace(0.0, t_lock, int(round(t_lock * 1000)) + 1)
    tb = np.linspace(t_lock, stop, int(round((stop - t_lock) * 1000)) + 1)
    t = np.concatenate([ta, tb])
    q = np.concatenate([q0 - rate * ta, np.full_like(tb, q0 - rate * t_lock)])
    locked = np.concatenate([np.zeros(ta.size, bool), np.ones(tb.size, bool)])
    rows = list(zip(t, H / np.tan(q * DEG), np.zeros_like(t), locked))
    return np.array(rows, dtype=[("time", float), ("x", float), ("y", float), ("locked", bool)])

fmu, solver = sys.argv[1], sys.argv[2]
sig = push_signal()
start = dict(locked=False, x=float(sig["x"][0]))
out = ["phi1", "gear", "gear_skip", "settled"]
kw = dict(solver="CVode", relative_tolerance=1e-8) if solver == "CVode" else dict(solver="Euler", step_size=1e-5)
res = {}
for name, extra in [("me", dict(fmi_type="ModelExchange", **kw)), ("cs", dict(fmi_type="CoSimulation"))]:
    r = fmpy.simulate_fmu(fmu, start_values=start, input=sig, stop_time=1.2, output_interval=1e-3,
                          output=out, **extra)
    res[name] = dict(time=r["time"].tolist(), phi1=r["phi1"].tolist(), gear=int(r[-1]["gear"]),
                     skip=bool(r[-1]["gear_skip"]), settled=bool(r[-1]["settled"]))
print(json.dumps(res))
"""


@pytest.mark.parametrize("solver", ["CVode", "Euler"])
def test_active_push_then_lock_in_model_exchange_follows_the_rod_and_matches_co_simulation(fmu_path, solver):
    # in a process of its own: fmpy's CVode driver evaluates its root function at the input's
    # event time with the post-event value of `locked` while still in continuous-time mode;
    # the FMU refuses that changed discrete input (FMI 2.0: only in event mode), fmpy ignores
    # the error from inside its ctypes callback and applies the value in event mode
    import json
    import subprocess
    import sys

    p = subprocess.run([sys.executable, "-c", PUSH_RUN, fmu_path, solver], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout.splitlines()[-1])
    a, b = r["me"], r["cs"]
    errors = [line for line in p.stderr.splitlines() if line.startswith("[ERROR]")]
    assert all("the discrete input `locked` can be set only in event mode" in e for e in errors), p.stderr
    t, phi1 = np.array(a["time"]), np.array(a["phi1"])
    # in the push the lever follows the rod at every output point, before and after events
    pushing = t < 0.3
    rod = 79.2 - 10.0 * t[pushing]
    assert np.max(np.abs(phi1[pushing] / DEG - rod)) < 1e-6
    # after the lock: the ND process with the robot skips into S in both interfaces
    assert a["settled"] and GEARS[a["gear"]] == "S" and a["skip"]
    assert GEARS[b["gear"]] == "S" and b["skip"]
    tb, qb = np.array(b["time"]), np.array(b["phi1"])
    after = tb > 0.31
    diff = np.max(np.abs(np.interp(tb[after], t, phi1) - qb[after]))
    if solver == "CVode":
        assert diff < 1e-4
    else:
        # explicit Euler at 1e-5 s is first order: through the bounces of the passive run its
        # error grows to a few hundredths of a radian, the outcome stays the same
        assert diff < 0.1


def test_a_rest_speed_far_below_any_integrators_resolution_still_ends_the_bounces_on_the_block(fmu_path):
    """Bounces with e < 1 on the limit block accumulate (Zeno). With rest_speed = 1e-300 the
    lever rests where a rebound could not lift it off the block in floating point (docs/model.md
    section 5): fmpy's CVode run ends with the lever on the block, as Co-Simulation's does. It
    runs in a subprocess with a time limit: before, the Model Exchange run never finished (the
    lever chattered at the block) and Co-Simulation's passed through the block."""
    import json
    import subprocess
    import sys
    code = f"""
import json, math, fmpy
start = dict(phi0={76.3 * DEG!r}, rest_speed=1e-300, limit_block_enabled=True,
             limit_block_joint_angle={joint_angle_for_lever(70.5 * DEG, 76.3 * DEG)!r})
out = {{}}
for kind in ["ModelExchange", "CoSimulation"]:
    r = fmpy.simulate_fmu({fmu_path!r}, fmi_type=kind, start_values=start, stop_time=1.0,
                          output=["phi1", "settled", "limit_hits"])
    out[kind] = dict(phi1=float(r["phi1"][-1]), settled=bool(r["settled"][-1]), hits=int(r["limit_hits"][-1]),
                     lowest=float(min(r["phi1"])))
print(json.dumps(out))
"""
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    for kind, o in json.loads(run.stdout).items():
        assert o["settled"] and o["hits"] >= 5, (kind, o)
        # on the block: at 70.5 deg, never below it by more than CVode's event location
        assert abs(o["phi1"] / DEG - 70.5) < 1e-6 and o["lowest"] / DEG > 70.5 - 1e-6, (kind, o)
