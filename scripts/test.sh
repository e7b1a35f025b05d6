#!/usr/bin/env bash
# All the tests: formatting, lints, docs, the FMUs and the SSP, Rust unit and integration tests
# (the C ABI through the built cdylib, under valgrind and fuzzed, Model Exchange with an
# independent driver, the rig, the rust-fmi importer), and the packed FMUs and the SSP in fmpy,
# libcosim, fmutool and pythonfmu, against the native rig and the independent Python
# reference, with the README's examples. Installs what it needs on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
rustup component add rustfmt clippy >/dev/null 2>&1 || true
# libclang for the bindgen of the `fmi` importer crate (tests/rust-fmi); valgrind for the
# memcheck of the C ABI (fmu-build/tests/c_abi.rs); qemu-user and the aarch64 C compiler for
# the aarch64 binary's test (tests/python/test_platforms.py); Debian's chromium renders the HTML
# test report headless (tests/python/test_report.py). libtbb12 (Ecos) comes with the venv.
if ! ls /usr/lib/llvm-*/lib/libclang.so* >/dev/null 2>&1 || ! command -v valgrind >/dev/null || \
   ! command -v qemu-aarch64 >/dev/null || ! command -v aarch64-linux-gnu-gcc >/dev/null || \
   ! command -v chromium >/dev/null; then
    apt-get update -qq && apt-get install -y -qq libclang-dev valgrind qemu-user gcc-aarch64-linux-gnu chromium >/dev/null
fi
source scripts/venv.sh
source scripts/cross.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
# The FMUs and the SSP first (the importer tests load them), with win64 binaries too when the
# cross toolchain can be installed here; then wine64 (Debian's) runs the win64 DLL.
# the vehicle of ShiftInVehicle.ssp, from another exporter (PythonFMU): fmu-build packs it
pythonfmu build -f scripts/vehicle/car.py -d target/vehicle >/dev/null
win64=no
if rustup target add x86_64-pc-windows-gnu >/dev/null 2>&1 && \
   { command -v x86_64-w64-mingw32-gcc >/dev/null || \
     { apt-get update -qq && apt-get install -y -qq gcc-mingw-w64-x86-64 >/dev/null; }; } 2>/dev/null; then
    win64=yes
    cargo run --release -p fmu-build -- --win64 --vehicle target/vehicle/Car.fmu
else
    echo "win64 cross toolchain unavailable: building the linux64 FMUs only"
    cargo run --release -p fmu-build -- --vehicle target/vehicle/Car.fmu
fi
cargo test --release --workspace
if [ "$win64" = yes ]; then
    if ! [ -x /usr/lib/wine/wine64 ]; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq wine64 >/dev/null
    fi
    cargo test --release -p fmu-build --test win64 -- --ignored
fi
# cargo fuzz (nightly) on the FMU-state deserializer, the plate-profile parser and the parsers of
# the other files a user writes (seeded with the shipped studies and spec), 30 s each
if rustup toolchain install nightly --profile minimal >/dev/null 2>&1 && \
   { command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked --quiet; }; then
    (cd fuzz && for t in deserialize_state profile_csv user_files; do
        mkdir -p "corpus/$t"
        seeds=()
        [ "$t" = user_files ] && seeds=(../studies ../specs)
        cargo +nightly fuzz run "$t" "corpus/$t" "${seeds[@]}" -- -max_total_time=30 2>&1 | tail -n 1
        test "${PIPESTATUS[0]}" -eq 0
    done)
else
    echo "nightly toolchain unavailable: the cargo fuzz targets are not run"
fi
# the Python half runs the command-line tool as the main job builds it: statically linked
bash scripts/build_cli.sh
python -m pytest
