#!/usr/bin/env bash
# ctest_strict.sh BUILD_DIR [CTEST ARGS...]: runs the suite of BUILD_DIR and fails when a
# test fails, is skipped or is disabled: a test that cannot run is a broken test, not a
# pass (a test that may legitimately not apply checks why and returns instead).
#
# One failure is not the test's: LeakSanitizer's stop-the-world tracer sometimes crashes
# at process exit ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal
# error", google/sanitizers#1353, open), after the test itself passed and before any leak
# is looked at. Tests that failed only so (their own output passed, no sanitizer report)
# run once more, and that second run decides; a leak report or a failed assertion is
# never rerun. The rerun tests are written to BUILD_DIR/ctest_reruns.txt (empty when none)
# and printed. EYEHAND_PREVIOUS_RERUNS may name the previous run's list (CI keeps it): a
# test rerun in both runs fails, since a crash that repeats is no longer the tracer's luck.
set -euo pipefail
build_dir="$1"
shift
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
reruns="$build_dir/ctest_reruns.txt"
: > "$reruns"
status=0
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error -j "$(nproc)" "$@" 2>&1 | tee "$log" || status=$?
if [[ $status -ne 0 ]] && python3 - "$build_dir/Testing/Temporary/LastTest.log" <<'PY'
import re, sys
text = open(sys.argv[1], errors="replace").read()
# One section per test: from "N/M Testing: NAME" to its "Test Passed." / "Test Failed.".
failed = [s for s in re.split(r"\n(?=\d+/\d+ Testing: )", text) if "\nTest Failed." in s]
def tracer_crash_only(s):
    return ("Tracer caught signal" in s and "LeakSanitizer has encountered a fatal error" in s
            and "[  PASSED  ]" in s and "[  FAILED  ]" not in s
            and not re.search(r"ERROR: (AddressSanitizer|LeakSanitizer: detected)|runtime error:", s))
sys.exit(0 if failed and all(tracer_crash_only(s) for s in failed) else 1)
PY
then
  sed -nE 's/^\s+[0-9]+ - ([^ ]+) .*/\1/p' "$log" | sort -u > "$reruns"
  echo "ctest_strict.sh: these failed only by LeakSanitizer's tracer crashing at exit (google/sanitizers#1353); running them once more (listed in $reruns):" >&2
  cat "$reruns" >&2
  status=0
  ctest --test-dir "$build_dir" --output-on-failure --rerun-failed -j "$(nproc)" "$@" 2>&1 | tee -a "$log" || status=$?
  if [[ -n "${EYEHAND_PREVIOUS_RERUNS:-}" && -f "$EYEHAND_PREVIOUS_RERUNS" ]]; then
    again="$(sort -u "$EYEHAND_PREVIOUS_RERUNS" | comm -12 - "$reruns")"
    if [[ -n "$again" ]]; then
      echo "ctest_strict.sh: rerun in the previous run too ($EYEHAND_PREVIOUS_RERUNS), so failed:" >&2
      echo "$again" >&2
      status=1
    fi
  fi
fi
if grep -Eq '\*\*\*Skipped|\*\*\*Not Run|Not Run \(Disabled\)|\[  SKIPPED \]' "$log"; then
  echo "ctest_strict.sh: skipped or disabled tests (each must run, or check why it does not apply):" >&2
  grep -E '\*\*\*Skipped|\*\*\*Not Run|Not Run \(Disabled\)' "$log" >&2 || true
  exit 1
fi
exit "$status"
