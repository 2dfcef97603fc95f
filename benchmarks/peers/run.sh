#!/usr/bin/env bash
# Times asperity (bed_peer: the bed of examples/bed) and LAMMPS (in.bed, in.gas) on the same
# machine, interleaved, on the very same configurations, and prints particle-steps/s, their
# ratio and peak RSS per particle (minus an empty run), and each core's speed, alone and with
# all cores at once, at the start, after every size and at the end.
#
#   benchmarks/peers/run.sh BED_PEER_EXE DATA_DIR [OUT_DIR]
#     BED_PEER_EXE  path to the built benchmarks/dem/bed_peer.cpp (build/release/benchmarks/bed_peer)
#     DATA_DIR  directory with settled_bed_3400.data and settled_bed_30600.data
#   environment: THREADS="1 2"  SIZES="3400 30600 275400"  FLOW=1 (gas case)  LMP=lmp
#                NATIVE=1: also a LAMMPS built from Debian's source with -O3 -march=native
#                          (shared/peers/build-native-lammps.sh, beside DATA_DIR; built once,
#                          ~10 min), run alternating with the other two on every one-thread
#                          case (it is a serial build; pair granular has no OpenMP variant)
#                          (or LMP_NATIVE=<its lmp>)
#                STEPS_3400=20000 STEPS_30600=2000 STEPS_275400=300 STEPS_GAS=2000
#                CPU=<last core> (every 1-thread run of both codes is pinned to it)
#                REPS=1 (each case this many times, the two codes alternating; medians shown)
#                ROUNDS=40 (bed_peer --compare-threads rounds per size, of STEPS_N / 20 steps each;
#                           0: none)
#
# Pinned, because the cores of a VM need not be equal: on the 2-core VM of the README, core 0
# ran both codes 26-38 % slower than core 1 (same binary, `taskset`), so an unpinned one-thread
# run measured whichever core the scheduler chose. The calibration lines (the 3 400 bed on each
# core, at the start and the end) show this machine's cores.
#
# 275 400 = the 30 600 bed replicated 3 x 3 (LAMMPS `replicate 3 3 1`, bed_peer --replicate 3).
# LAMMPS 2 "threads" = 2 MPI ranks (Debian's build has no OPENMP package); asperity 2 threads
# = 2 OpenMP threads of the force loop. Peak RSS is measured on the 1-thread runs only.
# Needs an idle machine: the load (uptime) is printed before and after. On a shared host whose
# speed moves within seconds, a 2-thread row and a 1-thread row taken a minute apart compare
# badly: after each size, `bed_peer --compare-threads` alternates 1 and 2 threads on two copies of
# the bed in one process (1 thread on core CPU) and prints the median per-round speed-up. Its
# idle OpenMP thread spins (OMP_WAIT_POLICY=active) during the 1-thread rounds: a vCPU that
# halted comes back slow (on the 2-core VM of the README, 3 400 bed: median speed-up 1.45-1.52
# with passive waiting, 1.41-1.91 with active; presumably the host lends its core meanwhile).
set -euo pipefail
bed=$(readlink -f "$1")
data=$(readlink -f "$2")
out=${3:-$(mktemp -d)}
mkdir -p "$out"
here=$(cd "$(dirname "$0")" && pwd)
lmp=${LMP:-lmp}
native=${LMP_NATIVE:-}
if [ -z "$native" ] && [ "${NATIVE:-0}" = 1 ]; then
    native=$(bash "$(dirname "$data")/peers/build-native-lammps.sh")
fi
threads=${THREADS:-"1 2"}
cpu=${CPU:-$(($(nproc) - 1))}
reps=${REPS:-1}
rounds=${ROUNDS:-40}
sizes=${SIZES:-"3400 30600 275400"}
declare -A steps=([3400]=${STEPS_3400:-20000} [30600]=${STEPS_30600:-2000}
                  [275400]=${STEPS_275400:-300})

echo "machine: $(uname -n), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
echo "load before: $(uptime)"
cache=$(dirname "$(dirname "$bed")")/CMakeCache.txt
echo "asperity: $bed, $(grep -E '^CMAKE_BUILD_TYPE:' "$cache" 2>/dev/null | cut -d= -f2) build, ASPERITY_NATIVE (-march=native) = $(grep -E '^ASPERITY_NATIVE:' "$cache" 2>/dev/null | cut -d= -f2)"
echo "lammps: $lmp, $($lmp -h | sed -n 2p)"
if [ -n "$native" ]; then echo "native lammps (-O3 -march=native): $native, $($native -h | sed -n 2p)"; fi
echo "one-thread runs pinned to core $cpu; $reps repetition(s) per case, medians"

# peak resident set size [kB] of a command (its largest process)
rss() { /usr/bin/time -f '%M' -o "$out/rss.txt" "$@" > "$out/stdout.txt" 2> "$out/stderr.txt"; cat "$out/rss.txt"; }

run_lammps() { # deck data steps threads rep [lmp] -> particle-steps/s
    local deck=$1 file=$2 s=$3 t=$4 rep=$5 exe=${6:-$lmp}
    local cmd=("$exe" -var data "$file" -var steps "$s" -var rep "$rep" -in "$here/$deck" -log none)
    if [ "$t" -gt 1 ]; then cmd=(mpirun --allow-run-as-root --oversubscribe -np "$t" "${cmd[@]}")
    else cmd=(taskset -c "$cpu" "${cmd[@]}"); fi
    (cd "$out" && "${cmd[@]}") > "$out/lammps.log" 2>&1
    local loop; loop=$(grep 'Loop time' "$out/lammps.log" | tail -1)
    echo "$loop" | awk -v s="$s" '{printf "%.4g", $(NF-1) * s / $4}'
}

run_bed() { # threads args... -> particle-steps/s (from the JSON line)
    local t=$1 pin=(); shift
    if [ "$t" = 1 ]; then pin=(taskset -c "$cpu"); fi
    "${pin[@]}" "$bed" "$@" --threads "$t" --json 2> /dev/null | python3 -c 'import json,sys; print("%.4g" % json.loads(sys.stdin.readline())["particle_steps_per_second"])'
}

# "median(a) median(l) ratio min_ratio max_ratio" of the repetitions "a1 l1 a2 l2 ...", then
# with NATIVE the same four for the native LAMMPS n of "a1 l1 n1 a2 l2 n2 ..."
summary() {
    python3 -c 'import sys, statistics as s
k = int(sys.argv[1]); v = [float(x) for x in sys.argv[2:]]; a = v[0::k]
out = ["%.4g" % s.median(a)]
for c in range(1, k):
    l = v[c::k]; r = [x / y for x, y in zip(a, l)]
    out += ["%.4g" % s.median(l), "%.2f" % (s.median(a) / s.median(l)), "%.2f" % min(r), "%.2f" % max(r)]
print(" ".join(out))' "$@"
}

# Each case REPS times, the two codes alternating: threads steps replicas bed_args -- deck data
compare() {
    local t=$1 s=$2 k=$3; shift 3
    local bed_args=() v=()
    while [ "$1" != -- ]; do bed_args+=("$1"); shift; done
    shift
    for _ in $(seq "$reps"); do
        local tile=(); if [ "$k" -gt 1 ]; then tile=(--replicate "$k"); fi
        v+=("$(run_bed "$t" "${bed_args[@]}" "${tile[@]}" --steps "$s")"
            "$(run_lammps "$1" "$2" "$s" "$t" "$k")")
        if [ -n "$native" ] && [ "$t" = 1 ]; then v+=("$(run_lammps "$1" "$2" "$s" 1 "$k" "$native")"); fi
    done
    summary "$(if [ -n "$native" ] && [ "$t" = 1 ]; then echo 3; else echo 2; fi)" "${v[@]}"
}

# The 3 400 bed, 3 000 steps, one thread on each core in turn, then on all cores at once: the
# sum at once over the mean alone is what this host gives a perfectly parallel code right now
# (a shared host's vCPUs can slow each other: a 2-thread row is bounded by it; above N, the
# host itself sped up between the runs).
calibration_run() { cpu=$1 run_bed 1 --data "$data/settled_bed_3400.data" --steps 3000; }
calibrate() {
    local line="core speeds ($1), asperity 3 400 bed, particle-steps/s:" alone=() together=() c
    local cores=$(seq 0 $(($(nproc) - 1)))
    for c in $cores; do
        alone+=("$(calibration_run "$c")")
        line+=" core $c ${alone[-1]}"
    done
    for c in $cores; do calibration_run "$c" > "$out/at_once.$c" & done
    wait
    for c in $cores; do together+=("$(cat "$out/at_once.$c")"); done
    line+="; all at once ${together[*]}: $(python3 -c 'import sys
alone, together = ([float(x) for x in s.split()] for s in sys.argv[1:])
print("%.2f" % (sum(together) / (sum(alone) / len(alone))))' "${alone[*]}" "${together[*]}")x"
    echo "$line one core (perfect: $(nproc))"
}
calibrate start

# Empty runs for the RSS baseline: one sphere in the 3400 bed's box.
python3 - "$data/settled_bed_3400.data" "$out/empty.data" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
box = [l for l in lines if l.endswith(("xlo xhi", "ylo yhi", "zlo zhi"))]
open(sys.argv[2], "w").write("one sphere\n\n1 atoms\n1 atom types\n\n" + "\n".join(box) +
    "\n\nAtoms # sphere\n\n1 1 0.0012 7900 0.006 0.006 0.0006 0 0 0\n")
PY
rss_bed_empty=$(rss "$bed" --data "$out/empty.data" --steps 0 --json)
rss_lmp_empty=$(cd "$out" && rss "$lmp" -var data "$out/empty.data" -var steps 0 -var rep 1 -in "$here/in.bed" -log none)

printf "\n%-8s %-8s %7s %14s %14s %7s %11s %12s %12s" case N threads asperity_ps/s lammps_ps/s ratio ratio_range asp_B/part lmp_B/part
if [ -n "$native" ]; then printf " %14s %7s %11s" native_ps/s ratio ratio_range; fi
echo
for n in $sizes; do
    file=$data/settled_bed_$n.data rep=1
    if [ "$n" = 275400 ]; then file=$data/settled_bed_30600.data rep=3; fi
    s=${steps[$n]}
    for t in $threads; do
        read -r a l ratio lo hi nl nratio nlo nhi < <(compare "$t" "$s" "$rep" --data "$file" -- in.bed "$file")
        ra="-" rl="-"
        if [ "$t" = 1 ]; then
            ra=$(rss "$bed" --data "$file" --replicate "$rep" --steps 0 --json)
            rl=$(cd "$out" && rss "$lmp" -var data "$file" -var steps 0 -var rep "$rep" -in "$here/in.bed" -log none)
            ra=$(( (ra - rss_bed_empty) * 1024 / n )) rl=$(( (rl - rss_lmp_empty) * 1024 / n ))
        fi
        printf "%-8s %-8s %7s %14s %14s %7s %11s %12s %12s" bed "$n" "$t" "$a" "$l" "$ratio" \
            "$lo-$hi" "$ra" "$rl"
        if [ -n "$native" ] && [ -n "$nl" ]; then printf " %14s %7s %11s" "$nl" "$nratio" "$nlo-$nhi"; fi
        echo
    done
    if [ "$rounds" -gt 0 ]; then
        places="{$cpu}"
        for c in $(seq 0 $(($(nproc) - 1))); do [ "$c" = "$cpu" ] || places+=",{$c}"; done
        OMP_WAIT_POLICY=active OMP_PROC_BIND=true OMP_PLACES="$places" "$bed" --data "$file" --replicate "$rep" \
            --threads 2 --steps $((s / 20)) --compare-threads "$rounds" --json 2> /dev/null |
            python3 -c 'import json, sys; r = json.loads(sys.stdin.readline())
print("  2 threads / 1 thread, %d alternating rounds of %d steps in one process: median %.2f (%.2f-%.2f)"
      % (r["rounds"], r["steps"], r["speedup_median"], r["speedup_min"], r["speedup_max"]))'
    fi
    calibrate "after N = $n" # a 2-thread row waits for the slower core: was there one?
done

if [ "${FLOW:-1}" = 1 ]; then
    n=30600 s=${STEPS_GAS:-2000}
    "$bed" --gas --n "$n" --steps 0 --write-data "$out/gas.data" --json > /dev/null 2>&1
    for t in $threads; do
        read -r a l ratio lo hi nl nratio nlo nhi < <(compare "$t" "$s" 1 --gas --n "$n" -- in.gas "$out/gas.data")
        printf "%-8s %-8s %7s %14s %14s %7s %11s %12s %12s" gas "$n" "$t" "$a" "$l" "$ratio" "$lo-$hi" - -
        if [ -n "$native" ] && [ -n "$nl" ]; then printf " %14s %7s %11s" "$nl" "$nratio" "$nlo-$nhi"; fi
        echo
    done
fi
echo
calibrate end
echo "load after: $(uptime)"
echo "logs in $out"
