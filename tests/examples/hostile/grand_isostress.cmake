# Hostile input for examples/grand_isostress (cmake -P, -DEXE=grand_isostress -DWORKDIR=...).
include(${CMAKE_CURRENT_LIST_DIR}/support/expect.cmake)
set(run --species ethane --equilibrate 0 --plot ${WORKDIR}/plot.png)

# Counts and the reservoir.
expect_refused(RC 105 MESSAGE "--unit-cells: .* not '-1'" ARGS ${run} --unit-cells -1 --json)
expect_refused(RC 105 MESSAGE "--moves: .* not '-5'" ARGS ${run} --moves -5 --json)
expect_refused(RC 105 MESSAGE "--equilibrate" ARGS --equilibrate -1 --json)
expect_refused(RC 105 MESSAGE "--fugacity: must be a finite fugacity > 0" ARGS ${run} --fugacity -5
                                                                               --json)
expect_refused(RC 105 MESSAGE "--fugacity: .* not 'nan'" ARGS ${run} --fugacity nan --json)
expect_refused(RC 1 MESSAGE "'temperature_K' = -1" ARGS ${run} --temperature -1 --json)
expect_refused(RC 1 MESSAGE "species 'foo'|'foo'" ARGS --species foo --equilibrate 0 --moves 10
                                                        --json)
# A cut-off the cell cannot hold (before: minutes of wall-grid tabulation, then refused).
expect_refused(RC 1 MESSAGE "'cutoff_A' = 100; valid range: \\(0, 17.05[0-9]*\\] Å"
               ARGS ${run} --cutoff 100 --moves 10 --json)
expect_refused(RC 1 MESSAGE "'unit_cells' = 10000000000; valid range: \\[1, 1e\\+09\\]" ARGS ${run} --unit-cells 10000000000 --json)
# Output paths are checked before the run (before: found after it, the results lost).
expect_refused(RC 105 MESSAGE "--trace: cannot write output" ARGS ${run} --trace /proc/x.csv
                                                                  --json)
expect_refused(RC 105 MESSAGE "--plot: cannot write output: .* is a directory"
               ARGS --species ethane --plot ${WORKDIR} --json)
expect_refused(RC 1 MESSAGE "checkpoint '${WORKDIR}/missing.chk'"
               ARGS ${run} --moves 10 --restart ${WORKDIR}/missing.chk --json)
# A run too short to sample the pressures (every 1000 moves): null and a warning, not 0 +- 0.
expect_null(KEYS solvation_pressure_Pa solvation_pressure_error normal_pressure_Pa
                 normal_pressure_error
            MESSAGE "grand_isostress: warning: solvation_pressure_Pa has no sample .*1000"
            ARGS ${run} --moves 999 --json)
expect_null(KEYS gap_mean gap_error gap_std loading_per_unit_cell gap_acceptance
            MESSAGE "warning: gap_mean has no sample" ARGS ${run} --moves 0 --json)
