#!/usr/bin/env bash
# Fuzzes every asperity reader with libFuzzer (clang++ -fsanitize=fuzzer,address,undefined):
# the LAMMPS data reader, the STL reader, the DEM checkpoint and the MC checkpoint
# (fuzz/NAME_fuzz.cpp, bodies in fuzz/harness.hpp). Builds them in build/fuzz (-O1 -g), runs
# each for SECONDS (default 30) from the seed corpus fuzz/corpus/NAME (copied: new inputs go to
# build/fuzz/corpus/NAME) and fails if any crashes; a crash input is left in
# build/fuzz/crashes/NAME/ (fixed, it belongs in fuzz/regressions/NAME/, which ctest replays:
# tests/io_regressions_test.cpp). Prints the executions each target reached.
# A fixed generator seed (SEED, default 1) makes a run repeatable: a shorter run explores a
# prefix of a longer one's inputs from the same corpus. RUNS caps the executions per target
# (default: none), so that a run (CI's) stays within a prefix that a longer one has checked.
#   usage: scripts/fuzz.sh [SECONDS]      environment: CXX (default clang++), TARGETS, SEED, RUNS
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
seed="${SEED:-1}"
max_runs="${RUNS:--1}"
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
    echo "fuzz.sh: SECONDS must be a positive whole number, got '$seconds'" >&2
    exit 2
fi
cxx="${CXX:-clang++}"
if ! "$cxx" --version 2>/dev/null | grep -q clang; then
    echo "fuzz.sh: libFuzzer needs clang++ (set CXX), '$cxx' is not clang" >&2
    exit 2
fi
eigen="$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)"
targets="${TARGETS:-lammps_data stl dem_checkpoint mc_checkpoint}"
out=build/fuzz
mkdir -p "$out"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -Iinclude -Ifuzz $eigen)
status=0
summary=""
for name in $targets; do
    exe="$out/${name}_fuzz"
    if [[ ! -x "$exe" || -n "$(find include fuzz scripts/fuzz.sh -newer "$exe" -print -quit)" ]]; then
        echo "fuzz.sh: building $exe" >&2
        "$cxx" "${flags[@]}" "fuzz/${name}_fuzz.cpp" -o "$exe"
    fi
    corpus="$out/corpus/$name"
    crashes="$out/crashes/$name"
    mkdir -p "$corpus" "$crashes"
    cp -n "fuzz/corpus/$name"/* "$corpus"/
    log="$out/${name}.log"
    rc=0
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        "$exe" -seed="$seed" -runs="$max_runs" -max_total_time="$seconds" -max_len=16384 -timeout=20 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" >"$log" 2>&1 || rc=$?
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
    if [[ $rc -ne 0 ]]; then
        status=1
        grep -m1 -E "ERROR: |runtime error|uncaught|terminate" "$log" >&2 || tail -20 "$log" >&2
        summary+="$name: CRASH after ${runs:-?} executions (rc $rc, log $log, inputs in $crashes)"$'\n'
    else
        summary+="$name: ${runs:-?} executions (within $seconds s), no crash"$'\n'
    fi
done
printf '%s' "$summary"
exit $status
