#!/usr/bin/env bash
# Runs every libFuzzer target for SECONDS each (default 20; 0: no time
# limit), or until RUNS executions when that comes first. Seeds: the
# target's own corpus in tests/fuzz/corpus/NAME/ and the project's fixtures
# (end-to-end, validation and diagnosis cases, the bundled shaders), read in place;
# new inputs go to a scratch folder, so nothing in the tree is written. A
# crash, leak, sanitizer report, hang (over 10 s for one input) or 2 GB of
# memory fails the run; the input that did it is left in the scratch
# folder, whose path is printed. Build first:
#   CXX=clang++-14 cmake -S . -B build-fuzz -DPHONGCHECK_FUZZ=ON \
#     -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
#   cmake --build build-fuzz --target fuzz
# For hours: tests/fuzz/run.sh 3600. A million executions each (hours here:
# glsl_text, the slowest, runs 140-300 inputs a second): tests/fuzz/run.sh 0 1000000.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-20}
runs=${2:--1}
build=${FUZZ_BUILD:-build-fuzz}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/phongcheck-fuzz.XXXXXX")
fixtures=(tests/e2e/cases tests/validate/cases tests/diagnose/cases shaders)
status=0
for binary in "$build"/tests/fuzz/fuzz_*; do
  name=${binary##*/fuzz_}
  seeds=("${fixtures[@]}")
  [ -d "tests/fuzz/corpus/$name" ] && seeds=("tests/fuzz/corpus/$name" "${seeds[@]}")
  mkdir -p "$scratch/$name"
  log="$scratch/$name.log"
  if "$binary" "$scratch/$name" "${seeds[@]}" -max_total_time="$seconds" -runs="$runs" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
       -artifact_prefix="$scratch/$name-" -print_final_stats=1 >"$log" 2>&1; then
    executed=$(awk '/stat::number_of_executed_units/ {s += $2} END {print s + 0}' "$log")
    took=$(awk '/^Done [0-9]+ runs in/ {print $5}' "$log" | tail -1)
    echo "fuzz $name: ${executed} executions in ${took:-$seconds} s, no crash"
  else
    echo "fuzz $name: FAILED; input and log in $scratch"
    grep -m5 -E 'ERROR|SUMMARY|runtime error' "$log" || tail -20 "$log"
    status=1
  fi
done
[ "$status" -eq 0 ] && rm -rf "$scratch"
exit "$status"
