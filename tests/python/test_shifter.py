"""Your own shifter: one shifter file (ShiftRobot's parameter names, SI units, and the plate)
gives the native tool the shifter the FMU gets from the same start values, and `shift-robot
plate` gives the gears and crests an independent computation of the plate finds."""

import json
import math
import subprocess
import sys

import fmpy
import pytest

from conftest import DEG, GEARS, PROCESSES, ROOT, native

sys.path.insert(0, str(ROOT / "tests" / "reference"))
import shift_robot_ref as ref  # noqa: E402

EXE = ROOT / "target" / "release" / "shift-robot"
STIFFER = {"detent_k": 11500.0, "detent_x0": 0.0043, "mu": 0.13}


def shifter_file(path, values, profile=None):
    lines = [f'profile = "{profile}"'] if profile else []
    lines += [f"{k} = {v!r}" for k, v in values.items()]
    path.write_text("\n".join(lines) + "\n")
    return path


def cli(*args):
    return subprocess.run([str(EXE), *args], capture_output=True, text=True)


def test_a_shifter_file_gives_the_native_paper_table_the_fmus_with_the_same_start_values(tmp_path):
    f = shifter_file(tmp_path / "mine.toml", STIFFER)
    rows = native("--shifter", str(f), "paper")
    assert [r["process"] for r in rows] == list(PROCESSES)
    stopped = 0
    for r in rows:
        fmu = fmpy.simulate_fmu(str(ROOT / "target/fmu/ShiftRobot.fmu"), stop_time=1.5, output_interval=1e-3,
                                start_values={**STIFFER, "phi0": PROCESSES[r["process"]] * DEG},
                                output=["phi1", "gear", "end_stop_hits"])
        want = r["with_robot"]
        assert GEARS[int(fmu["gear"][-1])] == want["final_gear"], r["process"]
        assert abs(math.degrees(fmu["phi1"][-1]) - want["final_angle_deg"]) < 0.01, r["process"]
        assert fmu["end_stop_hits"][-1] == want["end_stop_hits"], r["process"]
        stopped += want["end_stop_hits"] > 0
    # this softer shifter sends the lever past S onto the housing's end stop in ND, in both
    assert stopped == 1
    # and the file did change the shifter: the default's table differs somewhere
    default = native("paper")
    assert rows[0]["with_robot"]["final_angle_deg"] != default[0]["with_robot"]["final_angle_deg"]


def test_the_shipped_shifter_file_is_the_default_shifter():
    assert native("--shifter", str(ROOT / "resources" / "shifter.toml"), "paper") == native("paper")


def test_a_shifter_files_bad_key_or_value_is_refused_with_its_line(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("detent_k = 12000.0\nspring_rate = 3\n")
    out = cli("--shifter", str(f), "paper")
    assert out.returncode != 0
    assert f"{f}:2: `spring_rate` is not a shifter parameter" in out.stderr
    f.write_text("mu = -1\n")
    out = cli("--shifter", str(f), "rig")
    assert out.returncode != 0 and f"{f}:1: mu" in out.stderr


def test_the_plate_given_by_the_shifter_and_by_profile_at_once_is_an_error(tmp_path):
    plate = ROOT / "resources" / "detent_profile.csv"
    f = shifter_file(tmp_path / "s.toml", {}, profile=plate)
    out = cli("--shifter", str(f), "--profile", str(plate), "plate")
    assert out.returncode != 0 and "both set `profile`" in out.stderr


def test_the_plate_command_gives_the_gears_and_crests_of_an_independent_computation():
    got = native("plate")
    model = ref.Model()
    assert [g["name"] for g in got["gears"]] == GEARS
    for g, q in zip(got["gears"], model.notches):
        assert abs(g["notch_deg"] - q / DEG) < 0.01
    for c, q in zip(got["crests"], model.crests):
        assert abs(c["lever_angle_deg"] - q / DEG) < 0.01
    assert len(got["crests"]) == len(model.crests) == 4
    assert got["minor_notches"] is None
    # the controller's parameters are the crests, in rad
    assert [got["controller"][k] for k in ("crest_PR", "crest_RN", "crest_ND", "crest_DS")] == [
        c["lever_angle_rad"] for c in got["crests"]]


def test_the_plate_command_follows_the_shifters_ball(tmp_path):
    small = native("--shifter", str(shifter_file(tmp_path / "b.toml", {"detent_ball_radius": 0.001})), "plate")
    default = native("plate")
    assert small["ball_radius_mm"] == 1.0
    assert [g["notch_deg"] for g in small["gears"]] != [g["notch_deg"] for g in default["gears"]]


def test_the_plate_figure_is_written(tmp_path):
    out = cli("plate", "--plot", str(tmp_path))
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "plate_radius.png").stat().st_size > 10_000
