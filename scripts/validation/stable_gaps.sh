#!/usr/bin/env bash
# Long validation: the zero-load stable gaps of the muVT curves, pentane, 300 K, 200 kPa, one
# unit cell (the seed's Figure 5.2 / Table 5.1 conditions). At each gap, gcmc_slit --pressures
# samples two normal pressures on the walls:
#   P_s  the solvation pressure (5.1): fluid-wall pair forces only, as the seed defines it;
#   P_zz the pressure conjugate to the gap: -dOmega/dh / A under exactly the gap move of (5.2)
#        (wall-wall term, intermolecular virial, and the energy jumps of the truncated,
#        unshifted LJ as pairs cross the 12 Å cut-off).
# A stable gap is a zero crossing with negative slope; the grand isostress ensemble at zero
# load settles at the zeros of P_zz (its gap move sees exactly that force), and at those of P_s
# only if the potentials had no jump at the cut-off and the walls did not interact.
# Prints each gap's loading and both pressures, then each stable zero found by linear
# interpolation between neighbouring gaps (with the error of the interpolated zero from the
# two pressures' errors), beside the seed's Table 5.1.
# Usage: scripts/validation/stable_gaps.sh <build dir> [equilibrate] [moves] [gaps...]
#        JOBS=n runs n at a time (default 1). Results in $OUT (default validation_stable_gaps);
#        REPORT_ONLY=1 prints the tables from the results already there.
set -euo pipefail
build=${1:-build/release}
equilibrate=${2:-1000000}
moves=${3:-1500000}
shift $(( $# < 3 ? $# : 3 ))
gaps=("$@")
[ ${#gaps[@]} -gt 0 ] || gaps=(7.30 7.40 7.50 7.60 11.40 11.55 11.70 11.85 \
                              15.30 15.50 15.70 15.90 16.10 16.30)
out=${OUT:-validation_stable_gaps}
jobs_max=${JOBS:-1}
mkdir -p "$out"
for gap in "${gaps[@]}"; do
    [ -n "${REPORT_ONLY:-}" ] && break
    nice "$build/examples/gcmc_slit" --species pentane --height "$gap" --temperature 300 \
        --pressure 200000 --unit-cells 1 --equilibrate "$equilibrate" --moves "$moves" \
        --seed 11 --pressures --plot '' --json > "$out/mu_$gap.json" &
    while [ "$(jobs -r | wc -l)" -ge "$jobs_max" ]; do sleep 5; done
done
wait
python3 - "$out" "${gaps[@]}" <<'PY'
import json, math, sys
out, gaps = sys.argv[1], sys.argv[2:]
rows = []
for g in gaps:
    r = json.load(open(f"{out}/mu_{g}.json"))
    rows.append((float(g), r["loading_per_unit_cell"], r["loading_error"],
                 r["solvation_pressure_Pa"] / 1e6, r["solvation_pressure_error"] / 1e6,
                 r["normal_pressure_Pa"] / 1e6, r["normal_pressure_error"] / 1e6))
rows.sort()
print(f"{'gap [Å]':>8} {'N / cell':>14} {'P_s (5.1) [MPa]':>18} {'P_zz [MPa]':>16}")
for h, n, dn, ps, dps, pz, dpz in rows:
    print(f"{h:8.2f} {n:8.2f} ± {dn:4.2f} {ps:10.1f} ± {dps:5.1f} {pz:9.1f} ± {dpz:4.1f}")
seed = [(7.48, "7.42 ± 0.09, 7.48 ± 0.09"), (11.62, "11.61 ± 0.15, 11.65 ± 0.13"),
        (15.50, "16.10 ± 0.20")]
def zeros(column):
    found = []
    for a, b in zip(rows, rows[1:]):
        h0, p0, e0 = a[0], a[column], a[column + 1]
        h1, p1, e1 = b[0], b[column], b[column + 1]
        if h1 - h0 > 0.5 or not (p0 > 0.0 >= p1):
            continue  # neighbours only, stable crossings (dP/dh < 0) only
        h = h0 + p0 * (h1 - h0) / (p0 - p1)
        # the errors of p0 and p1 through dh/dp0 and dh/dp1
        d0 = (h1 - h0) * (-p1) / (p0 - p1) ** 2
        d1 = (h1 - h0) * p0 / (p0 - p1) ** 2
        found.append((h, math.hypot(d0 * e0, d1 * e1)))
    return found
print("\nstable gaps (zero crossings with negative slope) [Å]")
print(f"{'P_s (5.1)':>16} {'P_zz':>16}   seed: curve | seed's GI")
zs, zz = zeros(3), zeros(5)
for ref, gi in seed:
    near = lambda zl: min(zl, key=lambda z: abs(z[0] - ref), default=None)
    a, b = near(zs), near(zz)
    fmt = lambda z: f"{z[0]:7.3f} ± {z[1]:5.3f}" if z and abs(z[0] - ref) < 1.5 else f"{'-':>15}"
    print(f"{fmt(a):>16} {fmt(b):>16}   {ref:5.2f} | {gi}")
PY
