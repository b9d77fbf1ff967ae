#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds, and runs the main job on the
# built-in simulated rig: the first paper's experiments (quick sizes) and the second
# paper's pointing experiment, each writing a report with figures.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh"
build_dir="${EYEHAND_BUILD_DIR:-$root/build}"
out="${EYEHAND_DEMO_OUT:-$root/out/demo}"
eyehand="$build_dir/bin/eyehand"
rig="$root/assets/rigs/sim.yaml"

echo "eyehand: the two-stage Hebbian experiments (quick) on $rig"
# --force: the demo's own folders are redone on every run (other folders are refused
# when not empty, see docs/reliability.md).
"$eyehand" reproduce --rig "$rig" --quick --force --out "$out/hebbian"
if "$eyehand" pointing --help >/dev/null 2>&1; then
  echo "eyehand: pointing without depth (quick) on $rig"
  "$eyehand" pointing reproduce --rig "$rig" --quick --force --out "$out/pointing"
fi
echo
echo "Reports:"
echo "  $out/hebbian/report.md"
[[ -f "$out/pointing/report.md" ]] && echo "  $out/pointing/report.md"
exit 0
