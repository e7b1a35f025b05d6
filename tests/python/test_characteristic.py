"""The force-travel characteristic: `shift-robot characteristic`'s metrics against those of an
active push of ShiftRobot.fmu at 2 deg/s through fmpy (the lever led by the rod from P's notch
to S's, effort = -robot_torque), measured the same way; the same curve from RigController's sweep
through ShiftCharacteristic.ssp in every engine; and the spec's verdicts in the CLI."""

import json
import math
import sys

import fmpy
import numpy as np
import pytest

from conftest import ROOT, native

sys.path.insert(0, str(ROOT / "scripts"))
import shiftrig  # noqa: E402

RATE = math.radians(2.0)  # rad/s
H = 0.6779


def metrics(q, e, hi, lo):
    """Peak, min after it, snap ratio, climb work of the points with lo <= q <= hi (q decreasing)."""
    m = (q <= hi) & (q >= lo)
    q, e = q[m], e[m]
    i = int(np.argmax(e))
    peak, low = e[i], float(np.min(e[i:]))
    pos = np.maximum(e, 0.0)
    climb = float(np.sum(0.5 * (pos[1:] + pos[:-1]) * np.abs(np.diff(q))))
    return dict(peak_effort_Nm=peak, min_effort_Nm=low, snap_ratio=(peak - low) / peak, climb_work_J=climb)


def test_the_characteristics_metrics_agree_with_a_slow_push_of_the_fmu():
    plate = native("plate")
    notch = [math.radians(g["notch_deg"]) for g in plate["gears"]]
    got = native("characteristic")["transitions"]
    t_end = (notch[0] - notch[-1]) / RATE
    t = np.arange(0.0, t_end + 1e-9, 2.5e-3)
    q = notch[0] - RATE * t
    inputs = np.array([(ti, H / math.tan(qi), False) for ti, qi in zip(t, q)],
                      dtype=[("time", np.float64), ("x", np.float64), ("locked", np.bool_)])
    r = fmpy.simulate_fmu(str(ROOT / "target/fmu/ShiftRobot.fmu"), stop_time=float(t[-1]), step_size=2.5e-3,
                          output_interval=2.5e-3, start_values={"phi0": notch[0]}, input=inputs,
                          output=["phi1", "robot_torque"])
    qf, ef = r["phi1"], -r["robot_torque"]
    assert abs(qf[-1] - notch[-1]) < math.radians(0.05), "the rod led the lever to S's notch"
    for k, want in enumerate(got):
        fmu = metrics(qf, ef, notch[k], notch[k + 1])
        for name, value in fmu.items():
            assert abs(want[name] - value) <= 0.01 * abs(value) + 0.02, (want["from"], name, want[name], value)


CHAR_SSP = ROOT / "target" / "fmu" / "ShiftCharacteristic.ssp"
CHAR_SSP3 = ROOT / "target" / "fmu" / "3.0" / "ShiftCharacteristic.ssp"
ENGINES = {
    "libcosim": lambda: shiftrig.run_libcosim(CHAR_SSP),
    "ecos-fmi2": lambda: shiftrig.run_ecos(CHAR_SSP),
    "ecos-fmi3": lambda: shiftrig.run_ecos(CHAR_SSP3),
    "fmpy": lambda: shiftrig.run_fmpy(CHAR_SSP),
    "fmpy-fmi3": lambda: shiftrig.run_fmpy3(CHAR_SSP, ROOT / "target" / "fmu" / "3.0"),
}


@pytest.mark.parametrize("engine", list(ENGINES))
def test_the_characteristic_ssp_gives_the_characteristics_metrics_in_every_engine(engine):
    """RigController's sweep (characteristic = true) as the SSP ships it: the lever led from P's
    notch to S's at 2 deg/s, no release; the controller's effort against the robot's phi1."""
    plate = native("plate")
    notch = [math.radians(g["notch_deg"]) for g in plate["gears"]]
    got = ENGINES[engine]()
    assert got["stage"] == 3 and got["shifts"] == [], "the sweep ends done, with no shift"
    s = got["series"]
    sweep = [(q, e) for q, e, st in zip(s["phi1"], s["effort"], s["stage"]) if st == 5]
    q, e = np.array([p[0] for p in sweep]), np.array([p[1] for p in sweep])
    assert abs(q[-1] - notch[-1]) < math.radians(0.01), "the sweep ends in S's notch"
    assert np.all(np.diff(q) <= 1e-12), "the lever angle falls monotonically"
    for k, want in enumerate(native("characteristic")["transitions"]):
        ssp = metrics(q, e, notch[k], notch[k + 1])
        for name, value in ssp.items():
            assert abs(want[name] - value) <= 0.01 * abs(value) + 0.02, (engine, want["from"], name, want[name], value)


def test_a_spec_judges_the_characteristic_and_the_rig_and_the_json_says_so(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text("[transition.all]\npeak_effort_Nm = [3.0, 6.0]\nmin_snap_ratio = 1.3\n"
                    "[shift.all]\nmax_settle_time_s = 0.5\ndisplacement_deg = [5.0, 12.0]\n")
    c = native("characteristic", "--spec", str(spec))
    pr = [k for k in c["checks"] if k["of"] == "PR"]
    assert {k["metric"] for k in pr} == {"peak_effort_Nm", "snap_ratio"}
    # P->R snaps at 1.27 < 1.3: the one failure
    assert [(k["of"], k["metric"]) for k in c["checks"] if not k["pass"]] == [("PR", "snap_ratio")]
    assert c["pass"] is False
    rig = native("rig", "--limit-lever-angle", "72.25", "--spec", str(spec))
    assert len(rig["checks"]) == 8 and rig["pass"] is True
    # each check names the spec's table that judged it: the characteristic's transitions, the
    # rig's shifts (whose names are the same)
    assert {k["table"] for k in c["checks"]} == {"transition"}
    assert {k["table"] for k in rig["checks"]} == {"shift"}
    assert native("rig")["pass"] is None, "no spec, no verdict"


def test_the_shipped_spec_passes_the_shipped_shifter():
    spec = str(ROOT / "specs" / "default_shifter.toml")
    assert native("characteristic", "--spec", spec)["pass"] is True
    assert native("rig", "--limit-lever-angle", "72.25", "--spec", spec)["pass"] is True
