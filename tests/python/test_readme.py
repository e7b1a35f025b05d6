"""The README's and the docs' examples, run as they are printed: each block marked
`<!-- tested: NAME -->` is extracted from README.md or docs/*.md and executed the way the page
tells a user to."""

import pathlib
import re
import subprocess

from conftest import ROOT, user_env

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
README = "\n".join(p.read_text() for p in PAGES)


def example(name):
    found = re.findall(r"<!-- tested: %s -->\n```(\w+)\n(.*?)```" % re.escape(name), README, re.S)
    assert len(found) == 1, f"the docs have {len(found)} examples `{name}`"
    return found[0][1]


def test_every_marked_example_of_the_docs_is_run_by_a_test():
    names = set(re.findall(r"<!-- tested: ([\w-]+) -->", README))
    here = "".join((pathlib.Path(__file__).parent / f).read_text()
                   for f in ("test_readme.py", "test_your_shifter.py", "test_vehicle_ssp.py"))
    for name in names:
        assert f'"{name}"' in here, f"no test runs the example `{name}`"


def test_the_readme_is_at_most_250_lines_and_links_every_page():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 250
    for page in ("your-shifter.md", "model.md", "variables.md", "fmi.md", "validation.md", "export-layer.md"):
        assert f"(docs/{page})" in text
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")


def run(args, cwd=ROOT, **kw):
    out = subprocess.run(args, cwd=cwd, capture_output=True, text=True, **kw)
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout


def in_venv(script, **env):
    """A shell example as a user runs it: in a fresh shell (no venv on PATH), from the
    repository's root, after the README's `venv` line."""
    return run(["bash", "-e", "-c", example("venv") + script], env={**user_env(), **env})


def python_example(name):
    """A Python example, run by the venv's `python` after the README's `venv` line."""
    return in_venv('python -c "$EXAMPLE"', EXAMPLE=example(name))


def test_the_examples_need_the_venv_and_the_readmes_venv_line_gives_it():
    """The fresh shell the examples run in has no fmpy until the README's line activates the
    venv: so the line is what makes them run, not the tests' own PATH."""
    bare = subprocess.run(["bash", "-c", 'python -c "import fmpy"'], cwd=ROOT, env=user_env(),
                          capture_output=True, text=True)
    assert bare.returncode != 0, "fmpy is importable without the venv: the examples' shell is not a fresh one"
    in_venv('python -c "import fmpy, libcosimpy, ecospy"')


def test_readme_libcosim_ssp_example_prints_every_shift_in_its_target_gear():
    out = python_example("libcosim-ssp")
    # exactly the four shifts: no warning or other message from the FMUs or libcosim
    assert out.splitlines() == [f"shift {k}: gear reached {g}" for k, g in zip(range(1, 5), "RNDS")], out


def test_readme_ecos_example_runs_the_fmi3_ssp_with_its_shared_parameter_set_into_every_target_gear():
    out = python_example("ecos-ssp")
    shifts = [line for line in out.splitlines() if line.startswith("shift ")]
    assert shifts == [f"shift {k}: gear reached {g}" for k, g in zip(range(1, 5), "RNDS")], out
    # besides them only Ecos's own loader lines (its version probe, see the README)
    others = {line for line in out.splitlines() if not line.startswith("shift ")}
    assert others <= {'Function "fmi3GetVersion" is not provided by this FMU.', "Loading FMI version 3..."}, out


def test_readme_shiftrig_example_reports_the_nd_gear_skip_through_fmpy():
    out = in_venv(example("shiftrig"))
    rows = [line.split() for line in out.splitlines() if "->" in line and line[0] in "PRNDS"]
    assert [(r[0], r[5], r[6]) for r in rows] == [("P->R", "R", "-"), ("R->N", "N", "-"), ("N->D", "S", "SKIP")], out
    assert (ROOT / "out" / "rig-fmpy" / "rig_effort_vs_lever_angle.png").exists()


def test_the_ssp_report_example_writes_a_report_that_passes_the_shipped_spec():
    out = in_venv(example("shiftrig-report"))
    assert "Every metric passes the spec." in out
    rows = [line.split() for line in out.splitlines() if "->" in line and line[0] in "PRNDS" and "peak" not in line]
    assert [(r[0], r[5], r[6]) for r in rows] == [("P->R", "R", "-"), ("R->N", "N", "-"), ("N->D", "D", "-"),
                                                    ("D->S", "S", "-")], out
    assert "Shift test report" in (ROOT / "out" / "rig-report" / "report.html").read_text()


def test_readme_fmpy_example_prints_the_nd_gear_skip():
    out = python_example("fmpy")
    assert out.strip() == "ND ends in S with a gear-skip", out


def test_readme_c_example_compiles_against_the_header_and_runs_nd(tmp_path):
    code = example("c")
    (tmp_path / "nd.c").write_text(code)
    (tmp_path / "target").symlink_to(ROOT / "target")
    cc = re.search(r"/\* (cc .*?) \*/", code).group(1)
    unzip = re.search(r"`(unzip -o [^`]*)`", README).group(1)
    guid_run = re.search(r"`(GUID=\$\(grep [^`]*\) \./nd)`", README).group(1)
    run(["bash", "-c", unzip], cwd=tmp_path)
    run(["bash", "-c", cc + " -Wall -Werror"], cwd=tmp_path)
    out = run(["bash", "-c", guid_run], cwd=tmp_path)
    assert out.strip().endswith("ND ends in gear S"), out


def test_readme_dask_study_example_recommends_the_native_position_with_the_native_table():
    out = run(["bash", "-e", "-c", example("study-dask")], env=user_env())
    stated = re.search(r"The recommended\s+position is \*\*([0-9.]+)°\*\*", README).group(1)
    assert f"Recommended limit-block position: {stated} deg lever angle" in out, out
    native = run([str(ROOT / "target" / "release" / "shift-robot"), "study", "studies/limit_block.toml",
                  "--out", "out/study-native-check"])
    assert native == out, "the same summary"
    a = (ROOT / "out" / "study-native-check" / "runs.csv").read_text().splitlines()
    b = (ROOT / "out" / "study-dask" / "runs.csv").read_text().splitlines()
    assert len(a) == len(b) == 6001
    for x, y in zip(a, b):
        for u, v in zip(x.split(","), y.split(",")):
            assert u == v or float(u) == float(v), (x, y)


def test_readme_fmpy_fmi3_example_returns_early_at_the_events():
    out = python_example("fmpy3").strip()
    m = re.fullmatch(r"ND ends in S; steps returned early at (\d+) events", out)
    assert m and int(m.group(1)) >= 4, out


def test_every_command_line_the_docs_show_runs():
    """Each indented `target/release/shift-robot ...` line of the README and docs/ (the quick
    start and the command reference), run from the repository's root as printed."""
    lines = []
    for page in PAGES:
        for line in page.read_text().splitlines():
            if line.startswith("    target/release/shift-robot "):
                lines.append((page.name, line.split("  #")[0].strip()))
    assert len(lines) >= 15
    for page, cmd in lines:
        out = subprocess.run(["bash", "-e", "-c", cmd], cwd=ROOT, capture_output=True, text=True)
        assert out.returncode == 0, f"{page}: {cmd}\n{out.stderr}"
