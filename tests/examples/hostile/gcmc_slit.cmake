# Hostile input for examples/gcmc_slit (cmake -P, -DEXE=gcmc_slit -DWORKDIR=...).
include(${CMAKE_CURRENT_LIST_DIR}/support/expect.cmake)
set(run --species ethane --height 10 --equilibrate 0 --plot ${WORKDIR}/plot.png)

# Counts: negative (before: --unit-cells -1 hung), zero, and too large for the memory.
expect_refused(RC 105 MESSAGE "--unit-cells: .* not '-1'" ARGS ${run} --unit-cells -1 --json)
expect_refused(RC 105 MESSAGE "--trials: .* not '-1'" ARGS ${run} --trials -1 --json)
expect_refused(RC 105 MESSAGE "--trials: .* not '0'" ARGS ${run} --trials 0 --json)
expect_refused(RC 1 MESSAGE "--trials 100000000000: too large: needs at least [0-9.e+]+ GB"
               ARGS ${run} --trials 100000000000 --moves 10 --json)
expect_refused(RC 105 MESSAGE "--moves" ARGS ${run} --moves -1 --json)
# The reservoir and the slit.
expect_refused(RC 105 MESSAGE "--fugacity: .* not '-5'" ARGS ${run} --fugacity -5 --json)
expect_refused(RC 105 MESSAGE "--fugacity: .* not 'inf'" ARGS ${run} --fugacity inf --json)
expect_refused(RC 1 MESSAGE "'height_A' = 1;" ARGS --species ethane --height 1 --moves 10 --json)
expect_refused(RC 1 MESSAGE "'cutoff_A' = 30;" ARGS ${run} --cutoff 30 --unit-cells 1 --json)
# Output paths, checked before the run.
expect_refused(RC 105 MESSAGE "--plot: cannot write output: .* is a directory"
               ARGS --species ethane --height 10 --plot ${WORKDIR} --json)
expect_refused(RC 105 MESSAGE "--plot: cannot write output"
               ARGS --species ethane --height 10 --plot /proc/x.png --json)
# Too short to sample: null and a warning (before: 0 +- 0, and 0 moves/s).
expect_null(KEYS solvation_pressure_Pa normal_pressure_error
            MESSAGE "gcmc_slit: warning: solvation_pressure_Pa has no sample .*1000"
            ARGS ${run} --moves 999 --pressures --json)
expect_null(KEYS loading_per_unit_cell loading_error energy moves_per_second
            MESSAGE "warning: loading_per_unit_cell has no sample" ARGS ${run} --moves 0 --json)
