"""Fixtures for the tests of the packed FMU in third-party importers.

The FMU is built by `scripts/test.sh` (cargo run -p fmu-build) before pytest runs; its path can be
overridden with SHIFT_ROBOT_FMU. Reference results come from the native command-line tool (the
same physics without FMI), run here as a separate process.
"""

import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEG = math.pi / 180.0
GEARS = ["P", "R", "N", "D", "S"]
PROCESSES = {"PR": 90.0, "RN": 82.0, "ND": 76.3, "DS": 70.4}
# docs/model.md section 8: the final gear of each process with and without the robot
PAPER = {
    ("PR", True): "R", ("PR", False): "R",
    ("RN", True): "N", ("RN", False): "N",
    ("ND", True): "S", ("ND", False): "D",
    ("DS", True): "S", ("DS", False): "S",
}
TARGET = {"PR": "R", "RN": "N", "ND": "D", "DS": "S"}


def _fmpy_logging():
    from fmpy.fmi2 import (calloc, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, free, printLogMessage)
    from fmpy.logging import addLoggerProxy
    return (fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CallbackAllocateMemoryTYPE(calloc),
            fmi2CallbackFreeMemoryTYPE(free), addLoggerProxy, printLogMessage)


# Python loggers that live as long as the tests: fmpy's variadic-logger proxy keeps a pointer to one
_LOGGERS = []


def fmi2_callbacks(logger=None):
    """FMI 2.0 callbacks for fmpy's FMU2Slave.instantiate with `logger` (default: fmpy's printer)
    behind fmpy's variadic-logger proxy.

    fmpy's proxy (fmpy/logging) forwards every FMU message to the Python logger of the callbacks
    it was given last, and replaces that logger in them by itself. A `simulate_fmu(logger=...)`
    leaves it pointing at that call's logger, which is freed when the call returns, and an FMU's
    message in a later run with fmpy's default callbacks then calls freed memory (fmpy's defect,
    not the FMU's). Giving the proxy a logger kept alive here, in fresh callbacks each time,
    avoids both that and a proxy that forwards to itself."""
    from ctypes import byref

    functions, logger_type, allocate, release, add_proxy, default = _fmpy_logging()
    py_logger = logger_type(logger or default)
    _LOGGERS.append((py_logger, allocate, release))
    cb = functions()
    cb.logger, cb.allocateMemory, cb.freeMemory = py_logger, allocate, release
    add_proxy(byref(cb))
    return cb


@pytest.fixture(autouse=True)
def fmpy_default_logger():
    """Before each test, fmpy's default callbacks (which forward through the proxy) reach a live
    logger again (see fmi2_callbacks)."""
    fmi2_callbacks()
    yield


@pytest.fixture(scope="session")
def fmu_path():
    p = pathlib.Path(os.environ.get("SHIFT_ROBOT_FMU", ROOT / "target" / "fmu" / "ShiftRobot.fmu"))
    assert p.exists(), f"{p} is missing: build it with `cargo run --release -p fmu-build`"
    return str(p)


def user_env():
    """The environment of a user's fresh shell, for the docs' examples: this one without the venv
    that scripts/test.sh puts on PATH (and without VIRTUAL_ENV), so an example finds fmpy and the
    other importers only when the page tells the user how (the README's `source
    venv/bin/activate`)."""
    venv = str(ROOT / "venv")
    env = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
    env["PATH"] = os.pathsep.join(p for p in env["PATH"].split(os.pathsep) if not p.startswith(venv))
    return env


# The tool's exit status when a verdict FAILS its --spec, with its output written all the same.
SPEC_FAILS = 3


def native(*args):
    """The tool's JSON for `args`; its exit status must be the verdict's (SPEC_FAILS for a FAIL)."""
    exe = ROOT / "target" / "release" / "shift-robot"
    assert exe.exists(), f"{exe} is missing: cargo build --release"
    out = subprocess.run([str(exe), "--json", *args], capture_output=True, text=True)
    assert out.returncode in (0, SPEC_FAILS), out.stderr
    made = json.loads(out.stdout)
    verdict = made.get("pass") if isinstance(made, dict) else None
    assert (out.returncode == SPEC_FAILS) == (verdict is False), (args, out.returncode, verdict)
    return made


# Cross-path numerical comparisons (FMU against the native solver, 1 ms against 5 ms steps) run
# at this tolerance, where both paths are accurate to ~1e-8 s in settle time, so the bounds can be
# tight. At the default rel_tol = 1e-8 the measured error against rel_tol = 1e-12 is up to
# 7e-7 s and 5e-8 rad (see the README's accuracy section).
REL_TOL, ABS_TOL = 1e-11, 1e-13
TOL_ARGS = ["--rel-tol", str(REL_TOL), "--abs-tol", str(ABS_TOL)]


@pytest.fixture(scope="session")
def native_table():
    """{(process, robot): outcome} from `shift-robot paper --json`."""
    rows = native(*TOL_ARGS, "paper")
    table = {}
    for r in rows:
        table[(r["process"], True)] = r["with_robot"]
        table[(r["process"], False)] = r["without_robot"]
    return table


@pytest.fixture(scope="session")
def native_sweep():
    return native(*TOL_ARGS, "sweep-limit", "--angles", "71.0,71.5,72.0,72.5")


def joint_angle_for_lever(q_lever, phi0, l1=0.367, H=0.6779):
    """Passive-joint angle with the lever at q_lever in a process started at phi0 (docs/model.md section 2)."""
    x_lock = H / math.tan(phi0)
    bx, by = l1 * math.cos(q_lever), l1 * math.sin(q_lever)
    phi2 = math.atan2(H - by, x_lock - bx)
    return phi2 - q_lever + math.pi


@pytest.fixture(scope="session")
def controller_fmu(tmp_path_factory):
    """The pythonfmu push controller, built once per session."""
    dest = tmp_path_factory.mktemp("controller")
    subprocess.run(
        ["pythonfmu", "build", "-f", str(ROOT / "tests" / "python" / "push_controller.py"), "-d", str(dest)],
        check=True,
        capture_output=True,
    )
    return str(dest / "PushController.fmu")


def noisy_plate(path, sigma, seed):
    """The shipped plate with seeded Gaussian noise of `sigma` (m) on every y: a measured plate."""
    import numpy as np
    lines = (ROOT / "resources" / "detent_profile.csv").read_text().splitlines()
    rng = np.random.default_rng(seed)
    out = [lines[0]]
    for line in lines[1:]:
        x, y = (float(c) for c in line.split(","))
        out.append(f"{x!r},{y + 1e3 * sigma * rng.standard_normal()!r}")
    path.write_text("\n".join(out) + "\n")


def assert_refused_in_the_tools_words(res, says):
    """A script that runs the command-line tool ended as the tool did when it refused its input:
    status 1, the tool's own message on stderr (`says` in it), and no Python traceback."""
    assert res.returncode == 1, res.stderr
    assert res.stderr.startswith("shift-robot: error: ") and says in res.stderr, res.stderr
    assert "Traceback" not in res.stderr, res.stderr


def assert_fmpy_still_logs_after(setup, fmu, variable, value, says, tmp_path):
    """Run `setup` (Python code) in a process of its own, then give an instance of `fmu` on
    fmpy's default callbacks a `variable` `value` it refuses: the process must not crash, and
    fmpy's printer must print the FMU's message `says`. fmpy's variadic-logger proxy keeps a bare
    pointer to the last Python logger it was given; code that leaves it at a logger of its own,
    freed since, makes that message call freed memory (a segmentation fault)."""
    script = f"""
import gc, sys
sys.path.insert(0, {str(ROOT / "scripts")!r})
{setup}
gc.collect()
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
md = read_model_description({str(fmu)!r})
after = FMU2Slave(guid=md.guid, unzipDirectory=extract({str(fmu)!r}, unzipdir={str(tmp_path / "after")!r}),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="after")
after.instantiate()
vr = next(v.valueReference for v in md.modelVariables if v.name == {variable!r})
try:
    after.setReal([vr], [{value!r}])
except Exception:
    pass
after.freeInstance()
print("done")
"""
    res = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, (res.returncode, res.stderr)
    assert says in res.stdout and "done" in res.stdout, res.stdout


def ssp_binding_the_robots_plate(ssp, out, plate):
    """A copy of the SSP `ssp` at `out` whose robot's parameter set binds `detent_profile` to
    `plate` (beside its start angle, `phi0`, which every robot's set holds)."""
    import zipfile
    with zipfile.ZipFile(ssp) as z, zipfile.ZipFile(out, "w") as copy:
        for name in z.namelist():
            data = z.read(name)
            if name == "SystemStructure.ssd":
                ssd = data.decode()
                binding = '<ssv:Parameter name="phi0">'
                assert ssd.count(binding) == 1, ssp
                data = ssd.replace(binding, f'<ssv:Parameter name="detent_profile"><ssv:String value="{plate}"/>'
                                   f'</ssv:Parameter>{binding}').encode()
            copy.writestr(name, data)
    return out
