#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the whole test suite.
# A skipped or not-run test fails the run (tools/ctest_strict.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh"
build_dir="${EYEHAND_BUILD_DIR:-$root/build}"
"$root/tools/ctest_strict.sh" "$build_dir" --timeout 900 "$@"
# The same suite under ASan + UBSan + LSan in a second tree (build-sanitize/):
# EYEHAND_SANITIZERS=1 runs it, as CI does (.ci/run). It doubles the time of a run, so a
# developer's default run leaves it out.
if [[ "${EYEHAND_SANITIZERS:-0}" != 0 ]]; then
  "$root/tools/test_sanitizers.sh" "$@"
fi
