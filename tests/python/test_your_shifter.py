"""docs/your-shifter.md, run as printed: every step's commands in the order of the page, each
block with bash from the repository's root, and what each step says it gives checked."""

import json
import re
import subprocess

import pytest

from conftest import ROOT, user_env

PAGE = (ROOT / "docs" / "your-shifter.md").read_text()
OUT = ROOT / "out" / "your-shifter"
# a user's fresh shell: the page's commands name the venv's python themselves
ENV = user_env()


def step(name):
    (block,) = re.findall(r"<!-- tested: %s -->\n```sh\n(.*?)```" % re.escape(name), PAGE, re.S)
    out = subprocess.run(["bash", "-e", "-c", block], cwd=ROOT, capture_output=True, text=True, env=ENV)
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout


@pytest.fixture(scope="module", autouse=True)
def shifter_file():
    step("yours-shifter")
    assert (OUT / "shifter.toml").exists()


def test_step_3_prints_the_five_gears_crests_and_the_controllers_crest_parameters():
    out = step("yours-plate")
    assert [line.split()[0] for line in out.splitlines()[2:7]] == list("PRNDS")
    assert "RigController: crest_PR =" in out
    assert (OUT / "plate_radius.png").exists()


def test_step_3_gives_the_characteristic_judged_against_the_spec():
    out = step("yours-characteristic")
    assert [line[:4] for line in out.splitlines() if "->" in line[:4]] == ["P->R", "R->N", "N->D", "D->S"]
    assert "the spec." in out
    assert (OUT / "characteristic.png").exists()


def test_step_4_runs_the_rig_natively_and_through_the_ssp_with_the_same_gears():
    native = step("yours-rig")
    ssp = step("yours-ssp")
    def gears(text):
        return [line.split()[5] for line in text.splitlines() if re.match(r"^[PRNDS]->[PRNDS] ", line)]

    assert gears(native) == gears(ssp) == list("RNS"), native + ssp
    assert "SKIP" in native and "SKIP" in ssp, "ND skips into S without a block"


def test_step_5_sweeps_the_block_and_the_rig_with_it_lands_every_shift():
    out = step("yours-sweep")
    assert "best position" in out
    rows = [line for line in out.splitlines() if re.match(r"^[PRNDS]->[PRNDS] ", line)]
    assert [r.split()[5] for r in rows] == list("RNDS") and all("SKIP" not in r for r in rows)
    assert (OUT / "report" / "report.html").exists()


def test_step_6_fits_the_sample_push_and_writes_a_shifter_the_paper_takes():
    out = step("yours-fit")
    assert "wrote the fitted shifter" in out
    text = (OUT / "fitted.toml").read_text()
    k = float(re.search(r"^detent_k = (.*)$", text, re.M).group(1))
    assert abs(k / 13000.0 - 1.0) < 0.02
    assert "Shifting processes" in out


def test_step_7_runs_the_study_natively_and_on_dask_to_the_same_summary():
    out = step("yours-study")
    # both runners print the same summary (the native one, then --summarize of Dask's table)
    recommended = [line for line in out.splitlines() if line.startswith("Recommended limit-block position")]
    assert len(recommended) == 2 and recommended[0] == recommended[1], out
    assert "joint angle" in recommended[0]
    native = json.loads((OUT / "study" / "summary.json").read_text())
    assert native["recommended_joint_angle_deg"] > 180


def test_step_8_writes_the_ssp_for_the_shifter_and_runs_it():
    out = step("yours-fmu-build")
    assert "All 4 shifts done." in out, out
    assert (OUT / "fmu" / "ShiftRig.ssp").exists() and (OUT / "fmu" / "3.0" / "ShiftRig.ssp").exists()


def test_section_2_names_every_key_a_shifter_file_takes_and_every_command_that_takes_one(tmp_path):
    """The page's lists are the tool's: the keys its unknown-key refusal names, and every command
    of `--help` but `report`, which refuses --shifter (test_report.py)."""
    section = PAGE.split("## 2. The shifter file")[1].split("## 3.")[0]
    cli = str(ROOT / "target" / "release" / "shift-robot")
    odd = tmp_path / "odd.toml"
    odd.write_text("colour = 1\n")
    refused = subprocess.run([cli, "--shifter", str(odd), "plate"], capture_output=True, text=True)
    assert refused.returncode == 1, refused.stderr
    keys = refused.stderr.split("a shifter file sets ")[1].strip().split(", ")
    listed = section.split("Every key is optional")[1].split("; they are defined")[0]
    assert re.findall(r"`(\w+)`", listed) == keys
    usage = subprocess.run([cli, "--help"], capture_output=True, text=True, check=True).stdout
    commands = re.findall(r"^  ([a-z-]+)  ", usage.split("Commands:")[1].split("Options:")[0], re.M)
    takes = section.split("Every command that runs the model takes it")[1].split("; and so do")[0]
    assert re.findall(r"`([a-z-]+)`", takes) == [c for c in commands if c not in ("report", "help")]
