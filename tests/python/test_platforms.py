"""The FMUs' binaries for other machines: every linux x86_64 binary loads on glibc 2.28 (RHEL 8,
Ubuntu 20.04), and the FMI 3.0 FMUs carry an aarch64-linux binary exporting every FMI 3.0
function, which runs the ND process under qemu-user to the lever angle of the x86_64 binary."""

import pathlib
import re
import shutil
import subprocess
import zipfile

import fmpy
import pytest

from conftest import ROOT

FMU = ROOT / "target" / "fmu"
ALL = sorted(FMU.glob("**/*.fmu"))
FMI3 = [FMU / "3.0" / "ShiftRobot.fmu", FMU / "3.0" / "RigController.fmu", FMU / "examples" / "3.0" / "BouncingBall.fmu"]
HEADERS = pathlib.Path(fmpy.__file__).parent / "c-code"
EM_AARCH64 = 183


def binaries(fmu, platform):
    with zipfile.ZipFile(fmu) as z:
        return {n: z.read(n) for n in z.namelist() if n.startswith(f"binaries/{platform}/")}


def glibc_versions(path):
    out = subprocess.run(["objdump", "-T", str(path)], check=True, capture_output=True, text=True).stdout
    return {tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", out)}


def exported(path, prefix):
    out = subprocess.run(["nm", "-D", "--defined-only", str(path)], check=True, capture_output=True, text=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.split()[-1].startswith(prefix)}


def test_every_fmu_is_found():
    assert len(ALL) == 6


@pytest.mark.parametrize("fmu", ALL, ids=[str(p.relative_to(FMU)) for p in ALL])
def test_no_linux_x86_64_binary_needs_a_glibc_newer_than_2_28(fmu, tmp_path):
    platform = "x86_64-linux" if fmu.parent.name == "3.0" else "linux64"
    found = binaries(fmu, platform)
    assert len(found) == 1
    for name, data in found.items():
        so = tmp_path / pathlib.Path(name).name
        so.write_bytes(data)
        versions = glibc_versions(so)
        assert versions, "the binary names its glibc versions"
        assert max(versions) <= (2, 28), f"{name} needs GLIBC_{'.'.join(map(str, max(versions)))}"


@pytest.mark.parametrize("fmu", FMI3, ids=[p.stem for p in FMI3])
def test_the_fmi3_fmus_carry_an_aarch64_linux_binary_exporting_every_fmi3_function(fmu, tmp_path):
    md = fmpy.read_model_description(str(fmu))
    ident = md.coSimulation.modelIdentifier
    arm = binaries(fmu, "aarch64-linux")
    assert list(arm) == [f"binaries/aarch64-linux/{ident}.so"]
    data = arm[f"binaries/aarch64-linux/{ident}.so"]
    assert data[:4] == b"\x7fELF" and int.from_bytes(data[18:20], "little") == EM_AARCH64
    (tmp_path / "arm.so").write_bytes(data)
    (tmp_path / "x86.so").write_bytes(binaries(fmu, "x86_64-linux")[f"binaries/x86_64-linux/{ident}.so"])
    # every function the FMI 3.0 header names
    functions = set(re.findall(r"#define (fmi3[A-Za-z0-9]+)\s+fmi3FullName", (HEADERS / "fmi3Functions.h").read_text()))
    arm_exports = exported(tmp_path / "arm.so", "fmi3")
    assert len(functions) > 70 and functions <= arm_exports, sorted(functions - arm_exports)
    assert arm_exports == exported(tmp_path / "x86.so", "fmi3")
    assert max(glibc_versions(tmp_path / "arm.so")) <= (2, 28)


def run_nd(fmu, platform, cc, runner, tmp_path):
    """Compile fmu-build/tests/c/nd_fmi3.c with `cc` against `platform`'s binary and run it."""
    unz = tmp_path / platform
    shutil.unpack_archive(str(fmu), str(unz), "zip")
    md = fmpy.read_model_description(str(fmu))
    lib = unz / "binaries" / platform
    exe = tmp_path / f"nd_{platform}"
    subprocess.run([cc, "-O1", "-o", str(exe), str(ROOT / "fmu-build/tests/c/nd_fmi3.c"), f"-I{HEADERS}",
                    str(lib / "ShiftRobot.so"), f"-Wl,-rpath,{lib}"], check=True)
    out = subprocess.run(runner + [str(exe), md.instantiationToken, str(unz / "resources") + "/"],
                         check=True, capture_output=True, text=True).stdout
    gear, settled, phi1 = out.split()[-3:]
    return int(gear), settled == "1", float(phi1)


def test_the_aarch64_binary_runs_nd_under_qemu_to_the_x86_64_binarys_lever_angle(tmp_path):
    for tool in ("qemu-aarch64", "aarch64-linux-gnu-gcc"):
        assert shutil.which(tool), f"{tool} is missing: Debian's qemu-user and gcc-aarch64-linux-gnu"
    fmu = FMU / "3.0" / "ShiftRobot.fmu"
    x86 = run_nd(fmu, "x86_64-linux", "cc", [], tmp_path)
    arm = run_nd(fmu, "aarch64-linux", "aarch64-linux-gnu-gcc", ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"],
                 tmp_path)
    # docs/model.md section 8: with the robot, ND slides past D into S
    assert x86[:2] == arm[:2] == (4, True)
    assert abs(arm[2] - x86[2]) < 1e-8


def test_the_command_line_tool_the_main_job_builds_maps_no_shared_library():
    """scripts/build_cli.sh (the main job's and this suite's build of target/release/shift-robot)
    links the tool statically at a fixed address: no program interpreter, no needed library, not
    position-independent, and it runs."""
    exe = ROOT / "target" / "release" / "shift-robot"
    headers = subprocess.run(["readelf", "-lW", str(exe)], check=True, capture_output=True, text=True).stdout
    assert "INTERP" not in headers, headers
    # linked at a fixed address: no relocation of itself at start
    elf = subprocess.run(["readelf", "-hW", str(exe)], check=True, capture_output=True, text=True).stdout
    assert "EXEC (Executable file)" in elf, elf
    dynamic = subprocess.run(["readelf", "-dW", str(exe)], check=True, capture_output=True, text=True).stdout
    assert "(NEEDED)" not in dynamic, dynamic
    out = subprocess.run([str(exe), "--version"], check=True, capture_output=True, text=True).stdout
    assert out.startswith("shift-robot "), out
