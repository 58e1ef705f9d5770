#!/usr/bin/env bash
# The FMUs' binaries for other platforms than x86-64 Linux, run where they can be run here and
# compared bit for bit with the x86-64 Linux run (issue 14):
#   - x86-64 Windows under wine (Debian's wine64), aarch64 Linux under qemu-user;
#   - two masters each: rust-fmi's fmi-sim (crates.io, installed by install-toolchains.sh; a
#     master this project did not write),
#     on the paper's Fig. 8 case through FMI 2.0 and FMI 3.0, and our examples/closed_loop.rs,
#     on the closed loop tunnel -> wing -> controller, through FMI 2.0 and FMI 3.0;
#   - every master is built for the platform it runs on and loads the packaged archives of
#     `cargo build-fmu --all-platforms`, so each run opens the folder its importer picks
#     (win64 / x86_64-windows, aarch64-linux; see the README's table).
# Both masters print every f64 as the shortest decimal that reads back as the same number, so
# equal files mean bitwise-equal outputs. The macOS binaries cannot run here: build-fmu checks
# each Mach-O file instead (architectures, exports, imports, install name, minimum macOS).
#
# Usage: scripts/foreign-platforms.sh   (installs its toolchains: scripts/install-toolchains.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=common.sh
source scripts/common.sh
root=$PWD

scripts/install-toolchains.sh
export PATH="$root/.venv/bin:$PATH"

step "cargo build-fmu --release (every platform, and the release's archives)"
out=$root/target/foreign-platforms
release=$out/release
rm -rf "$release"
cargo build-fmu --release "$release" --no-demo
(cd "$release" && sha256sum --quiet -c SHA256SUMS)
# The FMI 2.0 importers open linux64 on aarch64 Linux too: they get the release's variant
# (README, "Platforms"), laid out as target/fmu for closed_loop's --fmu-dir.
aarch64_fmi2=$out/aarch64-linux-fmi2
mkdir -p "$aarch64_fmi2/2.0"
for variant in "$release"/*-fmi2-aarch64-linux.fmu; do
  model=$(basename "$variant")
  cp "$variant" "$aarch64_fmi2/2.0/${model%%-*}.fmu"
done

# shellcheck source=fmi-sim.env
source scripts/fmi-sim.env

host=x86_64-unknown-linux-gnu
targets=("$host" x86_64-pc-windows-gnu aarch64-unknown-linux-gnu)
tools=$root/target/tools

# The masters' profile (fmi-sim.env) in a target folder of their own, which leaves the FMUs'
# builds under target/<triple>/release alone.
masters() { CARGO_TARGET_DIR=$tools masters_build "$@"; }
# The host's reference run under $AEROELASTIC_CARGO_PROFILE when set (test-all.sh sets ci, whose
# examples `cargo test` has built), else release; its folder is the profile's name.
host_profile=${AEROELASTIC_CARGO_PROFILE:-release}
for target in "${targets[@]}"; do
  step "examples/closed_loop.rs for $target"
  if [ "$target" = "$host" ]; then
    cargo build --quiet --profile "$host_profile" --example closed_loop
  else
    # The same source as a binary of its own (masters/), built with the fmi crate alone.
    masters cargo build --quiet --release -p closed-loop-master --target "$target"
  fi
done

# Windows 10 and 11 have bcryptprimitives.dll; wine 8 does not. Put the stand-in beside the
# executables, where Windows looks first for the DLLs of a process and of what it loads.
x86_64-w64-mingw32-gcc -O2 -Wall -Wextra -Werror -shared -o "$out/bcryptprimitives.dll" \
  support/bcryptprimitives.c -lbcrypt
cp "$out/bcryptprimitives.dll" "$(dirname "$(fmi_sim_exe x86_64-pc-windows-gnu)")/"
cp "$out/bcryptprimitives.dll" "$tools/x86_64-pc-windows-gnu/release/"

export WINEPREFIX=$out/wine WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
wine=$(command -v wine64 || echo /usr/lib/wine/wine64)
if [ ! -d "$WINEPREFIX" ]; then
  step "a wine prefix"
  "$wine" wineboot --init >/dev/null 2>&1 || true
fi

# How to run a binary of each target here.
run_on() {
  local target=$1
  shift
  case $target in
    "$host") "$@" ;;
    x86_64-pc-windows-gnu) "$wine" "$@" ;;
    aarch64-unknown-linux-gnu) qemu-aarch64 -L /usr/aarch64-linux-gnu "$@" ;;
  esac
}
closed_loop() {
  local dir=$tools/$1/release
  [ "$1" = "$host" ] && dir=target/$host_profile/examples
  echo "$dir/closed_loop$([ "$1" = x86_64-pc-windows-gnu ] && echo .exe)"
}

# The folder of the archives a master on `target` loads for FMI `version`.
fmu_dir() {
  if [ "$1" = aarch64-unknown-linux-gnu ] && [ "$2" = 2.0 ]; then
    echo "$aarch64_fmi2"
  else
    echo target/fmu
  fi
}
# The paper's Fig. 8 case: xi = 0.09, zeta = 50, 15 m/s, 10 s in 1 ms steps, every step kept.
fig8() {
  local target=$1 version=$2 csv=$3
  run_on "$target" "$(fmi_sim_exe "$target")" \
    --model "$(fmu_dir "$target" "$version")/$version/AeroelasticWing.fmu" \
    -o "$csv" co-simulation -n 0 --step 0.001 -s 0 -f 10 \
    --init-values xi=0.09 --init-values zeta=50 --init-values V_inf=15 >"${csv%.csv}.log" 2>&1 ||
    { tail -5 "${csv%.csv}.log"; return 1; }
}
# The closed loop's outputs after every step, then the wing's calculated parameters (its
# linear analysis at initialization: frequencies, flutter and divergence speeds).
loop_run() {
  local target=$1 version=$2 csv=$3
  run_on "$target" "$(closed_loop "$target")" --fmi "${version%%.*}" \
    --fmu-dir "$(fmu_dir "$target" "$version")" --calculated "${csv%.csv}.calculated" >"$csv" &&
    cat "${csv%.csv}.calculated" >>"$csv"
}

passed=0
failed=0
for case in fig8 loop_run; do
  for version in 2.0 3.0; do
    reference=$out/$case-fmi$version-x86_64-linux.csv
    step "$case FMI $version on x86_64-linux (the reference)"
    $case "$host" "$version" "$reference"
    rows=$(wc -l <"$reference")
    if [ "$rows" -lt 10000 ]; then
      echo "FAIL: the reference has $rows rows"
      failed=$((failed + 1))
      continue
    fi
    for target in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu; do
      csv=$out/$case-fmi$version-$target.csv
      step "$case FMI $version on $target"
      if ! $case "$target" "$version" "$csv"; then
        echo "FAIL: the run on $target failed"
        failed=$((failed + 1))
      elif cmp -s "$reference" "$csv"; then
        echo "ok: $rows rows, bitwise equal to x86_64-linux"
        passed=$((passed + 1))
      else
        echo "FAIL: differs from x86_64-linux:"
        diff "$reference" "$csv" | head -5
        failed=$((failed + 1))
      fi
    done
  done
done

step "fmpy validates every archive of the release"
validated=$("$root/.venv/bin/python" - "$release"/*.fmu <<'PY'
import sys
from fmpy import supported_platforms
from fmpy.validation import validate_fmu

failed = 0
for path in sys.argv[1:]:
    problems = validate_fmu(path)
    name = path.rsplit("/", 1)[-1]
    verdict = "FAIL" if problems else "ok"
    print(f"{verdict}: {name}: {len(problems)} problems; fmpy sees {supported_platforms(path)}", file=sys.stderr)
    for problem in problems:
        print(f"    {problem}", file=sys.stderr)
    failed += bool(problems)
print(len(sys.argv) - 1 - failed, failed)
PY
)
read -r ok bad <<<"${validated:-0 1}"
passed=$((passed + ok))
failed=$((failed + bad))

# macOS: not run, read with LLVM's Mach-O tools (independent of the packager's own checks).
llvm_tool() { compgen -G "/usr/bin/$1*" | sort -V | tail -1; }
lipo=$(llvm_tool llvm-lipo) nm=$(llvm_tool llvm-nm) objdump=$(llvm_tool llvm-objdump)
check_dylib() {
  local dylib=$1 archs=$2 functions=$3 label=$4 problems=()
  local found
  found=$("$lipo" -archs "$dylib" | xargs)
  [ "$found" = "$archs" ] || problems+=("architectures '$found', not '$archs'")
  for arch in $archs; do
    local exported
    exported=$("$nm" --extern-only --defined-only --arch="$arch" "$dylib" | grep -c ' T _fmi[23]' || true)
    [ "$exported" -eq "$functions" ] ||
      problems+=("$arch exports $exported FMI functions, not $functions")
    local used
    used=$("$objdump" --macho --arch="$arch" --dylibs-used "$dylib" | tail -n +2 | awk '{print $1}' |
      grep -v '^@rpath/' | sort -u | tr '\n' ' ')
    [ "$used" = "/usr/lib/libSystem.B.dylib " ] || problems+=("$arch links '$used'")
    local id
    id=$("$objdump" --macho --arch="$arch" --dylib-id "$dylib" | tail -n 1)
    [[ $id == @rpath/* ]] || problems+=("$arch install name '$id'")
    local minos want=11.0
    [ "$arch" = x86_64 ] && want=10.12
    minos=$("$objdump" --macho --arch="$arch" --private-headers "$dylib" | awk '/LC_BUILD_VERSION|LC_VERSION_MIN_MACOSX/ {b=1} b && ($1=="minos" || $1=="version") {print $2; exit}')
    [ "$minos" = "$want" ] || problems+=("$arch needs macOS '$minos', not $want")
  done
  if [ ${#problems[@]} -eq 0 ]; then
    echo "ok: $label: $archs, $functions FMI functions, libSystem only, @rpath install name"
    passed=$((passed + 1))
  else
    echo "FAIL: $label: ${problems[*]}"
    failed=$((failed + 1))
  fi
}
step "macOS binaries (built and checked, not run)"
unpacked=$out/unpacked
for fmu in target/fmu/2.0/*.fmu target/fmu/3.0/*.fmu; do
  version=$(basename "$(dirname "$fmu")")
  model=$(basename "$fmu" .fmu)
  dir=$unpacked/$version/$model
  rm -rf "$dir" && mkdir -p "$dir" && (cd "$dir" && unzip -q "$root/$fmu")
  # As many FMI functions as the Linux binary exports.
  functions=$(nm -D --defined-only "$dir/binaries/$([ "$version" = 2.0 ] && echo linux64 || echo x86_64-linux)/$model.so" |
    grep -c ' T fmi[23]')
  if [ "$version" = 2.0 ]; then
    check_dylib "$dir/binaries/darwin64/$model.dylib" "x86_64 arm64" "$functions" "$model FMI 2.0 darwin64"
    check_dylib "$dir/binaries/aarch64-darwin/$model.dylib" arm64 "$functions" "$model FMI 2.0 aarch64-darwin"
  else
    check_dylib "$dir/binaries/x86_64-darwin/$model.dylib" x86_64 "$functions" "$model FMI 3.0 x86_64-darwin"
    check_dylib "$dir/binaries/aarch64-darwin/$model.dylib" arm64 "$functions" "$model FMI 3.0 aarch64-darwin"
  fi
done

printf '\nplatforms: %d passed, %d failed\n' "$passed" "$failed"
[ "$failed" -eq 0 ]
