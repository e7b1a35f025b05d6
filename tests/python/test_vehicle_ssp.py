"""ShiftInVehicle.ssp (issue 16): ShiftRobot.fmu on a vehicle FMU from another exporter
(PythonFMU's car, scripts/vehicle/car.py) in libcosim for 5 s, as shipped; the lever's answer
is the native model's under the same recorded acceleration, and a user's own vehicle FMU takes
the car's place as the README shows."""

import math
import re
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from conftest import ROOT, ssp_binding_the_robots_plate

SSP = ROOT / "target" / "fmu" / "ShiftInVehicle.ssp"
CLI = str(ROOT / "target" / "release" / "shift-robot")
sys.path.insert(0, str(ROOT / "scripts"))
import shiftinvehicle  # noqa: E402


def test_the_vehicle_comes_from_another_exporter_and_feeds_the_base_acceleration():
    with zipfile.ZipFile(SSP) as z:
        ssd = z.read("SystemStructure.ssd").decode()
        with zipfile.ZipFile(z.open("resources/Vehicle.fmu")) as v:
            tool = re.search(r'generationTool="([^"]*)"', v.read("modelDescription.xml").decode()).group(1)
        with zipfile.ZipFile(z.open("resources/ShiftRobot.fmu")) as r:
            ours = re.search(r'generationTool="([^"]*)"', r.read("modelDescription.xml").decode()).group(1)
    assert "PythonFMU" in tool and tool != ours
    ends = re.findall(r'endElement="robot" endConnector="(\w+)"', ssd)
    assert sorted(ends) == ["base_ax", "base_ay"]
    # the rod's inputs, which nothing feeds here, are no connectors (they keep their start)
    assert 'Connector name="x" kind="input"' not in ssd


def test_the_ssp_runs_in_libcosim_for_5_s_and_agrees_with_the_native_model_on_the_recorded_acceleration(tmp_path):
    rows = np.array(shiftinvehicle.run(SSP, 1e-3, 5.0))
    t, q, gear, ax, ay = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], rows[:, 4]
    assert t[-1] == 5.0 and np.max(np.abs(ax)) > 8.0 and np.max(np.abs(ay)) > 20.0
    # the same acceleration natively: what the robot held over each 1 ms step, as samples at
    # the steps' midpoints (linear between them), on the lever alone from D's notch
    record = tmp_path / "recorded.csv"
    with open(record, "w") as f:
        f.write("time_s,ax_mps2,ay_mps2\n")
        for tk, a, b in zip(t - 0.5e-3, ax, ay):
            f.write(f"{tk:.6f},{float(a)!r},{float(b)!r}\n")
    notch = 72.94849  # D's notch (deg), `shift-robot plate`
    out = tmp_path / "native.csv"
    subprocess.run([CLI, "simulate", "--no-robot", "--phi0", f"{notch}", "--base-acceleration", str(record),
                    "--t-end", "5", "--csv", str(out), "--dt", "0.001"], check=True, capture_output=True)
    native = np.genfromtxt(out, delimiter=",", names=True)
    qn = np.interp(t, native["time"], native["phi1"])
    # the start differs by D's notch rounded to 1e-5 deg; the response by the hold's half step
    worst = np.max(np.abs(q - qn))
    assert worst < 1e-3, f"libcosim and the native model differ by up to {worst} rad"
    assert np.all(gear == 3) == np.all(np.interp(t, native["time"], native["gear"]) == 3)


def test_the_readme_vehicle_example_prints_whether_the_lever_held_its_gear():
    from test_readme import example, in_venv
    out = in_venv(example("vehicle-ssp"))
    assert re.search(r"the lever in D (held its gear|jumped out of its gear at t = [\d.]+ s)", out), out


def test_a_users_own_vehicle_fmu_takes_the_cars_place_as_the_readme_shows(tmp_path):
    from test_readme import example, in_venv
    # a user's vehicle: another PythonFMU model whose outputs have its own names
    src = tmp_path / "my_car.py"
    src.write_text((ROOT / "scripts" / "vehicle" / "car.py").read_text()
                   .replace('"ax", "ay", "v"', '"a_long", "a_vert", "v"')
                   .replace("self.ax, self.ay, self.v =", "self.a_long, self.a_vert, self.v =")
                   .replace("self.ax = 0.0", "self.a_long = 0.0").replace("self.ay = 0.0", "self.a_vert = 0.0")
                   .replace("self.bump_peak = 30.0", "self.bump_peak = 200.0")
                   .replace("class Car(", "class MyCar("))
    subprocess.run([str(ROOT / "venv" / "bin" / "pythonfmu"), "build", "-f", str(src), "-d", str(tmp_path)],
                   check=True, capture_output=True)
    mine = ROOT / "my_car.fmu"
    (tmp_path / "MyCar.fmu").replace(mine)
    try:
        out = in_venv(example("vehicle-yours"))
    finally:
        mine.unlink()
    # the stronger bump of this vehicle throws the lever out of D
    assert "the lever in D jumped out of its gear" in out and "|ay| 200.00" in out, out
    ssd = zipfile.ZipFile(ROOT / "out" / "my-vehicle" / "ShiftInVehicle.ssp").read("SystemStructure.ssd").decode()
    assert 'startConnector="a_long" endElement="robot" endConnector="base_ax"' in ssd


def test_the_vehicle_ssp_of_another_shifter_measures_the_excursion_from_that_shifters_notch(tmp_path):
    """fmu-build --ssp-shifter puts the lever at rest in D's notch of the shifter's plate; a
    plate turned 2 deg about the pivot moves that notch by 2 deg. shiftinvehicle.py measures the
    excursion from the robot's start angle in the SSP, not from the shipped plate's notch."""
    rows = (ROOT / "resources" / "detent_profile.csv").read_text().split()
    turn = math.radians(2.0)
    out = [rows[0]]
    for row in rows[1:]:
        x, y = (float(v) for v in row.split(","))
        out.append(f"{x * math.cos(turn) - y * math.sin(turn)!r},{x * math.sin(turn) + y * math.cos(turn)!r}")
    (tmp_path / "turned.csv").write_text("\n".join(out) + "\n")
    (tmp_path / "turned.toml").write_text('profile = "turned.csv"\n')
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--no-build", "--out-dir",
                    str(tmp_path / "fmu"), "--ssp-shifter", str(tmp_path / "turned.toml"), "--vehicle",
                    str(ROOT / "target" / "vehicle" / "Car.fmu")], cwd=ROOT, check=True, capture_output=True)
    series = tmp_path / "vehicle.csv"
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftinvehicle.py"), "--ssp",
                          str(tmp_path / "fmu" / "ShiftInVehicle.ssp"), "--csv", str(series)],
                         capture_output=True, text=True, check=True)
    excursion = float(re.search(r"largest excursion from the notch ([\d.]+) deg", res.stdout).group(1))
    assert "the lever in D held its gear" in res.stdout, res.stdout
    # the notch of D on the turned plate, from the tool, against the lever's recorded angle
    import json
    plate = json.loads(subprocess.run([CLI, "--json", "--shifter", str(tmp_path / "turned.toml"), "plate"],
                                      capture_output=True, text=True, check=True).stdout)
    notch = next(g["notch_rad"] for g in plate["gears"] if g["name"] == "D")
    phi1 = np.loadtxt(series, delimiter=",", skiprows=1)[:, 1]
    assert abs(excursion - math.degrees(np.max(np.abs(phi1 - notch)))) < 1e-3, res.stdout
    # the shipped plate's notch lies 2 deg away: measured from it, the excursion would exceed 1 deg
    assert excursion < 1.0, res.stdout


@pytest.mark.parametrize("args, says", [
    (["--stop", "inf"], "inf s is not a stop time"),
    (["--stop", "nan"], "nan s is not a stop time"),
    (["--step", "1e-12"], "1e-12 s is not a communication step"),
    (["--step", "0.01", "--stop", "0.001"], "--stop 0.001 s is shorter than one --step (0.01 s)"),
    (["--stop", "1e6"], "--stop 1e+06 s at --step 0.001 s is 1.000e+09 steps, more than 1e+07"),
    # a file that is not an SSP, before libcosim answers it with an assertion
    (["--ssp", "target/fmu/NoSuch.ssp"], "--ssp target/fmu/NoSuch.ssp: no such file (the main job writes "
     "target/fmu/ShiftInVehicle.ssp"),
    (["--ssp", "resources/detent_profile.csv"], "--ssp resources/detent_profile.csv: not an SSP (not a zip archive)"),
    (["--ssp", "target/fmu/ShiftRobot.fmu"], "--ssp target/fmu/ShiftRobot.fmu: not an SSP (no SystemStructure.ssd in it)"),
    # a CSV it could not write, before the run
    (["--csv", "target"], "--csv target: is a directory"),
    (["--csv", "target/no_such_dir/vehicle.csv"], "--csv target/no_such_dir/vehicle.csv: no directory"),
])
def test_shiftinvehicle_refuses_a_run_it_cannot_do_before_it_starts(args, says):
    """A stop time or step the run cannot have is refused by argparse (status 2) with its reason,
    before libcosim loads the SSP: no traceback, no run of a billion steps."""
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftinvehicle.py"), *args],
                         cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and says in res.stderr, res.stderr
    assert "Traceback" not in res.stderr, res.stderr


def test_a_vehicle_ssp_whose_own_parameter_set_an_fmu_refuses_is_refused_in_the_fmus_words_before_it_runs(tmp_path):
    """A ShiftInVehicle.ssp whose robot is bound to a plate that is not there: the FMU's message
    in one line (status 2) before the run, where libcosim aborted the process."""
    bad = ssp_binding_the_robots_plate(SSP, tmp_path / "ShiftInVehicle.ssp", tmp_path / "gone.csv")
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftinvehicle.py"), "--ssp", str(bad)],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert res.returncode == 2, res.stderr
    assert f"{bad}: robot: detent_profile: {tmp_path / 'gone.csv'}: cannot read profile" in res.stderr, res.stderr
    assert "Traceback" not in res.stderr, res.stderr
