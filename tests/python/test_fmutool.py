"""fmu-manipulation-toolbox's conformity and semantic checks of both FMUs."""

import subprocess

import pytest

from conftest import ROOT


@pytest.mark.parametrize("name", ["ShiftRobot", "RigController"])
def test_fmutool_check_passes(name):
    fmu = ROOT / "target" / "fmu" / f"{name}.fmu"
    out = subprocess.run(["fmutool", "-input", str(fmu), "-check"], capture_output=True, text=True)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert "compliant with FMI-2.0" in text, text
    assert "No semantic error" in text, text
    assert "ERROR" not in text.upper().replace("NO SEMANTIC ERROR", ""), text
