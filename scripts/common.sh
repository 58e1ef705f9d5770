# Sourced by the scripts of scripts/: the helpers they all use.

# The time every step is counted from: set by the first script of a run (test-all.sh, or a
# script run alone) and inherited by the scripts it calls, so one log reads as one clock.
export AEROELASTIC_T0=${AEROELASTIC_T0:-$(date +%s)}

# A step's heading, with the seconds since the run began (scripts/rehearse-new-machine.sh
# sums a log's steps from them).
step() { printf '\n==> [%5d s] %s\n' "$(($(date +%s) - AEROELASTIC_T0))" "$*"; }

# Debian's apt-get as root, directly or through sudo.
as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}
