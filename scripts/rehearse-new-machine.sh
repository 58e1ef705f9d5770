#!/usr/bin/env bash
# Rehearses the README's test command as a brand-new machine runs it: CI's `bash .ci/run` in a
# clean clone of HEAD, with an empty CARGO_HOME (no registry cache, no `cargo install`ed tool, no
# fmi-sim: only links to rustup's proxies), no venv and no target folder. A machine that has run
# the tests before hides a broken install step (it once hid one for months); this does not.
#
# What it cannot empty: the machine's rustup toolchains and targets (RUSTUP_HOME: there is no
# registry to fetch a toolchain from) and Debian's packages. The test command installs both when
# they are missing, with `rustup target add` and `apt-get install`.
#
# Usage: scripts/rehearse-new-machine.sh [FOLDER]   (default: a new folder under /tmp)
# Leaves FOLDER/rehearsal.log, prints the time of each step and exits with the run's status.
# On a brand-new machine of 2 cores it takes about an hour; delete FOLDER after (several GB).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d /tmp/aeroelastic-rehearsal.XXXXXX)}
mkdir -p "$work"
work=$(cd "$work" && pwd)
clone=$work/clone
cargo_home=$work/cargo-home
log=$work/rehearsal.log
rm -rf "$clone" "$cargo_home"

# rustup's proxies are one program that acts on the name it is called by.
rustup_exe=$(readlink -f "$(command -v rustup)")
rustup_home=$(rustup show home)
mkdir -p "$cargo_home/bin"
for proxy in cargo rustc rustdoc rustup rustfmt cargo-fmt cargo-clippy clippy-driver; do
  ln -s "$rustup_exe" "$cargo_home/bin/$proxy"
done
# PATH without the machine's cargo bin folder (where installed tools would be found) and with
# the empty one first, as rustup's installer sets it up on a new machine.
machine_cargo_bin=$(dirname "$(command -v rustup)")
path=$cargo_home/bin
IFS=: read -r -a dirs <<<"$PATH"
for dir in "${dirs[@]}"; do
  [ "$dir" = "$machine_cargo_bin" ] || [ "$dir" = "$HOME/.cargo/bin" ] || path+=":$dir"
done

git clone --quiet --no-hardlinks "$root" "$clone"
echo "rehearsal of $(git -C "$clone" log -1 --format='%h %s' | cut -c1-80)"
echo "in $work (log: $log)"

start=$(date +%s)
set +e
(cd "$clone" && env -u AEROELASTIC_T0 -u VIRTUAL_ENV -u CARGO_TARGET_DIR -u AEROELASTIC_CARGO_PROFILE \
  CI=true CARGO_HOME="$cargo_home" RUSTUP_HOME="$rustup_home" PATH="$path" bash .ci/run \
  </dev/null) >"$log" 2>&1
rc=$?
set -e
total=$(($(date +%s) - start))

# Each step's time: from its heading's clock (scripts/common.sh) to the next heading's.
echo
echo "step times (s):"
awk -v total="$total" '
  /^==> \[ *[0-9]+ s\]/ {
    t = $0; sub(/^==> \[ */, "", t); s = t + 0; sub(/^[0-9]+ s\] /, "", t)
    if (n) printf "%6d  %s\n", s - last, name
    n++; last = s; name = t
  }
  END { if (n) printf "%6d  %s\n", total - last, name }' "$log"
awk -v t="$total" -v rc="$rc" 'BEGIN { printf "\ntotal %d s (%.1f min), rc=%d\n", t, t / 60, rc }'
tail -3 "$log"
exit "$rc"
