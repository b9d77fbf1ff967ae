#!/usr/bin/env bash
# The library and the program need none of the test and benchmark libraries: configuring
# with the tests and benchmarks off and GoogleTest, Google Benchmark and MuJoCo hidden from
# find_package succeeds and still generates the program, the libraries and no test.
# Configure only (seconds): the build of those targets is the Release tree's own.
set -euo pipefail
source_dir="$1"
scratch="$2"
rm -rf "$scratch"
cmake -S "$source_dir" -B "$scratch" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DBUILD_TESTING=OFF -DEYEHAND_BENCHMARKS=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON > "$scratch.log" 2>&1 || { cat "$scratch.log"; exit 1; }
targets="$(ninja -C "$scratch" -t targets all)"
for needed in bin/eyehand lib/libeyehand_rig.so lib/libeyehand_learner.so; do
  grep -q "^$needed:" <<<"$targets" || { echo "no $needed in the minimal configuration"; exit 1; }
done
if grep -E '^[^:]*(_tests|bench_[a-z_]*):' <<<"$targets"; then
  echo "a test or benchmark program is generated with BUILD_TESTING=OFF"; exit 1
fi
if [[ -f "$scratch/CTestTestfile.cmake" ]] && grep -q add_test "$scratch/CTestTestfile.cmake"; then
  echo "tests are registered with BUILD_TESTING=OFF"; exit 1
fi
rm -rf "$scratch" "$scratch.log"
echo "minimal configure test passed"
