"""The FMI 3.0 FMUs in fmpy: validation, the section-8 table and the limit-block sweep through
Co-Simulation (bit for bit the FMI 2.0 FMU's) and Model Exchange (within the bounds the FMI 2.0
Model Exchange tests use), early return and event mode, and FMU states."""

import pathlib

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import DEG, GEARS, PAPER, PROCESSES, ROOT, TARGET, joint_angle_for_lever

FMI3 = ROOT / "target" / "fmu" / "3.0"
ROBOT3 = str(FMI3 / "ShiftRobot.fmu")
OUT = ["phi1", "phi1_dot", "gear", "target_gear", "settled", "gear_skip", "settle_time", "limit_hits",
       "lock_hits", "robot_torque", "energy", "dissipated_energy"]


def run(path, fmi_type="CoSimulation", stop=1.5, **kw):
    start = kw.pop("start", {})
    return fmpy.simulate_fmu(path, fmi_type=fmi_type, start_values=start, stop_time=stop, output_interval=1e-3,
                             output=OUT, **kw)


@pytest.mark.parametrize("name", ["ShiftRobot", "RigController"])
def test_fmpy_validates_both_fmi3_fmus_with_no_problem(name):
    path = str(FMI3 / f"{name}.fmu")
    assert validate_fmu(path) == []
    md = fmpy.read_model_description(path)
    assert md.fmiVersion == "3.0" and md.coSimulation.modelIdentifier == name
    assert md.coSimulation.hasEventMode


def test_the_fmi3_model_description_has_units_states_and_event_indicators():
    md = fmpy.read_model_description(ROBOT3)
    # units come from the declared Float64 types (one per unit and display unit)
    units = {v.name: (v.declaredType.unit, v.declaredType.displayUnit) for v in md.modelVariables if v.declaredType}
    assert units["phi1"] == ("rad", "deg") and units["l1"] == ("m", "mm")
    assert {u.name for u in md.unitDefinitions} >= {"rad", "m", "s"}
    assert [d.variable.name for d in md.derivatives] == ["phi1_dot", "phi1_ddot", "friction_power"]
    assert [d.variable.derivative.name for d in md.derivatives] == ["phi1", "phi1_dot", "friction_work"]
    assert len(md.eventIndicators) == 6
    types = {v.name: v.type for v in md.modelVariables}
    assert (types["gear"], types["locked"], types["detent_profile"]) == ("Int32", "Boolean", "String")
    assert md.coSimulation.mightReturnEarlyFromDoStep and md.modelExchange is not None


def test_rig_controller_fmi3_model_description_names_the_same_variables_as_fmi2():
    v2 = {v.name for v in fmpy.read_model_description(str(ROOT / "target/fmu/RigController.fmu")).modelVariables}
    v3 = {v.name for v in fmpy.read_model_description(str(FMI3 / "RigController.fmu")).modelVariables}
    assert v3 == v2 | {"time"}


@pytest.mark.parametrize("process", list(PROCESSES))
@pytest.mark.parametrize("robot", [True, False])
def test_fmi3_co_simulation_gives_the_section_8_table_bit_for_bit_as_fmi2(fmu_path, process, robot):
    start = dict(phi0=PROCESSES[process] * DEG, robot_attached=robot)
    a, b = run(ROBOT3, start=start), run(fmu_path, start=start)
    for name in OUT:
        assert np.array_equal(a[name], b[name]), name
    assert GEARS[a[-1]["gear"]] == PAPER[(process, robot)]
    assert GEARS[a[-1]["target_gear"]] == TARGET[process]


@pytest.mark.parametrize("lever_deg", [71.0, 71.5, 72.0, 72.5])
def test_fmi3_co_simulation_gives_the_limit_block_sweep_bit_for_bit_as_fmi2(fmu_path, lever_deg):
    phi0 = 76.3 * DEG
    start = dict(phi0=phi0, limit_block_enabled=True, limit_block_joint_angle=joint_angle_for_lever(lever_deg * DEG, phi0))
    a, b = run(ROBOT3, start=start), run(fmu_path, start=start)
    for name in OUT:
        assert np.array_equal(a[name], b[name]), name
    assert GEARS[a[-1]["gear"]] == "D"


@pytest.mark.parametrize("process", list(PROCESSES))
@pytest.mark.parametrize("robot", [True, False])
def test_fmi3_model_exchange_gives_the_section_8_outcomes_within_the_fmi2_bounds(process, robot):
    start = dict(phi0=PROCESSES[process] * DEG, robot_attached=robot)
    a = run(ROBOT3, "ModelExchange", start=start, solver="CVode", relative_tolerance=1e-8, record_events=False)
    b = run(ROBOT3, start=start)
    last = a[-1]
    assert last["settled"] and GEARS[last["gear"]] == PAPER[(process, robot)]
    assert bool(last["gear_skip"]) == (process == "ND" and robot)
    assert np.array_equal(a["time"], b["time"])
    assert np.max(np.abs(a["phi1"] - b["phi1"])) < 1e-4
    assert abs(last["settle_time"] - b[-1]["settle_time"]) < 1e-4


def test_early_return_and_event_mode_stop_at_the_events_and_reach_the_same_end():
    start = dict(phi0=76.3 * DEG)
    plain = run(ROBOT3, start=start, stop=1.0)
    early = fmpy.simulate_fmu(ROBOT3, start_values=start, stop_time=1.0, output_interval=0.05, output=OUT,
                              early_return_allowed=True, use_event_mode=True)
    off_grid = sorted({t for t in early["time"] if abs(t / 0.05 - round(t / 0.05)) > 1e-9})
    # the impacts on the self-lock block and the rest: between the 50 ms points
    assert len(off_grid) >= 4, off_grid
    assert early[-1]["settled"] and early[-1]["gear"] == plain[-1]["gear"]
    assert abs(early[-1]["settle_time"] - plain[-1]["settle_time"]) < 1e-6
    assert early[-1]["settle_time"] == pytest.approx(off_grid[-1], abs=1e-12), "it stops when the lever settles"


def test_fmi3_fmu_state_restores_and_deserializes_into_another_instance():
    from fmpy.fmi3 import FMU3Slave
    md = fmpy.read_model_description(ROBOT3)
    unzipped = fmpy.extract(ROBOT3)
    vr = {v.name: v.valueReference for v in md.modelVariables}

    def slave(name):
        s = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="ShiftRobot", instanceName=name)
        s.instantiate()
        s.setFloat64([vr["phi0"]], [76.3 * DEG])
        s.enterInitializationMode(startTime=0.0)
        s.exitInitializationMode()
        return s

    a = slave("a")
    t = 0.0
    for _ in range(200):
        a.doStep(t, 1e-3)
        t += 1e-3
    state = a.getFMUState()
    blob = a.serializeFMUState(state)
    saved = t
    for _ in range(300):
        a.doStep(t, 1e-3)
        t += 1e-3
    end = a.getFloat64([vr["phi1"]])[0]
    a.setFMUState(state)
    t = saved
    for _ in range(300):
        a.doStep(t, 1e-3)
        t += 1e-3
    assert a.getFloat64([vr["phi1"]])[0] == end
    b = slave("b")
    b.setFMUState(b.deserializeFMUState(blob))
    t = saved
    for _ in range(300):
        b.doStep(t, 1e-3)
        t += 1e-3
    assert b.getFloat64([vr["phi1"]])[0] == end
    a.freeFMUState(state)
    for s in (a, b):
        s.terminate()
        s.freeInstance()
