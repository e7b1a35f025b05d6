"""ShiftRobot.fmu in fmpy: validation, the paper's table and the limit block through
simulate_fmu with start_values, compared with the native solver."""

import math
import pathlib

import fmpy
import pytest
from fmpy.validation import validate_fmu

from conftest import ABS_TOL, DEG, GEARS, PAPER, PROCESSES, REL_TOL, TARGET, joint_angle_for_lever, native

OUTPUTS = ["phi1", "gear", "target_gear", "settled", "gear_skip", "settle_time", "limit_hits", "lock_hits",
           "energy", "dissipated_energy"]


def simulate(fmu_path, **start):
    """fmpy passes relative_tolerance to fmi2SetupExperiment; the FMU uses it as rel_tol."""
    return fmpy.simulate_fmu(
        fmu_path,
        start_values={"abs_tol": ABS_TOL, **start},
        relative_tolerance=REL_TOL,
        stop_time=1.5,
        output_interval=1e-3,
        output=OUTPUTS,
    )


def test_fmpy_validation_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description_declares_co_simulation_and_model_exchange_with_truthful_flags(fmu_path):
    md = fmpy.read_model_description(fmu_path)
    cs = md.coSimulation
    assert cs.modelIdentifier == "ShiftRobot"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.providesDirectionalDerivative
    me = md.modelExchange
    assert me.modelIdentifier == "ShiftRobot" and me.canGetAndSetFMUstate and not me.providesDirectionalDerivative
    assert md.numberOfEventIndicators == 6
    assert [d.variable.name for d in md.derivatives] == ["phi1_dot", "phi1_ddot", "friction_power"]
    assert [d.variable.derivative.name for d in md.derivatives] == ["phi1", "phi1_dot", "friction_work"]
    assert md.defaultExperiment.stopTime == "2" and md.defaultExperiment.stepSize == "0.001"
    units = {v.name: (v.unit, v.displayUnit) for v in md.modelVariables}
    assert units["phi1"] == ("rad", "deg") and units["l1"] == ("m", "mm")


@pytest.mark.parametrize("process", list(PROCESSES))
@pytest.mark.parametrize("robot", [True, False])
def test_simulate_fmu_reproduces_the_paper_table(fmu_path, native_table, process, robot):
    r = simulate(fmu_path, phi0=PROCESSES[process] * DEG, robot_attached=robot)
    last = r[-1]
    ref = native_table[(process, robot)]
    assert last["settled"]
    assert GEARS[last["gear"]] == PAPER[(process, robot)] == ref["final_gear"]
    assert GEARS[last["target_gear"]] == TARGET[process]
    assert bool(last["gear_skip"]) == (process == "ND" and robot)
    assert abs(last["settle_time"] - ref["settle_time"]) < 1e-7
    assert abs(last["phi1"] / DEG - ref["final_angle_deg"]) < 1e-6
    # energy balance: mechanical energy plus what was dissipated stays constant
    total = r["energy"] + r["dissipated_energy"]
    assert max(abs(total - total[0])) < 1e-9 * abs(total[0])


@pytest.mark.parametrize("lever_deg", [71.0, 71.5, 72.0, 72.5])
def test_limit_block_in_nd_with_start_values_matches_the_sweep(fmu_path, native_sweep, lever_deg):
    phi0 = 76.3 * DEG
    theta = joint_angle_for_lever(lever_deg * DEG, phi0)
    r = simulate(fmu_path, phi0=phi0, limit_block_enabled=True, limit_block_joint_angle=theta)
    last = r[-1]
    ref = next(row for row in native_sweep["rows"] if abs(row["lever_angle_deg"] - lever_deg) < 1e-9)
    assert abs(ref["joint_angle_deg"] - theta / DEG) < 1e-9
    assert last["limit_hits"] == ref["outcome"]["limit_hits"]
    assert GEARS[last["gear"]] == "D" and not last["gear_skip"]
    assert abs(last["settle_time"] - ref["outcome"]["settle_time"]) < 1e-7
    if lever_deg <= 72.0:
        assert last["limit_hits"] == 1
    else:
        assert last["limit_hits"] >= 2, "secondary collision"


def test_settle_time_falls_as_the_block_approaches_d(fmu_path):
    times = []
    for lever_deg in [71.0, 71.5, 72.0]:
        theta = joint_angle_for_lever(lever_deg * DEG, 76.3 * DEG)
        r = simulate(fmu_path, phi0=76.3 * DEG, limit_block_enabled=True, limit_block_joint_angle=theta)
        times.append(r[-1]["settle_time"])
    assert times[0] > times[1] > times[2]


@pytest.mark.parametrize("version", ["2.0", "3.0"])
@pytest.mark.parametrize("robot", [True, False])
def test_a_lever_released_in_a_gears_notch_targets_that_gear_and_is_no_fall_back(fmu_path, version, robot):
    # the vehicle SSP starts the lever at rest in D's notch: it targets D, and staying there
    # is neither a fall-back nor a gear-skip (the target used to be the next gear toward S)
    fmu = fmu_path if version == "2.0" else str(pathlib.Path(fmu_path).parent / "3.0" / "ShiftRobot.fmu")
    gears = native("plate")["gears"]
    for i, g in enumerate(gears):
        last = simulate(fmu, phi0=g["notch_rad"], robot_attached=robot)[-1]
        assert last["settled"] and last["gear"] == last["target_gear"] == i, (g["name"], last)
        assert not last["gear_skip"], g["name"]


def test_bad_start_value_fails_with_the_fmus_message(fmu_path):
    messages = []

    def logger(*args):
        messages.append(args)

    with pytest.raises(Exception, match="status 3"):
        fmpy.simulate_fmu(fmu_path, start_values={"restitution": 1.5}, stop_time=0.01, logger=logger)
    # fmpy's logger proxy formats the "%s" message: the text arrives whole, in the error category
    assert any(m[2] == 3 and m[3] == b"logStatusError" and b"`restitution`: value 1.5" in m[4]
               and b"outside its range [0, 1]" in m[4] for m in messages), messages


def test_start_values_bound_to_each_other_are_taken_in_fmpys_order_and_checked_together(fmu_path):
    """fmpy sets start values one call each, in the model description's order, whatever the
    dict's: a shorter lever sets l1 (0.25 m) while rho1 is still the default 0.278 m. The FMU
    takes both and checks the rule between them (rho1 at most l1) at initialization, where a
    pair that breaks it fails with both values; the same holds for RigController's crests.
    (Both orders of the calls giving one run bit for bit: tests/hardening.rs.)"""
    r = simulate(fmu_path, phi0=76.3 * DEG, l1=0.25, rho1=0.19)
    assert r[-1]["settled"]
    # the lever is not the default one: it ends elsewhere
    assert abs(r[-1]["phi1"] - simulate(fmu_path, phi0=76.3 * DEG)[-1]["phi1"]) > 1e-3
    messages = []
    with pytest.raises(Exception, match="fmi2EnterInitializationMode failed"):
        fmpy.simulate_fmu(fmu_path, start_values={"rho1": 0.5}, stop_time=0.01,
                          logger=lambda *args: messages.append(args))
    assert any(b"rho1 = 0.5 is invalid: it must be at most l1" in m[4] and b"l1 = 0.367" in m[4]
               for m in messages), messages
    controller = str(pathlib.Path(fmu_path).parent / "RigController.fmu")
    crests = {v.name: float(v.start) for v in fmpy.read_model_description(controller).modelVariables
              if v.name.startswith("crest_")}
    # a plate whose crests all lie 10 deg lower (crest_PR set first is below the default crest_RN),
    # the lever at 84 deg: P of that plate (R of the shipped one)
    lower = {name: c - 10 * DEG for name, c in crests.items()}
    r = fmpy.simulate_fmu(controller, start_values={**lower, "phi1": 84 * DEG}, stop_time=0.05, output=["gear"])
    assert GEARS[r[-1]["gear"]] == "P"


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_a_limit_block_on_the_lever_alone_fails_initialization_naming_both_parameters(fmu_path, version):
    """The block stops the robot's passive joint: with robot_attached = false it cannot apply, so
    the pair fails to initialize, in either FMI version, naming both values (as the command
    line's `simulate --no-robot --limit-joint-angle` is refused), where it used to be ignored."""
    path = fmu_path if version == "2.0" else str(pathlib.Path(fmu_path).parent / "3.0" / "ShiftRobot.fmu")
    messages = []
    with pytest.raises(Exception, match="EnterInitializationMode"):
        fmpy.simulate_fmu(path, start_values={"robot_attached": False, "limit_block_enabled": True,
                                              "phi0": 76.3 * DEG}, stop_time=0.01,
                          logger=lambda *args: messages.append(args))
    assert any(b"limit_block_enabled = true is invalid" in m[-1] and b"robot_attached = false" in m[-1]
               for m in messages), messages
    # each alone runs
    for start in ({"robot_attached": False}, {"limit_block_enabled": True}):
        r = fmpy.simulate_fmu(path, start_values={**start, "phi0": 76.3 * DEG}, stop_time=2.0, output=["settled"])
        assert r[-1]["settled"], start


def test_win64_binary_exports_exactly_the_fmi2_and_fmi3_apis_and_needs_only_system_dlls(fmu_path):
    import shutil
    import subprocess
    import zipfile

    with zipfile.ZipFile(fmu_path) as z:
        if "binaries/win64/ShiftRobot.dll" not in z.namelist():
            pytest.skip("FMU built without --win64 (x86_64-pc-windows-gnu toolchain not installed)")
        objdump = shutil.which("x86_64-w64-mingw32-objdump")
        if objdump is None:
            pytest.skip("x86_64-w64-mingw32-objdump not installed")
        import tempfile

        with tempfile.TemporaryDirectory() as d:
            z.extract("binaries/win64/ShiftRobot.dll", d)
            text = subprocess.run([objdump, "-p", f"{d}/binaries/win64/ShiftRobot.dll"], capture_output=True,
                                  text=True, check=True).stdout
    table = text.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = [line.split()[-1] for line in table.strip().splitlines()]
    # the 44 FMI 2.0 functions and the 75 of FMI 3.0 (the library serves both FMUs), nothing else
    assert sum(e.startswith("fmi2") for e in exports) == 44, exports
    assert sum(e.startswith("fmi3") for e in exports) == 75, exports
    assert len(exports) == 44 + 75, exports
    dlls = {line.split(":", 1)[1].strip().lower() for line in text.splitlines() if "DLL Name:" in line}
    allowed = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll", "bcryptprimitives.dll",
               "api-ms-win-core-synch-l1-2-0.dll", "advapi32.dll"}
    assert dlls <= allowed, dlls
    assert "win64" in fmpy.supported_platforms(fmu_path)
    fmi3 = str(pathlib.Path(fmu_path).parent / "3.0" / "ShiftRobot.fmu")
    with zipfile.ZipFile(fmi3) as z:
        assert "binaries/x86_64-windows/ShiftRobot.dll" in z.namelist()
    assert "win64" in fmpy.supported_platforms(fmi3)


def test_the_main_jobs_paper_script_prints_the_native_paper_table_and_writes_the_figures(tmp_path):
    """scripts/paper_fmu.py, as the main job runs it: the section-8 table through the FMU in fmpy
    is the native `shift-robot paper` table, row for row as printed."""
    import subprocess
    import sys
    from conftest import ROOT, native

    fmu = subprocess.run([sys.executable, str(ROOT / "scripts" / "paper_fmu.py"), "--out", str(tmp_path)],
                         cwd=ROOT, capture_output=True, text=True, check=True).stdout
    cli = subprocess.run([str(ROOT / "target" / "release" / "shift-robot"), "paper"], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout

    def rows(text):
        return [line for line in text.splitlines() if line[:2] in PROCESSES and "|" in line]

    assert len(rows(fmu)) == 4 and rows(fmu) == rows(cli), (fmu, cli)
    # and the limit block's best position is the native sweep's
    best = native("sweep-limit")["best_lever_angle_deg"]
    assert f"best position (closest to D without secondary collision): lever {best:.3f} deg" in fmu, fmu
    for name in ("fig8_lever_angle_with_robot.png", "fig10_lever_angle_without_robot.png"):
        assert (tmp_path / name).stat().st_size > 10_000, name


@pytest.mark.parametrize("args, says", [
    (["--fmu", "target/fmu/NoSuch.fmu"], "--fmu target/fmu/NoSuch.fmu: no such file (the main job writes"),
    (["--fmu", "target/fmu/ShiftRig.ssp"], "--fmu target/fmu/ShiftRig.ssp: not an FMU (no modelDescription.xml in it)"),
    (["--out", "resources/detent_profile.csv"], "--out resources/detent_profile.csv: it is a file, not a directory"),
])
def test_the_paper_script_refuses_what_is_not_an_fmu_or_a_directory_before_it_runs(args, says):
    import subprocess
    import sys
    from conftest import ROOT

    res = subprocess.run([sys.executable, str(ROOT / "scripts" / "paper_fmu.py"), *args], cwd=ROOT,
                         capture_output=True, text=True)
    assert res.returncode == 2 and says in res.stderr and "Traceback" not in res.stderr, res.stderr
