#!/usr/bin/env bash
# The whole ctest suite again in a second build tree under AddressSanitizer,
# UndefinedBehaviorSanitizer and LeakSanitizer (RelWithDebInfo, ccache shared with
# the Release tree). Any report fails the run: UBSan halts on the first error, ASan
# and LSan exit non-zero. Leaks inside Mesa's EGL stack are suppressed by
# tools/sanitizers/lsan.supp, which names third-party libraries only.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${EYEHAND_SANITIZER_BUILD_DIR:-$root/build-sanitize}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# -O1 with minimal debug information (-g1: line tables for the reports): the instrumented
# tree is compiled cold in CI, and full debug information costs compile time that a
# report, which needs only file:line, does not use. Not -O0: it compiles the heaviest files
# in 55-65 % of the time, but Eigen unoptimised makes the learners' tests several times
# slower (the Slurm sweep test: over 5 min against 95 s), which costs more than it saves.
# The test binaries' own sources are compiled at -O0 (EYEHAND_TEST_CODE_OPTIONS): they are
# half of this tree's compile time, -O0 halves that, and the tests' run time is spent in the
# libraries, which keep -O1.
# The fuzz targets are instrumented in the Release tree already, benchmarks measure nothing
# under instrumentation, and the Python module's tests cannot run here (below): all three
# stay out of this tree.
# A whole target as one unity batch (-DCMAKE_UNITY_BUILD_BATCH_SIZE=0), not the Release
# tree's batches of 8: two file-local namesakes anywhere in one target (the same static
# helper in two of a folder's files) then fail this build, where the Release tree would
# compile them only while they happen to fall in different batches.
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DEYEHAND_FUZZ=OFF -DEYEHAND_BENCHMARKS=OFF -DEYEHAND_PYTHON=OFF -DCMAKE_UNITY_BUILD_BATCH_SIZE=0 \
    -DEYEHAND_TEST_CODE_OPTIONS=-O0 \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake --build "$build_dir" -j "$(nproc)"
# Mesa unloads its driver (dlclose) before LeakSanitizer looks at exit, and leaks of an
# unloaded library are "<unknown module>", which no suppression can match: preloading
# keep_loaded.so makes dlclose a no-op for the run, so every library is still there to be
# named. It is preloaded ahead of libasan, hence verify_asan_link_order=0.
cc -shared -fPIC -O2 -o "$build_dir/keep_loaded.so" "$root/tools/sanitizers/keep_loaded.c"
export LD_PRELOAD="$build_dir/keep_loaded.so${LD_PRELOAD:+ $LD_PRELOAD}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:verify_asan_link_order=0"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Excluded here only, each covered by the Release tree's run:
# - the two in-the-loop training experiments (thousands of rendered ticks each, minutes
#   in the Release tree and many times that instrumented), and the twin's end-to-end
#   training (real time: an instrumented twin misses its ticks, which is not what that
#   test compares); the twin's stream and fault tests stay;
# - the install and Python tests (labels install, python): they load the instrumented
#   libraries into processes built without the sanitizers (a consumer program compiled
#   against the installed package, the python3 interpreter), where the ASan runtime cannot
#   come first; the library code they call is exercised instrumented by the other suites.
# - the kill -9 tests of train, reproduce and sweep: they check what a killed run leaves on
#   disk, a property of the order of writes, not of memory, and they rerun the whole command
#   a dozen times (half the instrumented suite's time); the dump kill test stays, and the
#   sweep runner tests run the program's children instrumented.
# - the viewer's browser test: its time is headless Chromium's (loading three.js, drawing
#   with SwiftShader), which no sanitizer instruments; the viewer's server, feed and rig
#   loop it drives run instrumented in the other viewer tests (serve_tests).
# - the renamed-robot test: it runs both papers' experiments on our robot and on a renamed
#   copy to compare their metrics bit for bit, a property of the protocols' lookups, not of
#   memory; the same code runs instrumented in the protocol suites.
# - VisionInLoop.StaticTargetsAreFixatedWithin25Ticks: its assertions pass instrumented,
#   but LeakSanitizer's stop-the-world tracer crashes at its exit on every run on this
#   machine (google/sanitizers#1353, in batches of 8 and in one batch alike), which leaves
#   no leak check to trust; the other vision-in-the-loop tests run instrumented.
# Every other test, the rendering ones included, runs instrumented.
"$root/tools/ctest_strict.sh" "$build_dir" --timeout 1800 \
  -E 'Stage1InTheLoop|Stage2InTheLoop|Twin\.TrainsAndReaches|KillNine\.(Train|Reproduce|Sweep)|ViewerInTheBrowser|RenamedRobot|VisionInLoop\.StaticTargetsAreFixatedWithin25Ticks' \
  -LE '^(install|python)$' "$@"
