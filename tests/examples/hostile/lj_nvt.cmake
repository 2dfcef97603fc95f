# Hostile input for examples/lj_nvt (cmake -P, -DEXE=lj_nvt -DWORKDIR=...).
include(${CMAKE_CURRENT_LIST_DIR}/support/expect.cmake)

# Counts: negative (before: a hang or bad_alloc), zero, and larger than the memory.
expect_refused(RC 105 MESSAGE "--n: must be a whole number >= 1, not '-5'" ARGS --n -5 --json)
expect_refused(RC 105 MESSAGE "--n: must be a whole number >= 1, not '0'" ARGS --n 0 --json)
expect_refused(RC 105 MESSAGE "--n: .* not '1e9'" ARGS --n 1e9 --json)
expect_refused(RC 1 MESSAGE "--n 1000000000000: too large: needs at least [0-9.e+]+ GB"
               ARGS --n 1000000000000 --json)
expect_refused(RC 105 MESSAGE "--moves: .* not '-1'" ARGS --moves -1 --json)
expect_refused(RC 105 MESSAGE "--equilibrate" ARGS --equilibrate -1 --json)
# Physical values are named (before: --density -1 was reported as 'maximum step').
expect_refused(RC 1 MESSAGE "'density' = -1" ARGS --density -1 --json)
expect_refused(RC 1 MESSAGE "'temperature_K' = nan" ARGS --temperature nan --moves 10 --json)
expect_refused(RC 105 MESSAGE "--tail" ARGS --tail maybe --json)
# A run too short to sample (once per sweep of --n moves): null and a warning, not 0 +- 0.
expect_null(KEYS energy_per_particle energy_error pressure pressure_error
            MESSAGE "lj_nvt: warning: energy_per_particle has no sample .*every 500 production"
            ARGS --n 500 --equilibrate 0 --moves 499 --json)
