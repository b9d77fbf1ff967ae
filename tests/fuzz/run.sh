#!/bin/sh
# run.sh FUZZER NAME WORKDIR [libFuzzer options...]
# Runs one fuzz target over its seed corpus (tests/fuzz/corpus/NAME, read only) with its
# dictionary, keeping the inputs it finds in WORKDIR/corpus and crash reproducers in
# WORKDIR/crashes. Exits non-zero on a finding, like the fuzzer itself.
set -eu
fuzzer=$1 name=$2 work=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work/corpus" "$work/crashes"
exec "$fuzzer" -dict="$here/$name.dict" -artifact_prefix="$work/crashes/" -print_final_stats=1 "$@" \
  "$work/corpus" "$here/corpus/$name"
