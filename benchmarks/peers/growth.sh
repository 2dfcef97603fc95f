#!/usr/bin/env bash
# The issue's linear-scaling check: cost per particle-step at N = 275 400 (the 30 600 bed
# replicated 3 x 3) against N = 3 400, from PAIRS pairs of runs of one binary, interleaved and
# pinned to one core, so that a slow spell of the VM hits both sizes alike.
#
#   benchmarks/peers/growth.sh BED_EXE DATA_DIR [PAIRS=6] [CPU=0]
#
# Prints each pair (M particle-steps/s and their ratio), then best against best, the ratio of
# the medians and the median of the ratios. Needs an idle machine.
set -euo pipefail
bed=$(readlink -f "$1")
data=$(readlink -f "$2")
pairs=${3:-6}
cpu=${4:-0}
speed() { taskset -c "$cpu" "$bed" "$@" --json 2> /dev/null |
    python3 -c 'import json,sys; print(json.loads(sys.stdin.readline())["particle_steps_per_second"])'; }
for _ in $(seq "$pairs"); do
    echo "$(speed --data "$data/settled_bed_3400.data" --steps 2500)" \
        "$(speed --data "$data/settled_bed_30600.data" --replicate 3 --steps 100)"
done | python3 -c '
import sys, statistics as s
rows = [tuple(map(float, l.split())) for l in sys.stdin]
for a, b in rows:
    print("3 400: %.2f M   275 400: %.2f M   ratio %.3f" % (a / 1e6, b / 1e6, a / b))
small, large = [a for a, _ in rows], [b for _, b in rows]
print("best against best %.3f, ratio of medians %.3f, median of ratios %.3f" % (
    max(small) / max(large), s.median(small) / s.median(large), s.median([a / b for a, b in rows])))'
