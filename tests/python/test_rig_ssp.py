"""The rig's SSPs (ShiftRig.ssp: ShiftRobot.fmu as `robot`, RigController.fmu as `controller`; and
3.0/ShiftRig.ssp with the FMI 3.0 pair) in system tools: they validate against the SSP schema, run
as shipped in libcosim, Ecos and through fmpy's SSP functions at 1 ms and 5 ms communication
steps, and give the native `shift-robot rig`'s sequence of gears, with shift displacements within
0.05 deg and settle times within one communication step."""

import math
import sys

import pytest
from fmpy.ssp.ssd import read_ssd
from fmpy.validation import validate_fmu

from conftest import (DEG, GEARS, ROOT, assert_fmpy_still_logs_after, assert_refused_in_the_tools_words, native, noisy_plate,
                      ssp_binding_the_robots_plate)

sys.path.insert(0, str(ROOT / "scripts"))
import shiftrig  # noqa: E402

SSP = ROOT / "target" / "fmu" / "ShiftRig.ssp"
SSP3 = ROOT / "target" / "fmu" / "3.0" / "ShiftRig.ssp"
CONTROLLER = ROOT / "target" / "fmu" / "RigController.fmu"
RUNS = {"libcosim": shiftrig.run_libcosim, "fmpy": shiftrig.run_fmpy}


def ssp_parameter(component, name):
    ssd = read_ssd(str(SSP))
    comp = next(c for c in ssd.system.elements if c.name == component)
    for b in comp.parameterBindings:
        for ps in b.parameterValues:
            for p in ps.parameters:
                if p.name == name:
                    return p.value
    raise KeyError(name)


def test_ssp_validates_against_the_ssp_schema_with_both_components_connected():
    ssd = read_ssd(str(SSP), validate=True)
    assert [c.name for c in ssd.system.elements] == ["robot", "controller"]
    ends = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    for sensor in ("phi1", "joint_angle", "robot_torque"):
        assert ("robot", sensor, "controller", sensor) in ends
    for command in ("x", "y", "locked"):
        assert ("controller", command, "robot", command) in ends


parameter_sets = shiftrig.parameter_sets


@pytest.mark.parametrize("ssp", [SSP, SSP3], ids=["fmi2", "fmi3"])
def test_every_component_shares_one_parameter_set_that_holds_only_values_other_than_the_fmus_defaults(ssp):
    import fmpy

    _, sets = parameter_sets(ssp)
    assert {name for name, _ in sets.values()} == {shiftrig.PARAMETER_SET}
    for comp, fmu in (("robot", "ShiftRobot.fmu"), ("controller", "RigController.fmu")):
        md = fmpy.read_model_description(str(ssp.parent / fmu))
        variables = {v.name: v for v in md.modelVariables}
        for name, (tag, value) in sets[comp][1].items():
            v = variables[name]
            assert v.causality == "parameter"
            assert tag == {"Float64": "Real", "Int32": "Integer"}.get(v.type, v.type)
            assert str(v.start).lower() != value.lower(), f"{comp}.{name} is the FMU's default"
    # the shipped sequence is the controller's default: no String binding for shift_order
    assert "shift_order" not in sets["controller"][1]


def test_the_ssp_carries_omsimulators_system_annotation_beside_the_standard_content():
    root, _ = parameter_sets(SSP)
    ns = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
    masters = list(root.iter(f"{{{ns}}}FixedStepMaster"))
    assert len(masters) == 1 and masters[0].get("description") == "oms-ma"
    assert float(masters[0].get("stepSize")) == 1e-3
    assert read_ssd(str(SSP3), validate=True).system.name == "ShiftRig"


@pytest.mark.parametrize("ssp", [SSP, SSP3], ids=["fmi2", "fmi3"])
@pytest.mark.parametrize("step", [1e-3, 5e-3])
def test_ecos_runs_both_ssps_as_shipped_with_their_shared_parameter_set_as_the_native_rig(native_rigs, ssp, step):
    got = shiftrig.run_ecos(ssp, step)
    want = native_rigs[(step, True)]["shifts"]
    assert got["stage"] == 3, "the sequence ends done"
    assert [(GEARS[s["from"]], GEARS[s["to"]], GEARS[s["gear_reached"]], s["gear_skip"]) for s in got["shifts"]] == [
        (w["from"], w["to"], w["gear_reached"], w["gear_skip"]) for w in want
    ] == [("P", "R", "R", False), ("R", "N", "N", False), ("N", "D", "D", False), ("D", "S", "S", False)]
    for s, w in zip(got["shifts"], want):
        assert abs(math.degrees(s["displacement"]) - w["shift_displacement_deg"]) < 0.05
        assert abs(s["settle_time"] - w["settle_time_s"]) <= step + 1e-9


def test_ecos_refuses_overrides_it_cannot_apply():
    with pytest.raises(ValueError, match="cannot apply"):
        shiftrig.run_ecos(SSP, 1e-3, [("robot", "limit_block_enabled", False)])


@pytest.mark.parametrize("args, says", [
    (["--step", "0"], "argument --step: 0 s is not a communication step"),
    (["--step", "nan"], "argument --step: nan s is not a communication step"),
    (["--step", "1e-9"], "--step 1e-09 s over the sequence's 30 s is 3.000e+10 communication points, more than 1e+07"),
    (["--spec", "specs/default_shifter.toml"], "--spec judges the report"),
    (["--tool", "ecos", "--shifter", "resources/shifter.toml"], "--shifter cannot apply in Ecos"),
    (["--tool", "ecos", "--no-limit-block"], "--no-limit-block cannot apply in Ecos"),
    (["--tool", "ecos", "--overtravel", "3", "--release-torque", "0.2"],
     "--overtravel/--release-torque cannot apply in Ecos"),
    # a value the FMU refuses, in its words (each component initialized alone, before libcosim)
    (["--overtravel", "10"], "target/fmu/ShiftRig.ssp: controller: overtravel = 0.17453292519943295 rad (10.000 deg) "
     "must be below the smallest gap between crests, and below crest_DS"),
    (["--slider-speed", "0"], "argument --slider-speed: 0 must be > 0"),
    (["--release-torque", "nan"], "argument --release-torque: nan is not a finite number"),
    (["--release-torque", "-1"], "argument --release-torque: -1 must be >= 0"),
    (["--dwell", "-0.1"], "argument --dwell: -0.1 must be >= 0"),
    (["--timeout", "0"], "argument --timeout: 0 must be > 0"),
    (["--tool", "ecos", "--hold-time", "0.1"], "--hold-time cannot apply in Ecos"),
    (["--tool", "libcosim", "--fmi3", "target/fmu/3.0"], "--fmi3 runs the FMI 3.0 FMUs through fmpy"),
    (["--ssp", "target/fmu/NoSuch.ssp"], "--ssp target/fmu/NoSuch.ssp: no such file"),
    (["--ssp", "resources/detent_profile.csv"], "--ssp resources/detent_profile.csv: not an SSP (not a zip archive)"),
    (["--ssp", "target/fmu/ShiftRobot.fmu"], "--ssp target/fmu/ShiftRobot.fmu: not an SSP (no SystemStructure.ssd in it)"),
    # a directory to write that is a file, before the runs
    (["--out", "resources/detent_profile.csv"], "--out resources/detent_profile.csv: it is a file, not a directory"),
    (["--report", "resources/detent_profile.csv/report"], "resources/detent_profile.csv is a file, not a directory"),
    (["--fmi3", "resources"], "--fmi3 resources: no ShiftRobot.fmu or RigController.fmu in it"),
    # a spec it cannot read or that is not TOML, refused before the runs (its limits are the
    # report command's to check, after them)
    (["--report", "OUT/report", "--spec", "specs/nope.toml"], "--spec specs/nope.toml: No such file or directory"),
    (["--report", "OUT/report", "--spec", "resources/detent_profile.csv"],
     "--spec resources/detent_profile.csv: Expected '=' after a key in a key/value pair (at line 1, column 5)"),
])
def test_shiftrig_refuses_a_bad_or_inapplicable_option_before_it_runs(tmp_path, args, says):
    import subprocess
    out = tmp_path / "out"
    args = [a.replace("OUT", str(out)) for a in args]
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftrig.py"), "--out", str(out), *args],
                         cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 2 and says in res.stderr, res.stderr
    assert not out.exists(), "nothing run or written"


@pytest.mark.parametrize("tool", ["libcosim", "fmpy"])
def test_an_ssp_whose_own_parameter_set_an_fmu_refuses_is_refused_in_the_fmus_words_before_it_runs(tmp_path, tool):
    """An SSP's parameter set may hold a value an FMU refuses (one edited by hand, or built for a
    plate that is no longer there): shiftrig says so in one line before the run, where libcosim
    aborted the process (status 134) and fmpy raised a traceback."""
    import subprocess
    bad = ssp_binding_the_robots_plate(SSP, tmp_path / "ShiftRig.ssp", tmp_path / "gone.csv")
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftrig.py"), "--ssp", str(bad), "--tool", tool,
                          "--out", str(tmp_path / "out")], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 2, res.stderr
    assert f"{bad}: robot: detent_profile: {tmp_path / 'gone.csv'}: cannot read profile" in res.stderr, res.stderr
    assert "Traceback" not in res.stderr and not (tmp_path / "out").exists()


def test_after_shiftrigs_start_value_check_an_fmu_on_fmpys_default_callbacks_still_logs_through_fmpy(tmp_path):
    # the check logs through fmpy's variadic-logger proxy with a logger of its own, freed when
    # it returns; left there, the next FMU message of an instance on fmpy's default callbacks
    # (run_fmpy's) called freed memory: a segmentation fault. In a process of its own.
    setup = f"""
import shiftrig
assert shiftrig.refusal({str(SSP)!r}, [("controller", "dwell", 0.5)]) is None
"""
    assert_fmpy_still_logs_after(setup, ROOT / "target" / "fmu" / "RigController.fmu", "dwell", -1.0,
                                 "fmi2SetReal: `dwell`: value -1.0 is outside its range", tmp_path)


def test_shiftrig_refuses_an_fmi3_directory_whose_fmu_is_not_one_before_it_runs(tmp_path):
    import shutil
    import subprocess
    shutil.copy(ROOT / "resources" / "detent_profile.csv", tmp_path / "ShiftRobot.fmu")
    shutil.copy(ROOT / "target" / "fmu" / "3.0" / "RigController.fmu", tmp_path)
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftrig.py"), "--fmi3", str(tmp_path), "--out",
                          str(tmp_path / "out")], cwd=ROOT, capture_output=True, text=True)
    says = f"--fmi3 {tmp_path / 'ShiftRobot.fmu'}: not an FMU (not a zip archive)"
    assert res.returncode == 2 and says in res.stderr, res.stderr
    assert not (tmp_path / "out").exists(), "nothing run or written"


def test_shiftrig_report_refuses_an_ssp_with_no_characteristic_ssp_beside_it_before_it_runs(tmp_path):
    import shutil
    import subprocess
    ssp = tmp_path / "ShiftRig.ssp"
    shutil.copy(SSP, ssp)
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftrig.py"), "--ssp", str(ssp), "--out",
                          str(tmp_path / "out"), "--report", str(tmp_path / "report")],
                         cwd=ROOT, capture_output=True, text=True)
    says = (f"--report runs the characteristic's SSP beside --ssp: {tmp_path / 'ShiftCharacteristic.ssp'}: "
            "no such file")
    assert res.returncode == 2 and says in res.stderr, res.stderr
    assert not (tmp_path / "out").exists() and not (tmp_path / "report").exists(), "nothing run or written"


@pytest.mark.parametrize("content, says", [
    (None, "No such file or directory"),
    ('detent_k = "stiff"\n', "shifter.toml:1: detent_k must be a number (SI units)"),
])
def test_shiftrig_refuses_a_missing_or_malformed_shifter_file_in_the_tools_words_not_a_traceback(
        tmp_path, content, says):
    import subprocess
    shifter = tmp_path / "shifter.toml"
    if content is not None:
        shifter.write_text(content)
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftrig.py"), "--out", str(tmp_path / "out"),
                          "--shifter", str(shifter)], cwd=ROOT, capture_output=True, text=True)
    assert_refused_in_the_tools_words(res, says)


def test_rig_controller_fmu_passes_fmpys_validation():
    assert validate_fmu(str(CONTROLLER)) == []


@pytest.fixture(scope="module")
def native_rigs():
    block = math.degrees(float(ssp_parameter("robot", "limit_block_joint_angle")))
    runs = {}
    for step in (1e-3, 5e-3):
        runs[(step, True)] = native("rig", "--step", repr(step), "--limit-joint-angle", repr(block))
        runs[(step, False)] = native("rig", "--step", repr(step))
    return runs


@pytest.mark.parametrize("tool", list(RUNS))
@pytest.mark.parametrize("step", [1e-3, 5e-3])
@pytest.mark.parametrize("block", [True, False], ids=["limit-block", "no-block"])
def test_rig_ssp_gives_the_native_rigs_gears_displacements_and_settle_times(native_rigs, tool, step, block):
    overrides = [] if block else [("robot", "limit_block_enabled", False)]
    run = RUNS[tool](SSP, step, overrides)
    got, want = run["shifts"], native_rigs[(step, block)]["shifts"]
    # the sequence's end in the native rig's words: all four done, or ND's skip ending it
    assert shiftrig.summary(run) == native_rigs[(step, block)]["summary"]
    assert [(GEARS[s["from"]], GEARS[s["to"]], GEARS[s["gear_reached"]], s["gear_skip"]) for s in got] == [
        (w["from"], w["to"], w["gear_reached"], w["gear_skip"]) for w in want
    ]
    if block:
        assert [GEARS[s["gear_reached"]] for s in got] == ["R", "N", "D", "S"]
    else:
        # the paper's section 8: with the robot, ND slides over D into S; the sequence ends there
        assert [(GEARS[s["gear_reached"]], s["gear_skip"]) for s in got] == [("R", False), ("N", False), ("S", True)]
    for s, w in zip(got, want):
        assert abs(math.degrees(s["displacement"]) - w["shift_displacement_deg"]) < 0.05
        assert abs(s["settle_time"] - w["settle_time_s"]) <= step + 1e-9


def test_communication_steps_of_1_ms_and_5_ms_give_the_same_sequence_of_gears_in_libcosim():
    a = shiftrig.run_libcosim(SSP, 1e-3)["shifts"]
    b = shiftrig.run_libcosim(SSP, 5e-3)["shifts"]
    assert [s["gear_reached"] for s in a] == [s["gear_reached"] for s in b] == [1, 2, 3, 4]


@pytest.mark.parametrize("block", [True, False])
def test_the_fmi3_pair_coupled_as_the_ssd_says_runs_the_rig_as_the_fmi2_pair_does(block):
    # libcosim's and fmpy's SSP readers load FMI 1.0 and 2.0 FMUs only: the FMI 3.0 pair takes
    # the places of the SSP's FMUs with the same parameter set and connections
    overrides = [] if block else [("robot", "limit_block_enabled", False)]
    fmi3 = shiftrig.run_fmpy3(SSP, ROOT / "target" / "fmu" / "3.0", 1e-3, overrides)
    fmi2 = shiftrig.run_fmpy(SSP, 1e-3, overrides)
    assert fmi3["shifts"] == fmi2["shifts"], "bit for bit"
    assert fmi3["series"]["phi1"] == fmi2["series"]["phi1"]
    gears = [GEARS[s["gear_reached"]] for s in fmi3["shifts"]]
    assert gears == (["R", "N", "D", "S"] if block else ["R", "N", "S"])


def test_an_ssp_written_for_another_shift_order_starts_in_its_first_gear_and_runs_it_as_the_native_rig(tmp_path):
    import subprocess
    subprocess.run([str(ROOT / "target" / "release" / "fmu-build"), "--no-build", "--out-dir", str(tmp_path),
                    "--ssp-shift-order", "NDS"], check=True, capture_output=True)
    _, sets = parameter_sets(tmp_path / "ShiftRig.ssp")
    assert sets["controller"][1]["shift_order"] == ("String", "NDS")
    got = shiftrig.run_libcosim(tmp_path / "ShiftRig.ssp")
    want = native("rig", "--shift-order", "NDS", "--limit-lever-angle", "72.25")
    assert want["ended"] == "done"
    assert [(GEARS[s["from"]], GEARS[s["to"]], GEARS[s["gear_reached"]], bool(s["gear_skip"]))
            for s in got["shifts"]] == [("N", "D", "D", False), ("D", "S", "S", False)]
    for g, w in zip(got["shifts"], want["shifts"]):
        assert (GEARS[g["gear_reached"]], bool(g["gear_skip"])) == (w["gear_reached"], w["gear_skip"])
        assert abs(math.degrees(g["displacement"]) - w["shift_displacement_deg"]) < 0.05
        assert abs(g["settle_time"] - w["settle_time_s"]) <= 1e-3 + 1e-9


def test_an_ssp_written_for_a_shifter_file_runs_as_the_native_rig_with_that_file(tmp_path):
    import subprocess
    shifter = tmp_path / "mine.toml"
    shifter.write_text(f'profile = "{ROOT / "resources" / "detent_profile.csv"}"\ndetent_k = 11500.0\nmu = 0.13\n')
    built = subprocess.run([str(ROOT / "target" / "release" / "fmu-build"), "--no-build", "--out-dir", str(tmp_path),
                            "--ssp-shifter", str(shifter)], check=True, capture_output=True, text=True)
    assert "warning" not in built.stderr, built.stderr
    _, sets = parameter_sets(tmp_path / "ShiftRig.ssp")
    assert sets["robot"][1]["detent_k"] == ("Real", "11500") and sets["robot"][1]["mu"] == ("Real", "0.13")
    got = shiftrig.run_libcosim(tmp_path / "ShiftRig.ssp")
    block = math.degrees(float(sets["robot"][1]["limit_block_joint_angle"][1]))
    want = native("--shifter", str(shifter), "rig", "--limit-joint-angle", repr(block))
    assert len(got["shifts"]) == len(want["shifts"]) >= 3
    for g, w in zip(got["shifts"], want["shifts"]):
        assert (GEARS[g["from"]], GEARS[g["to"]]) == (w["from"], w["to"])
        assert (GEARS[g["gear_reached"]], bool(g["gear_skip"])) == (w["gear_reached"], w["gear_skip"])
        assert abs(math.degrees(g["displacement"]) - w["shift_displacement_deg"]) < 0.05
        assert abs(g["settle_time"] - w["settle_time_s"]) <= 1e-3 + 1e-9


def test_fmu_build_warns_of_an_ssp_shifters_preload_as_the_command_line_tool_does(tmp_path):
    """A shifter whose detent_R0 is not R in P (its spring deformed otherwise than detent_x0 in
    P): fmu-build --ssp-shifter writes the SSP and says the warning `plate` says, at the build
    rather than only in the FMU's log when the SSP runs."""
    import subprocess
    shifter = tmp_path / "off.toml"
    shifter.write_text("detent_R0 = 0.1\n")
    built = subprocess.run([str(ROOT / "target" / "release" / "fmu-build"), "--no-build", "--out-dir", str(tmp_path),
                            "--ssp-shifter", str(shifter)], check=True, capture_output=True, text=True)
    said = [line for line in built.stderr.splitlines() if line.startswith("fmu-build: warning: ")]
    assert len(said) == 1 and "detent_R0 = 100.0000 mm, but the ball centre in P" in said[0], built.stderr
    cli = subprocess.run([str(ROOT / "target" / "release" / "shift-robot"), "--shifter", str(shifter), "plate"],
                         check=True, capture_output=True, text=True)
    assert said[0].removeprefix("fmu-build: ") in cli.stderr.replace("shift-robot: ", ""), cli.stderr
    assert (tmp_path / "ShiftRig.ssp").is_file()


@pytest.mark.parametrize("tool", list(RUNS))
def test_shiftrig_with_a_shifter_file_runs_the_shipped_ssp_as_the_native_rig_with_that_file(tmp_path, tool):
    shifter = tmp_path / "mine.toml"
    shifter.write_text('profile = "plate.csv"\ndetent_k = 11500.0\nmu = 0.13\n')
    (tmp_path / "plate.csv").write_text((ROOT / "resources" / "detent_profile.csv").read_text())
    got = RUNS[tool](SSP, 1e-3, shiftrig.shifter_overrides(shifter))["shifts"]
    block = math.degrees(float(ssp_parameter("robot", "limit_block_joint_angle")))
    want = native("--shifter", str(shifter), "rig", "--limit-joint-angle", repr(block))["shifts"]
    assert [(GEARS[g["gear_reached"]], bool(g["gear_skip"])) for g in got] == [
        (w["gear_reached"], w["gear_skip"]) for w in want]
    for g, w in zip(got, want):
        assert abs(math.degrees(g["displacement"]) - w["shift_displacement_deg"]) < 0.05
        assert abs(g["settle_time"] - w["settle_time_s"]) <= 1e-3 + 1e-9


@pytest.mark.parametrize("tool", list(RUNS))
def test_shiftrigs_controller_options_run_the_ssp_as_the_native_rigs_options_of_those_names(tool, tmp_path):
    import argparse
    import subprocess
    given = dict(slider_speed=30.0, overtravel=3.0, release_torque=0.2, slider_accel=800.0, rest_speed=0.3,
                 hold_time=0.08, dwell=0.2, timeout=8.0)
    assert set(given) == set(shiftrig.CONTROLLER_OPTIONS), "every option of shiftrig's is given here"
    got = RUNS[tool](SSP, 1e-3, shiftrig.controller_overrides(argparse.Namespace(**given)))
    block = math.degrees(float(ssp_parameter("robot", "limit_block_joint_angle")))
    options = [a for name, v in given.items() for a in ("--" + name.replace("_", "-"), repr(v))]
    want = native("rig", *options, "--limit-joint-angle", repr(block))["shifts"]
    default = native("rig", "--limit-joint-angle", repr(block))["shifts"]
    assert [GEARS[g["gear_reached"]] for g in got["shifts"]] == [w["gear_reached"] for w in want] == ["R", "N", "D", "S"]
    # to the digits both print
    printed = lambda released, peak, displacement, rest, settle: (  # noqa: E731
        f"{released:.4f}", f"{peak:.3f}", f"{displacement:.4f}", f"{rest:.4f}", f"{settle:.4f}")
    for g, w, d in zip(got["shifts"], want, default):
        assert printed(g["released_at"] / DEG, g["peak_effort"], g["displacement"] / DEG, g["rest_angle"] / DEG,
                       g["settle_time"]) == printed(w["released_at_deg"], w["peak_effort_nm"],
                                                    w["shift_displacement_deg"], w["rest_angle_deg"],
                                                    w["settle_time_s"])
        # a slower push releases elsewhere than the default one: the options took
        assert abs(w["released_at_deg"] - d["released_at_deg"]) > 1e-3
    # the dwell and the hold (which the rows do not show) end the sequence at the same time as
    # the native rig's, and not at the default's
    ends = []
    for args in (options, []):
        csv = tmp_path / f"rig{len(ends)}.csv"
        subprocess.run([str(ROOT / "target" / "release" / "shift-robot"), "rig", *args, "--limit-joint-angle",
                        repr(block), "--csv", str(csv)], check=True, capture_output=True)
        ends.append(float(csv.read_text().split()[-1].split(",")[0]))
    assert f"{got['t_end']:.3f}" == f"{ends[0]:.3f}" != f"{ends[1]:.3f}"
    # a push too short for the effort to turn: the controller faults, and the summary says so
    short = RUNS[tool](SSP, 1e-3, shiftrig.controller_overrides(argparse.Namespace(overtravel=0.1)), t_max=3.0)
    assert short["shifts"] == [] and short["stage"] == shiftrig.FAULT
    assert shiftrig.summary(short) == "The sequence stopped with a fault after 0 shifts."


def test_a_sequence_a_gear_skip_ends_early_is_said_to_have_ended_early_however_its_shift_order_is_spelled(tmp_path):
    # the controller parses shift_order (lower case, separators) and says how many shifts it
    # holds (shifts_planned): the summary takes that count from the FMU, not from its own reading
    import subprocess
    subprocess.run([str(ROOT / "target" / "release" / "fmu-build"), "--no-build", "--out-dir", str(tmp_path),
                    "--ssp-shift-order", "n-d-s"], check=True, capture_output=True)
    got = shiftrig.run_libcosim(tmp_path / "ShiftRig.ssp", overrides=[("robot", "limit_block_enabled", False)])
    want = native("rig", "--shift-order", "n-d-s")
    assert got["planned"] == 2
    assert [(GEARS[s["gear_reached"]], bool(s["gear_skip"])) for s in got["shifts"]] == [("S", True)]
    assert shiftrig.summary(got) == want["summary"]
    assert want["summary"].startswith("The sequence ended after shift 1 (gear-skip)")


def test_a_shift_order_the_lever_is_not_in_is_a_fault_not_wrong_records():
    # the shipped SSP starts the robot in P; told to shift from N, the controller stops
    got = shiftrig.run_libcosim(SSP, overrides=[("controller", "shift_order", "NDS")], t_max=2.0)
    assert got["shifts"] == []
    assert got["stage"] == 4, "the controller faults"


def test_an_ssp_written_for_a_measured_plate_takes_its_start_and_crests_and_runs_as_the_native_rig(tmp_path):
    import subprocess
    plate = tmp_path / "measured.csv"
    noisy_plate(plate, 5e-6, 3)
    subprocess.run([str(ROOT / "target" / "release" / "fmu-build"), "--no-build", "--out-dir", str(tmp_path),
                    "--ssp-profile", str(plate), "--ssp-profile-noise", "5e-6"], check=True, capture_output=True)
    got = shiftrig.run_libcosim(tmp_path / "ShiftRig.ssp")
    block = math.degrees(float(ssp_parameter("robot", "limit_block_joint_angle")))
    want = native("--profile", str(plate), "--profile-noise", "5e-6", "rig", "--limit-joint-angle", repr(block))
    assert len(got["shifts"]) == len(want["shifts"]) == 4
    for g, w in zip(got["shifts"], want["shifts"]):
        assert (GEARS[g["from"]], GEARS[g["to"]]) == (w["from"], w["to"])
        assert (GEARS[g["gear_reached"]], bool(g["gear_skip"])) == (w["gear_reached"], w["gear_skip"])
        # the same plate and the same start: the digits the native rig prints
        assert abs(math.degrees(g["displacement"]) - w["shift_displacement_deg"]) < 5e-5
        assert abs(g["settle_time"] - w["settle_time_s"]) < 5e-5


def test_a_script_that_runs_a_missing_tool_says_so_in_one_line_not_a_traceback():
    import subprocess
    code = (f"import sys; sys.path.insert(0, {str(ROOT / 'scripts')!r}); import shift_robot_cli; "
            "shift_robot_cli.run(['--version'], cli='target/release/no-such-tool')")
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert res.stderr.strip() == ("target/release/no-such-tool: No such file or directory "
                                  "(bash scripts/build_cli.sh builds the tool)")


def test_an_ssp_written_for_a_shifter_carries_its_plate_and_runs_where_the_plate_file_is_gone(tmp_path):
    """fmu-build --ssp-shifter puts the shifter's plate into the robot's FMU inside the SSP
    (resources/plate/), so the SSP runs on a machine without the file it was built from: in
    libcosim, in Ecos (the FMI 3.0 SSP), with fmpy and the FMI 3.0 FMUs in its places, and its
    recording gives the report anywhere, each as the native rig with the plate."""
    import shutil
    import subprocess
    mine = tmp_path / "mine"
    mine.mkdir()
    noisy_plate(mine / "measured.csv", 5e-6, 4)
    (mine / "shifter.toml").write_text('profile = "measured.csv"\nprofile_noise = 5e-6\ndetent_k = 12500.0\n')
    built = tmp_path / "built"
    subprocess.run([str(ROOT / "target" / "release" / "fmu-build"), "--no-build", "--out-dir", str(built),
                    "--ssp-shifter", str(mine / "shifter.toml")], check=True, capture_output=True)
    _, sets = parameter_sets(built / "ShiftRig.ssp")
    assert sets["robot"][1]["detent_profile"] == ("String", "plate/measured.csv")
    block = math.degrees(float(sets["robot"][1]["limit_block_joint_angle"][1]))
    want = native("--shifter", str(mine / "shifter.toml"), "rig", "--limit-joint-angle", repr(block))
    characteristic = native("--shifter", str(mine / "shifter.toml"), "characteristic")
    # elsewhere, without the shifter's files
    shutil.rmtree(mine)
    moved = tmp_path / "elsewhere"
    shutil.copytree(built, moved)
    shutil.rmtree(built)
    runs = {"libcosim": shiftrig.run_libcosim(moved / "ShiftRig.ssp"),
            "ecos": shiftrig.run_ecos(moved / "3.0" / "ShiftRig.ssp"),
            "fmpy, FMI 3.0": shiftrig.run_fmpy3(moved / "ShiftRig.ssp", moved / "3.0")}
    assert want["ended"] == "done"
    for tool, got in runs.items():
        assert len(got["shifts"]) == len(want["shifts"]) == 4, tool
        for g, w in zip(got["shifts"], want["shifts"]):
            assert (GEARS[g["gear_reached"]], bool(g["gear_skip"])) == (w["gear_reached"], w["gear_skip"]), tool
            assert abs(math.degrees(g["displacement"]) - w["shift_displacement_deg"]) < 5e-5, tool
            assert abs(g["settle_time"] - w["settle_time_s"]) < 5e-5, tool
    # the recording carries the plate too: its report reads it from beside rig.json, moved or not
    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "shiftrig.py"), "--ssp", str(moved / "ShiftRig.ssp"),
                          "--report", str(tmp_path / "recorded"), "--out", str(tmp_path / "figures")],
                         cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "recorded" / "plate" / "measured.csv").is_file()
    shutil.move(tmp_path / "recorded", tmp_path / "report-elsewhere")
    report = native("report", str(tmp_path / "report-elsewhere"))
    peaks = [t["peak_effort_Nm"] for t in report["transitions"]]
    assert len(peaks) == 4
    for got, w in zip(peaks, characteristic["transitions"]):
        assert abs(got - w["peak_effort_Nm"]) <= 0.01 * abs(w["peak_effort_Nm"]) + 0.02
