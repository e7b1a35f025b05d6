# Sourced by main.sh and test.sh after venv.sh: the cross-linker fmu-build uses for the FMUs'
# portable binaries. cargo-zigbuild (with PyPI's ziglang from the venv) links the Linux x86_64
# binaries against glibc 2.28 and builds the aarch64-linux ones; without it fmu-build builds the
# host's binaries alone, and says so.
rustup target add aarch64-unknown-linux-gnu >/dev/null 2>&1
command -v cargo-zigbuild >/dev/null || cargo install cargo-zigbuild --locked --quiet
