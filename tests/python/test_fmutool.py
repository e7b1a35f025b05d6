"""fmu-manipulation-toolbox's conformity and semantic checks."""

import subprocess


def test_fmutool_check_passes(fmu_path):
    out = subprocess.run(["fmutool", "-input", fmu_path, "-check"], capture_output=True, text=True)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert "compliant with FMI-2.0" in text, text
    assert "No semantic error" in text, text
    assert "ERROR" not in text.upper().replace("NO SEMANTIC ERROR", ""), text
