"""Reference-FMUs' BouncingBall, exported by this project's layer from a model module and a table
only (docs/export-layer.md): both FMUs validate in fmpy, Co-Simulation follows the exact bounces,
Model Exchange through fmpy's CVode stays within 1e-3 m of them, and FMI 3.0 early return stops
at the impacts."""

import math

import fmpy
from fmpy.validation import validate_fmu
import numpy as np
import pytest

from conftest import ROOT

EXAMPLES = ROOT / "target" / "fmu" / "examples"
FMUS = {"2.0": EXAMPLES / "BouncingBall.fmu", "3.0": EXAMPLES / "3.0" / "BouncingBall.fmu"}
G, E, V_MIN, H0 = 9.81, 0.7, 0.1, 1.0


def exact_height(t):
    """The ball's height at t: parabolas between impacts (v := -e v), then rest below v_min."""
    t0, h0, v0 = 0.0, H0, 0.0
    while True:
        flight = (v0 + math.sqrt(v0 * v0 + 2 * G * h0)) / G
        if t < t0 + flight:
            s = t - t0
            return h0 + v0 * s - 0.5 * G * s * s
        t0 += flight
        v0 = -E * (v0 - G * flight)
        h0 = 0.0
        if v0 < V_MIN:
            return 0.0


def impact_times():
    times, t0, v0, h0 = [], 0.0, 0.0, H0
    while True:
        flight = (v0 + math.sqrt(v0 * v0 + 2 * G * h0)) / G
        t0 += flight
        times.append(t0)
        v0 = -E * (v0 - G * flight)
        h0 = 0.0
        if v0 < V_MIN:
            return times


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_bouncing_ball_fmus_pass_fmpys_validation(version):
    path = FMUS[version]
    assert path.exists(), f"{path} is missing: cargo run --release -p fmu-build"
    assert validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path))
    names = {v.name: v for v in md.modelVariables}
    assert {"h", "v", "der_h", "der_v", "g", "e", "v_min"} <= set(names)
    assert names["v_min"].variability == "constant" and float(names["v_min"].start) == V_MIN
    assert float(names["g"].start) == -G and float(names["e"].start) == E


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_co_simulation_height_equals_the_exact_solution_at_every_output_point(version):
    r = fmpy.simulate_fmu(str(FMUS[version]), fmi_type="CoSimulation", stop_time=3.0,
                          output_interval=0.01, output=["h", "v"])
    assert len(r) >= 300
    err = max(abs(h - exact_height(t)) for t, h in zip(r["time"], r["h"]))
    assert err < 1e-6, err
    assert r["h"][-1] == 0.0 and r["v"][-1] == 0.0, "the ball rests by 3 s"


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_model_exchange_in_cvode_stays_within_a_millimetre_of_the_exact_solution(version):
    r = fmpy.simulate_fmu(str(FMUS[version]), fmi_type="ModelExchange", solver="CVode",
                          stop_time=3.0, output_interval=0.01, output=["h"])
    err = max(abs(h - exact_height(t)) for t, h in zip(r["time"], r["h"]))
    assert err < 1e-3, err


def test_fmi3_early_return_stops_each_step_at_the_exact_impact_times():
    from fmpy.fmi3 import FMU3Slave
    path = FMUS["3.0"]
    md = fmpy.read_model_description(str(path))
    unzipped = fmpy.extract(str(path))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ball")
    fmu.instantiate(eventModeUsed=False, earlyReturnAllowed=True)
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    t, got = 0.0, []
    while t < 3.0 - 1e-12:
        _, _, early, last = fmu.doStep(currentCommunicationPoint=t, communicationStepSize=min(0.5, 3.0 - t))
        if early:
            got.append(last)
        t = last
    fmu.terminate()
    fmu.freeInstance()
    want = impact_times()
    assert len(got) == len(want), (got, want)
    assert np.max(np.abs(np.array(got) - np.array(want))) < 1e-9
