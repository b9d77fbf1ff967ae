#!/usr/bin/env bash
# ctest_strict.sh BUILD_DIR [CTEST ARGS...]: runs the suite of BUILD_DIR and fails when a
# test fails, is skipped or is disabled: a test that cannot run is a broken test, not a
# pass (a test that may legitimately not apply checks why and returns instead).
set -euo pipefail
build_dir="$1"
shift
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error -j "$(nproc)" "$@" 2>&1 | tee "$log" || status=$?
if grep -Eq '\*\*\*Skipped|\*\*\*Not Run|Not Run \(Disabled\)|\[  SKIPPED \]' "$log"; then
  echo "ctest_strict.sh: skipped or disabled tests (each must run, or check why it does not apply):" >&2
  grep -E '\*\*\*Skipped|\*\*\*Not Run|Not Run \(Disabled\)' "$log" >&2 || true
  exit 1
fi
exit "$status"
