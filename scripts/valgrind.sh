#!/usr/bin/env bash
# valgrind memcheck over the packaged FMI 2.0 wing FMU (issue 8): builds the C master
# scripts/valgrind/harness.c, extracts the FMU's binary and modelDescription, and runs the
# harness (1,000 instances, steps, FMU states saved, restored, serialized, deserialized and
# freed, refusals; Model Exchange instances of both versions driven through their events)
# under memcheck. Fails on any definite or indirect leak and on any invalid
# read or write.
#
# Needs the FMU: run `cargo build-fmu` first (done here when it is missing).
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=common.sh
source scripts/common.sh

if ! command -v valgrind >/dev/null; then
  echo "installing valgrind"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind >/dev/null
fi

fmu=target/fmu/2.0/AeroelasticWing.fmu
[ -f "$fmu" ] || cargo build-fmu --no-demo

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 -m zipfile -e "$fmu" "$work/fmu"
so="$work/fmu/binaries/linux64/AeroelasticWing.so"

# The GUID and the value references the harness uses, from the FMU's own modelDescription.
mapfile -t args < <(python3 - "$work/fmu/modelDescription.xml" <<'PY'
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
print(root.get("guid"))
for v in root.iter("ScalarVariable"):
    if v.get("name") in {"V_inf", "F_ext", "xi", "zeta", "y", "solver", "alpha_dot"}:
        print(f'{v.get("name")}={v.get("valueReference")}')
PY
)

cc -std=c11 -O1 -g -Wall -Wextra -Werror -o "$work/harness" scripts/valgrind/harness.c -ldl

valgrind --tool=memcheck --error-exitcode=99 --leak-check=full \
  --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect \
  --track-origins=yes "$work/harness" "$so" "${args[@]}"
