"""Vehicle loads (issue 16): the random vibration that `shift-robot vibration` synthesizes has
the PSD and rms of its profile by scipy's Welch estimate (an independent path), a bad PSD is
refused with its line, and the shock test of the native CLI agrees with the same pulse driven
through ShiftRobot.fmu (Co-Simulation, fmpy)."""

import json
import math
import subprocess

import fmpy
import numpy as np
import pytest
from scipy.signal import welch

from conftest import DEG, ROOT

CLI = str(ROOT / "target" / "release" / "shift-robot")
# ISO 16750-3 test IV, passenger car, sprung masses (vehicle body)
ISO_BODY = [(10.0, 20.0), (55.0, 6.5), (180.0, 0.25), (300.0, 0.25), (360.0, 0.14), (1000.0, 0.14)]


def profile(f, points=ISO_BODY):
    """The profile's density at f: straight lines on log-log axes."""
    lf = np.log([p[0] for p in points])
    ls = np.log([p[1] for p in points])
    return np.exp(np.interp(np.log(f), lf, ls))


def read_signal(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data["time_s"], data["ax_mps2"], data["ay_mps2"]


def test_the_synthesized_vibration_has_the_iso_profiles_welch_psd_and_rms(tmp_path):
    out = tmp_path / "vibration.csv"
    subprocess.run([CLI, "vibration", "--duration", "20", "--sample-rate", "4096", "--seed", "5",
                    "--direction", "+x", "--write-signal", str(out)], check=True, capture_output=True)
    t, ax, ay = read_signal(out)
    assert np.allclose(np.diff(t), 1 / 4096, rtol=1e-6) and np.all(ay == 0.0)
    x = ax[1:-1]  # the zero samples before and after the record
    rms = math.sqrt(np.mean(x**2))
    assert abs(rms / 27.8 - 1.0) < 0.01, rms
    f, p = welch(x, fs=4096, nperseg=4096)
    for f0 in [15, 30, 45, 100, 150, 240, 330, 500, 700, 900]:
        band = (f > f0 * 0.9) & (f < f0 * 1.1)
        assert abs(np.mean(p[band]) / np.mean(profile(f[band])) - 1.0) < 0.15, f0
    # nothing outside the band
    assert np.mean(p[(f > 1100) & (f < 2000)]) < 1e-3 * 0.14


def test_a_psd_that_is_not_positive_is_refused_with_its_file_and_line(tmp_path):
    bad = tmp_path / "bad_psd.csv"
    bad.write_text("frequency_hz,psd_m2_s4_per_hz\n10,1.0\n100,0\n")
    r = subprocess.run([CLI, "vibration", "--psd", str(bad)], capture_output=True, text=True)
    assert r.returncode != 0 and f"{bad}:3:" in r.stderr and "not positive" in r.stderr


@pytest.mark.parametrize("direction,robot", [("-x", True), ("-x", False), ("+y", True)])
def test_the_native_shock_test_agrees_with_the_pulse_through_the_fmu(direction, robot):
    rows = json.loads(subprocess.run([CLI, "--json", "shock", "--peak", "100", "--direction", direction],
                                     check=True, capture_output=True, text=True).stdout)["cases"]
    row = next(r for r in rows if r["gear"] == "D" and r["robot_attached"] == robot)
    # the same pulse through the FMU: the lever starts at D's notch and rests first (the
    # native test waits for that), then the half-sine acts; CS holds each 0.1 ms sample
    notch = json.loads(subprocess.run([CLI, "--json", "plate"], check=True, capture_output=True,
                                      text=True).stdout)["gears"][3]["notch_rad"]
    step, t0, dur = 1e-4, 0.4, 0.006
    t = np.arange(0.0, t0 + dur + 0.5, step)
    pulse = np.where((t >= t0) & (t <= t0 + dur), 100.0 * np.sin(np.pi * (t - t0) / dur), 0.0)
    sign = -1.0 if direction.startswith("-") else 1.0
    ax, ay = (sign * pulse, 0 * pulse) if direction.endswith("x") else (0 * pulse, sign * pulse)
    u = np.array(list(zip(t + step / 2, ax, ay)),
                 dtype=[("time", np.float64), ("base_ax", np.float64), ("base_ay", np.float64)])
    r = fmpy.simulate_fmu(str(ROOT / "target/fmu/ShiftRobot.fmu"), start_values=dict(phi0=notch, robot_attached=robot),
                          stop_time=t[-1], output_interval=step, input=u, output=["phi1", "gear", "settled"])
    before = r["time"] < t0
    assert r["settled"][before][-1], "at rest before the pulse"
    excursion = np.max(np.abs(r["phi1"] - notch)) / DEG
    held = bool(np.all(r["gear"] == 3))
    assert held == row["held"] and ["P", "R", "N", "D", "S"][r["gear"][-1]] == row["final_gear"]
    assert abs(excursion - row["excursion_deg"]) < 0.02 * row["excursion_deg"] + 1e-3, (excursion, row)
