#!/usr/bin/env bash
# Installs what `cargo build-fmu --all-platforms` and the tests of the foreign binaries
# (scripts/foreign-platforms.sh) need, from the package registries only:
#   - the Rust standard libraries of the four other targets (rustup);
#   - Debian's mingw-w64 (the Windows linker), gcc-aarch64-linux-gnu with libc6-dev-arm64-cross
#     (the aarch64 Linux linker and C library), wine64 and qemu-user (to run those binaries),
#     llvm (its Mach-O tools check the macOS binaries);
#   - for macOS and Linux: the zig toolchain (PyPI's `ziglang`, which carries macOS's libSystem
#     stubs and glibc's of every version) in the project's venv, and cargo-zigbuild (crates.io),
#     which links with it: the packager links the Linux FMUs against glibc 2.17 that way;
#   - rust-fmi's fmi-sim (crates.io) for x86-64 Linux, Windows and aarch64 Linux, the
#     independent master of scripts/foreign-platforms.sh (scripts/fmi-sim.env).
# Idempotent: what is there already is not installed again.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=common.sh
source scripts/common.sh

targets=(x86_64-pc-windows-gnu aarch64-unknown-linux-gnu x86_64-apple-darwin aarch64-apple-darwin)
installed=$(rustup target list --installed)
missing=()
for t in "${targets[@]}"; do
  grep -qx "$t" <<<"$installed" || missing+=("$t")
done
if [ ${#missing[@]} -gt 0 ]; then
  step "rustup target add ${missing[*]}"
  rustup target add "${missing[@]}"
fi

packages=()
command -v x86_64-w64-mingw32-gcc >/dev/null || packages+=(mingw-w64)
command -v aarch64-linux-gnu-gcc >/dev/null || packages+=(gcc-aarch64-linux-gnu)
[ -e /usr/aarch64-linux-gnu/lib/libc.so.6 ] || packages+=(libc6-dev-arm64-cross)
command -v wine64 >/dev/null || [ -x /usr/lib/wine/wine64 ] || packages+=(wine64)
command -v qemu-aarch64 >/dev/null || packages+=(qemu-user)
# LLVM's lipo, nm and objdump read Mach-O: the macOS binaries' independent checks.
compgen -G '/usr/bin/llvm-lipo*' >/dev/null || packages+=(llvm)
if [ ${#packages[@]} -gt 0 ]; then
  step "apt-get install ${packages[*]}"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${packages[@]}" >/dev/null
fi

venv=.venv
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
if ! "$venv/bin/python" -c 'import ziglang' 2>/dev/null; then
  step "pip install ziglang (the zig toolchain, for macOS and glibc 2.17)"
  "$venv/bin/python" -m pip install -q --disable-pip-version-check 'ziglang==0.17.1'
fi
# shellcheck source=fmi-sim.env
source scripts/fmi-sim.env
if ! command -v cargo-zigbuild >/dev/null; then
  step "cargo install cargo-zigbuild"
  cargo_install --locked cargo-zigbuild --version 0.25.0
fi

# The install step itself, proved on every run whether the masters are here already or not (a
# machine that has them would otherwise hide a broken step, as it once did): a crate with no
# dependencies, installed outside the workspace for every target exactly as fmi-sim is below.
# It takes seconds, and fails where the fmi-sim build would fail after many minutes.
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
cargo new --quiet --vcs none --bin "$probe/install-probe"
for target in "${fmi_sim_targets[@]}"; do
  step "cargo install (a probe crate) --target $target"
  masters_build cargo_install --quiet --offline --path "$probe/install-probe" --target "$target" \
    --root "$probe/$target"
done

# The three builds share one target folder, so what they have in common (the build scripts,
# bindgen, the proc macros, which run on the host) is compiled once; it is removed after.
shared_build=$fmi_sim_root/build
for target in "${fmi_sim_targets[@]}"; do
  [ -x "$(fmi_sim_exe "$target")" ] && continue
  step "cargo install fmi-sim $fmi_sim_version --target $target"
  CARGO_TARGET_DIR=$shared_build masters_build cargo_install --quiet fmi-sim \
    --version "$fmi_sim_version" --locked --no-default-features --features fmi2,fmi3,cs \
    --target "$target" --root "$fmi_sim_root/$target"
done
rm -rf "$shared_build"
