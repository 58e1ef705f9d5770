#!/usr/bin/env bash
# Runs every test of AeroelasticWing on a fresh Debian machine with a Rust toolchain:
# installs what the tests need (libclang for the `fmi` crate's bindgen step, a Python venv with
# fmpy), checks formatting, lints and the API docs, builds the FMUs, then runs the Rust and the
# Python tests, and last the FMUs' Windows and aarch64 Linux binaries under wine and qemu and the
# checks of the macOS ones (scripts/foreign-platforms.sh, which installs the cross toolchains).
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=common.sh
source scripts/common.sh

if ! ldconfig -p 2>/dev/null | grep -q 'libclang\(-[0-9.]*\)\?\.so'; then
  step "installing libclang-dev (bindgen in the fmi crate needs it)"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null
fi

venv=.venv
if [ ! -x "$venv/bin/python" ]; then
  step "creating the Python venv $venv"
  python3 -m venv "$venv"
fi
step "installing the Python requirements (fmpy, numpy, matplotlib, dask, pytest, python-control)"
"$venv/bin/python" -m pip install -q --disable-pip-version-check -r examples/requirements.txt

step "cargo fmt --check"
cargo fmt --all -- --check
step "cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings
step "cargo doc (every public item documented, no broken links)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps -q

step "building the FMUs (cargo build-fmu)"
cargo build-fmu

step "Rust tests (the ci profile: release without fat LTO, see Cargo.toml)"
cargo test --workspace --profile ci
step "valgrind memcheck over the packaged FMU (scripts/valgrind.sh)"
scripts/valgrind.sh
# Built and linked without the release profile's fat LTO (which took 6 minutes here): CI checks
# that they build; their numbers come from `cargo bench` on a quiet machine.
step "benchmarks build (dev profile)"
cargo build --workspace --benches

step "Python tests (fmpy)"
# The library's examples the tests run: under the ci profile too, already built.
export AEROELASTIC_CARGO_PROFILE=ci
AEROELASTIC_FMU="$PWD/target/fmu/2.0/AeroelasticWing.fmu" \
  AEROELASTIC_FMU3="$PWD/target/fmu/3.0/AeroelasticWing.fmu" \
  "$venv/bin/python" -m pytest tests/python -q

step "Windows, aarch64 Linux and macOS binaries (scripts/foreign-platforms.sh)"
scripts/foreign-platforms.sh
