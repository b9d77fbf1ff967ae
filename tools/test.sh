#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the whole test suite.
# A skipped or not-run test fails the run (tools/ctest_strict.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh"
build_dir="${EYEHAND_BUILD_DIR:-$root/build}"
"$root/tools/ctest_strict.sh" "$build_dir" --timeout 900 "$@"
# The same suite under ASan + UBSan + LSan in a second tree: EYEHAND_SANITIZERS=1 runs
# it. Off by default until a clean run of the whole tree fits CI's time on two cores.
if [[ "${EYEHAND_SANITIZERS:-0}" != 0 ]]; then
  "$root/tools/test_sanitizers.sh" "$@"
fi
