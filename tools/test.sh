#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the whole test suite.
# A skipped or not-run test fails the run: a test that cannot run is a broken test,
# not a pass (a test that may legitimately not apply checks why and returns instead).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh"
build_dir="${EYEHAND_BUILD_DIR:-$root/build}"
cd "$build_dir"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
ctest --output-on-failure --no-tests=error -j "$(nproc)" --timeout 900 "$@" 2>&1 | tee "$log" || status=$?
if grep -Eq '\*\*\*Skipped|\*\*\*Not Run|Not Run \(Disabled\)|\[  SKIPPED \]' "$log"; then
  echo "test.sh: skipped or disabled tests (each must run, or check why it does not apply):" >&2
  grep -E '\*\*\*Skipped|\*\*\*Not Run|Not Run \(Disabled\)' "$log" >&2 || true
  exit 1
fi
[[ "$status" == 0 ]] || exit "$status"
# The same suite under ASan + UBSan + LSan in a second tree: EYEHAND_SANITIZERS=1 runs
# it. Off by default until a clean run of the whole tree fits CI's time on two cores.
if [[ "${EYEHAND_SANITIZERS:-0}" != 0 ]]; then
  "$root/tools/test_sanitizers.sh" "$@"
fi
