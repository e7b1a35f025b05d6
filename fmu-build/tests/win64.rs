//! The win64 DLL runs: a MinGW-built C harness loads it under wine (Debian's wine64) and runs
//! the paper's eight processes; the same harness built for Linux runs the linux64 library. The
//! outcomes are the same (gears, skips, impacts) and the numbers agree to 1e-8: the two C
//! runtimes' `sin`/`atan2` differ in the last bit, so the runs are close, not bit-identical.
//!
//! Debian's Wine 8 has no `bcryptprimitives.dll`, from which Rust's standard library imports
//! `ProcessPrng` (Windows 10 and later have it); the test builds a small shim that forwards to
//! `RtlGenRandom` and puts it beside the DLL. Needs `x86_64-pc-windows-gnu`, MinGW and wine64:
//! `scripts/test.sh` installs them and runs this test (`--ignored`) after `fmu-build --win64`.

#[path = "../../tests/scratch/mod.rs"]
mod scratch;
use scratch::scratch;
use std::path::{Path, PathBuf};
use std::process::Command;

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{cmd:?}: exit {:?}\n{text}\n{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    text
}

/// `name -> (gear, skip, limit hits, lock hits, phi1, settle)` from the harness's lines.
fn outcomes(text: &str) -> Vec<(String, [i64; 4], f64, f64)> {
    text.lines()
        .filter(|l| l.contains(" robot="))
        .map(|l| {
            let mut it = l.split_whitespace();
            let name = format!("{} {}", it.next().unwrap(), it.next().unwrap());
            let kv: Vec<(&str, &str)> = it.map(|p| p.split_once('=').unwrap()).collect();
            let get = |k: &str| kv.iter().find(|(a, _)| *a == k).unwrap().1;
            let ints = ["gear", "skip", "limit_hits", "lock_hits"].map(|k| get(k).parse().unwrap());
            (
                name,
                ints,
                get("phi1").parse().unwrap(),
                get("settle").parse().unwrap(),
            )
        })
        .collect()
}

#[test]
#[ignore = "needs the win64 DLL, MinGW and wine64; scripts/test.sh runs it"]
fn win64_dll_under_wine_gives_the_linux64_outcomes_of_the_paper_table() {
    let root = fmu_build::workspace_root();
    let dll = fmu_build::binary_path(&root, "ShiftRobot", fmu_build::Platform::Win64);
    let so = fmu_build::binary_path(&root, "ShiftRobot", fmu_build::Platform::Linux64);
    assert!(
        dll.exists(),
        "{} is missing: cargo run --release -p fmu-build -- --win64",
        dll.display()
    );
    let dir = scratch("win64");
    fmu_build::generate_header(&root, &dir.join("fmi2_exports.h")).unwrap();
    let src = root.join("fmu-build/tests/c/paper.c");
    let guid = shift_robot::fmi2::xml::guid::<shift_robot::model::ShiftRobot>();
    let resources = root.join("resources");

    // linux64
    let linux = dir.join("paper");
    run(Command::new("cc")
        .args(["-std=c99", "-O2", "-Wall", "-Werror", "-o"])
        .arg(&linux)
        .arg(&src)
        .arg(format!("-I{}", dir.display()))
        .arg("-ldl"));
    let a = run(Command::new(&linux)
        .arg(&so)
        .arg(&guid)
        .arg(format!("file://{}", resources.display())));

    // win64 under wine
    let mingw = "x86_64-w64-mingw32-gcc";
    let exe = dir.join("paper.exe");
    run(Command::new(mingw)
        .args(["-std=c99", "-O2", "-Wall", "-Werror", "-static", "-o"])
        .arg(&exe)
        .arg(&src)
        .arg(format!("-I{}", dir.display())));
    run(Command::new(mingw)
        .args(["-shared", "-O2", "-o"])
        .arg(dir.join("bcryptprimitives.dll"))
        .arg(root.join("fmu-build/tests/win64/bcryptprimitives.c"))
        .arg("-ladvapi32"));
    std::fs::copy(&dll, dir.join("ShiftRobot.dll")).unwrap();
    let prefix = dir.join("wineprefix");
    let b = run(Command::new(wine())
        .arg(&exe)
        .arg("ShiftRobot.dll")
        .arg(&guid)
        .arg(format!("file:///Z:{}", resources.display()))
        .current_dir(&dir)
        .env("WINEPREFIX", &prefix)
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml="));

    let (a, b) = (outcomes(&a), outcomes(&b));
    assert_eq!(a.len(), 8, "linux64: {a:?}");
    assert_eq!(b.len(), 8, "win64: {b:?}");
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((&x.0, x.1), (&y.0, y.1), "gear, skip and impacts");
        assert!(
            (x.2 - y.2).abs() < 1e-8,
            "{}: phi1 {} against {}",
            x.0,
            x.2,
            y.2
        );
        assert!(
            (x.3 - y.3).abs() < 1e-8,
            "{}: settle {} against {}",
            x.0,
            x.3,
            y.3
        );
    }
    // the ND gear-skip with the robot, on both
    assert!(b
        .iter()
        .any(|r| r.0 == "ND robot=1" && r.1[0] == 4 && r.1[1] == 1));
}

fn wine() -> PathBuf {
    for p in ["/usr/bin/wine64", "/usr/lib/wine/wine64", "/usr/bin/wine"] {
        if Path::new(p).exists() {
            return PathBuf::from(p);
        }
    }
    panic!("wine64 is not installed (apt-get install wine64)");
}
