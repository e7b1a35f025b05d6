"""The test report (`rig --report`, `characteristic --report`): one self-contained HTML file that
headless Chromium renders, with the rig's peak efforts as the table prints them, the figures
embedded as inline SVG, the spec's verdicts, and no reference to anything outside the file."""

import re
import shutil
import subprocess

import pytest

from conftest import ROOT, SPEC_FAILS

EXE = str(ROOT / "target" / "release" / "shift-robot")
SPEC = str(ROOT / "specs" / "default_shifter.toml")


def render(html, tmp_path):
    """The DOM headless Chromium makes of the file (its text as rendered)."""
    chromium = shutil.which("chromium")
    assert chromium, "Debian's chromium is missing (scripts/test.sh installs it)"
    out = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                          "--disable-background-networking", "--disable-component-update", "--disable-sync",
                          f"--user-data-dir={tmp_path / 'chromium'}", "--dump-dom", html.as_uri()],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    return out.stdout


@pytest.mark.parametrize("command", [["rig", "--limit-lever-angle", "72.25"], ["characteristic"]])
def test_the_report_renders_with_the_rigs_numbers_its_figures_and_nothing_external(tmp_path, command):
    made = subprocess.run([EXE, *command, "--spec", SPEC, "--report", str(tmp_path)], capture_output=True, text=True)
    # the exit status is the verdict's (below), with the report written all the same
    assert made.returncode == (0 if command[0] == "rig" else SPEC_FAILS), made.stderr
    text = made.stdout
    html = tmp_path / "report.html"
    source = html.read_text()
    dom = render(html, tmp_path)
    assert "Shift test report" in dom
    # the rig with the block passes the shipped spec; characteristic's report runs the rig at its
    # defaults, without the block, where ND skips into S and its displacement fails
    assert ("Every metric passes the spec." in dom) == (command[0] == "rig")
    assert ("Some metric FAILS the spec." in dom) == (command[0] != "rig")
    # the peak efforts as the rig's table prints them (3 decimals)
    rig = subprocess.run([EXE, "rig", *(["--limit-lever-angle", "72.25"] if command[0] == "rig" else [])],
                         capture_output=True, text=True, check=True).stdout
    peaks = [line.split()[2] for line in rig.splitlines() if re.match(r"^[PRNDS]->[PRNDS] ", line)]
    assert len(peaks) >= 3
    for p in peaks:
        assert f"<td>{p}</td>" in dom, p
    assert dom.count("<svg") >= 3 and "<polyline" in dom
    for external in ("src=", "href=", "url(", "@import", "http:", "https:", "<link", "<script"):
        assert external not in source, external
    assert "@media print" in source
    # the verdict the command prints is the report's
    verdict = "Every metric passes the spec." if command[0] == "rig" else "Some metric FAILS the spec."
    assert verdict in text


def test_a_failing_metric_is_marked_in_the_report(tmp_path):
    spec = tmp_path / "strict.toml"
    spec.write_text("[transition.PR]\nmin_snap_ratio = 1.3\n")
    made = subprocess.run([EXE, "characteristic", "--spec", str(spec), "--report", str(tmp_path)], capture_output=True)
    assert made.returncode == SPEC_FAILS, made.stderr
    dom = render(tmp_path / "report.html", tmp_path)
    assert "Some metric FAILS the spec." in dom
    assert re.search(r'<tr class="fail"><td>transition</td><td>PR</td><td>snap_ratio</td>', dom)


def test_shiftrig_report_renders_the_ssp_runs_numbers_and_the_characteristic_it_recorded(tmp_path):
    """The report of the rig's SSPs in libcosim: the sequence (ShiftRig.ssp) and the
    characteristic (ShiftCharacteristic.ssp), recorded by scripts/shiftrig.py and written by
    `shift-robot report`."""
    out = subprocess.run([str(ROOT / "venv" / "bin" / "python"), str(ROOT / "scripts" / "shiftrig.py"),
                          "--report", str(tmp_path), "--spec", SPEC, "--out", str(tmp_path)],
                         capture_output=True, text=True, check=True, cwd=ROOT).stdout
    assert "Every metric passes the spec." in out
    html = tmp_path / "report.html"
    dom = render(html, tmp_path)
    peaks = [line.split()[2] for line in out.splitlines() if re.match(r"^[PRNDS]->[PRNDS] ", line)]
    assert len(peaks) == 4
    for p in peaks:
        assert f"<td>{p}</td>" in dom, p
    # the recorded characteristic's metrics, as the report command gave them to shiftrig
    made = subprocess.run([EXE, "--json", "report", str(tmp_path), "--spec", SPEC], capture_output=True, text=True,
                          check=True).stdout
    import json
    for t in json.loads(made)["transitions"]:
        assert f"<td>{t['peak_effort_Nm']:.3f}</td>" in dom and f"<td>{t['snap_ratio']:.3f}</td>" in dom
    assert "Every metric passes the spec." in dom
    assert dom.count("<svg") >= 3
    source = html.read_text()
    for external in ("src=", "href=", "url(", "<link", "<script"):
        assert external not in source, external


def test_a_failing_verdict_exits_3_through_shiftrig_as_the_report_command_and_writes_the_report(tmp_path):
    """Without the limit block ND skips into S and fails the shipped spec: shiftrig.py, as the
    command line, exits with 3 (not 1, an error) after printing the verdict and writing the
    report; the report command on what it recorded says the same, and without --spec, 0."""
    out = subprocess.run([str(ROOT / "venv" / "bin" / "python"), str(ROOT / "scripts" / "shiftrig.py"),
                          "--no-limit-block", "--report", str(tmp_path), "--spec", SPEC, "--out", str(tmp_path)],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == SPEC_FAILS, out.stderr
    assert "Some metric FAILS the spec." in out.stdout
    assert "Some metric FAILS the spec." in (tmp_path / "report.html").read_text()
    again = subprocess.run([EXE, "report", str(tmp_path), "--spec", SPEC], capture_output=True, text=True)
    assert again.returncode == SPEC_FAILS and "Some metric FAILS the spec." in again.stdout, again.stderr
    unjudged = subprocess.run([EXE, "report", str(tmp_path)], capture_output=True, text=True)
    assert unjudged.returncode == 0 and "the spec." not in unjudged.stdout, unjudged.stderr


def test_report_refuses_recorded_files_it_cannot_read_naming_the_file_and_line(tmp_path):
    subprocess.run([str(ROOT / "venv" / "bin" / "python"), str(ROOT / "scripts" / "shiftrig.py"),
                    "--report", str(tmp_path), "--out", str(tmp_path)], capture_output=True, check=True, cwd=ROOT)

    def error():
        r = subprocess.run([EXE, "report", str(tmp_path)], capture_output=True, text=True)
        assert r.returncode == 1
        return r.stderr

    char = tmp_path / "characteristic.csv"
    good = char.read_text()
    lines = good.splitlines()
    lines[3] = "0.003,x,1.0,5"
    char.write_text("\n".join(lines) + "\n")
    assert f"{char}:4: phi1 `x` is not a finite number" in error()
    char.write_text("\n".join(line for line in lines if not line.endswith(",5") and not line.endswith(",5.0")) + "\n")
    assert "no row of stage 5" in error()
    # rows out of time order: two swapped (a copy pasted together), or the file sorted by a column
    lines = good.splitlines()
    lines[5], lines[6] = lines[6], lines[5]
    char.write_text("\n".join(lines) + "\n")
    assert f"{char}:7: time = 0.005 is not after the line before's 0.006" in error()
    char.write_text(good)
    series = tmp_path / "rig.csv"
    recorded = series.read_text()
    header, *rows = recorded.splitlines()
    series.write_text("\n".join([header, *sorted(rows, key=lambda r: float(r.split(",")[1]))]) + "\n")
    said = error()
    assert re.search(rf"{re.escape(str(series))}:\d+: time = [\d.]+ is not after the line before's", said), said
    # a time series cut short: rig.json's four shifts, the rows of two
    rows = [r for r in rows if float(r.split(",")[5]) <= 2]
    series.write_text("\n".join([header, *rows]) + "\n")
    assert f"{series}: the time series ends in shift 2, where {tmp_path / 'rig.json'} reports 4 shifts" in error()
    # a shift counter that goes back
    rows[-1] = ",".join(rows[-1].split(",")[:5] + ["1.0"])
    series.write_text("\n".join([header, *rows]) + "\n")
    assert f"{series}:{len(rows) + 1}: shift 1 comes after shift 2" in error()
    series.write_text(recorded)
    rig = tmp_path / "rig.json"
    rig.write_text('{"shifts": [{"from": "P"}], "summary": ""}')
    assert f"{rig}:1:" in error() and "missing field" in error()
    rig.unlink()
    assert f"{rig}: " in error()


def test_characteristic_report_builds_the_plate_once_and_warns_of_a_shallow_notch_once(tmp_path):
    """The report's rig run uses the detent the characteristic was found on: a plate warning (a
    notch too shallow to be a gear) is said once, not once for each."""
    import math
    rows = (ROOT / "resources" / "detent_profile.csv").read_text().split()
    centre = math.radians(82.7 - 23.08)  # the crest between R and N, as a polar angle of the plate
    out = [rows[0]]
    for row in rows[1:]:
        x, y = (float(v) for v in row.split(","))
        rho, theta = math.hypot(x, y), math.atan2(y, x)
        s = (theta - centre) * rho / 0.6  # a dent 1.2 mm wide and 0.05 mm deep
        if abs(s) < 1.0:
            rho += 0.05 * (0.5 + 0.5 * math.cos(math.pi * s))
        out.append(f"{rho * math.cos(theta)!r},{rho * math.sin(theta)!r}")
    plate = tmp_path / "dented.csv"
    plate.write_text("\n".join(out) + "\n")
    r = subprocess.run([EXE, "--profile", str(plate), "characteristic", "--report", str(tmp_path)],
                       capture_output=True, text=True, check=True)
    warnings = [line for line in r.stderr.splitlines() if "shallower than detent_min_depth" in line]
    assert len(warnings) == 1, r.stderr
    assert "the plate has 1 notch shallower" in warnings[0] and "that is not a gear (" in warnings[0]
    assert (tmp_path / "report.html").stat().st_size > 10_000


def test_a_recorded_run_is_reported_with_the_robot_it_ran_with_and_refuses_another_shifter(tmp_path):
    """rig.json records the robot's parameters the SSP run had (its parameter set and
    shiftrig.py's start values, the shifter's plate copied into the recording): `shift-robot
    report DIR` describes that shifter, not the shipped one, whoever runs it again wherever DIR
    is, and refuses a shifter or tolerance given beside them."""
    shifter = tmp_path / "stiff.toml"
    shifter.write_text(f'profile = "{ROOT / "resources" / "detent_profile.csv"}"\ndetent_k = 13500.0\ndetent_x0 = 0.0039\n')
    rec = tmp_path / "rec"
    subprocess.run([str(ROOT / "venv" / "bin" / "python"), str(ROOT / "scripts" / "shiftrig.py"), "--shifter",
                    str(shifter), "--no-limit-block", "--report", str(rec), "--out", str(tmp_path / "fig")],
                   capture_output=True, check=True, cwd=ROOT)
    import json
    robot = json.loads((rec / "rig.json").read_text())["robot_parameters"]
    assert robot["detent_k"] == 13500.0 and robot["limit_block_enabled"] is False
    first = (rec / "report.html").read_text()
    assert "<tr><td><code>detent_k</code></td><td class=\"v\">13500 N/m</td>" in first
    # the shifter's plate is one of the recording's files, which rig.json names
    assert robot["detent_profile"] == "plate/detent_profile.csv"
    assert (rec / "plate" / "detent_profile.csv").read_bytes() == (ROOT / "resources" / "detent_profile.csv").read_bytes()
    # the tool alone, later and elsewhere: the same report, and no warning for this shifter
    import shutil
    was, rec = rec, shutil.move(rec, tmp_path / "moved")
    again = subprocess.run([EXE, "report", str(rec)], capture_output=True, text=True, check=True)
    # the same report, but for the place it says the plate was read from
    assert (rec / "report.html").read_text() == first.replace(str(was), str(rec)) and again.stderr == ""
    # a recorded robot whose detent_R0 is not R in P: warned as every command warns
    kept = (rec / "rig.json").read_text()
    (rec / "rig.json").write_text(json.dumps(dict(json.loads(kept), robot_parameters=dict(robot, detent_R0=0.1))))
    r = subprocess.run([EXE, "report", str(rec)], capture_output=True, text=True)
    assert r.returncode == 0 and "warning: " in r.stderr and "detent_R0 = 100.0000 mm, but the ball centre in P" in r.stderr, r.stderr
    (rec / "rig.json").write_text(kept)
    for option in (["--shifter", str(ROOT / "resources" / "shifter.toml")], ["--rel-tol", "1e-6"]):
        r = subprocess.run([EXE, *option, "report", str(rec)], capture_output=True, text=True)
        assert r.returncode == 1 and f"{option[0]} cannot apply to `report {rec}`" in r.stderr, r.stderr
    # a parameter ShiftRobot does not have, or of the wrong type, is refused naming rig.json
    for bad, says in ((dict(robot, colour=1.0), "`colour` = 1.0 is not a parameter of ShiftRobot"),
                      (dict(robot, detent_k="stiff"), "`detent_k` = \"stiff\" is not a number")):
        (rec / "rig.json").write_text(json.dumps(dict(json.loads((rec / "rig.json").read_text()), robot_parameters=bad)))
        r = subprocess.run([EXE, "report", str(rec)], capture_output=True, text=True)
        assert r.returncode == 1 and f"{rec / 'rig.json'}: robot_parameters: {says}" in r.stderr, r.stderr


def parameter_tables(html):
    """The report's tables of the parameters the sequence ran with (robot's and controller's)."""
    text = html.read_text()
    return text[text.index("<h2>Shifter and robot parameters</h2>"):]


def test_the_same_run_natively_and_through_the_ssp_reports_the_same_robot_and_controller(tmp_path):
    """`rig --report` and `shiftrig.py --report` of one sequence (the SSP's limit block, the same
    push options): the report's parameter tables are the same, the robot in P's notch with the
    block, the controller with the push given; a recording's controller parameters are checked
    as the FMU checks them, and one without them says so."""
    import json
    import math
    push = ["--slider-speed", "30", "--overtravel", "3", "--release-torque", "0.2"]
    rec = tmp_path / "ssp"
    out = subprocess.run([str(ROOT / "venv" / "bin" / "python"), str(ROOT / "scripts" / "shiftrig.py"), *push,
                          "--step", "5e-4", "--report", str(rec), "--out", str(tmp_path / "fig")],
                         capture_output=True, text=True, check=True, cwd=ROOT).stdout
    recorded = json.loads((rec / "rig.json").read_text())
    assert recorded["controller_parameters"]["slider_speed"] == 0.03 and recorded["communication_step_s"] == 5e-4
    block = math.degrees(recorded["robot_parameters"]["limit_block_joint_angle"])
    native = tmp_path / "native"
    rig = subprocess.run([EXE, "rig", "--limit-joint-angle", repr(block), *push, "--step", "5e-4",
                          "--report", str(native)], capture_output=True, text=True, check=True).stdout
    rows = [line for line in out.splitlines() if re.match(r"^[PRNDS]->[PRNDS] ", line)]
    assert len(rows) == 4 and rows == [line for line in rig.splitlines() if re.match(r"^[PRNDS]->[PRNDS] ", line)]
    tables = parameter_tables(native / "report.html")
    assert parameter_tables(rec / "report.html") == tables
    assert "<tr><td><code>limit_block_enabled</code></td><td class=\"v\">true</td>" in tables
    assert "<tr><td><code>overtravel</code></td><td class=\"v\">3.0000 deg</td>" in tables
    assert "Communication step between controller and robot: 0.5 ms." in (rec / "report.html").read_text()
    # the native rig's JSON holds the same parameters, and `report` of it with the native CSV (and
    # the SSP's characteristic, which only the SSP records) gives the same tables again
    nat = tmp_path / "nat"
    nat.mkdir()
    args = ["rig", "--limit-joint-angle", repr(block), *push, "--step", "5e-4"]
    printed = subprocess.run([EXE, "--json", *args, "--csv", str(nat / "rig.csv")], capture_output=True, text=True,
                             check=True).stdout
    (nat / "rig.json").write_text(printed)
    printed = json.loads(printed)
    assert printed["controller_parameters"] == recorded["controller_parameters"]
    assert printed["communication_step_s"] == recorded["communication_step_s"]
    robot = recorded["robot_parameters"]
    assert printed["robot_parameters"].keys() == robot.keys()
    assert all(printed["robot_parameters"][k] == pytest.approx(v, rel=1e-15) for k, v in robot.items())
    shutil.copy(rec / "characteristic.csv", nat)
    subprocess.run([EXE, "report", str(nat)], capture_output=True, check=True)
    assert parameter_tables(nat / "report.html") == tables
    # a controller parameter RigController does not have, or one it would refuse, names rig.json
    for bad, says in ((dict(slider=1.0), "`slider` = 1.0 is not a parameter of RigController"),
                      (dict(overtravel=0.5), "overtravel = 0.5 rad (28.648 deg) must be below the smallest gap")):
        (rec / "rig.json").write_text(json.dumps(dict(recorded, controller_parameters=bad)))
        r = subprocess.run([EXE, "report", str(rec)], capture_output=True, text=True)
        assert r.returncode == 1 and f"{rec / 'rig.json'}: controller_parameters: {says}" in r.stderr, r.stderr
    (rec / "rig.json").write_text(json.dumps(dict(recorded, communication_step_s=-1.0)))
    r = subprocess.run([EXE, "report", str(rec)], capture_output=True, text=True)
    assert r.returncode == 1 and f"{rec / 'rig.json'}: communication_step_s = -1 is not a time above 0" in r.stderr, \
        r.stderr
    # a recording without them (an earlier shiftrig.py's) says so rather than guess
    (rec / "rig.json").write_text(json.dumps({k: v for k, v in recorded.items() if k != "controller_parameters"}))
    subprocess.run([EXE, "report", str(rec)], capture_output=True, check=True)
    assert "The recording does not name the controller's parameters" in (rec / "report.html").read_text()
