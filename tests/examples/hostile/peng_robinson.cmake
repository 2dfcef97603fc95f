# Hostile input for examples/peng_robinson (cmake -P, -DEXE=peng_robinson -DWORKDIR=...).
include(${CMAKE_CURRENT_LIST_DIR}/support/expect.cmake)

# A state without a finite fugacity (before: phi = inf, exit 0), and bad T, P, species.
expect_refused(RC 1 MESSAGE "'pressure_Pa' = 1000000000000" ARGS --pressure 1e12 --json)
expect_refused(RC 1 MESSAGE "'pressure_Pa' = (-1|nan)" ARGS --pressure -1 --json)
expect_refused(RC 1 MESSAGE "'pressure_Pa' = nan" ARGS --pressure nan --json)
expect_refused(RC 1 MESSAGE "'temperature_K' = -5" ARGS --temperature -5 --json)
expect_refused(RC 1 MESSAGE "'temperature_K' = inf" ARGS --temperature inf --json)
expect_refused(RC 1 MESSAGE "species 'water'" ARGS --species water --json)
expect_refused(RC 104|105 MESSAGE "--pressure" ARGS --pressure high --json)
