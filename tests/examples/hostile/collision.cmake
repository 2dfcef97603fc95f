# Hostile input for examples/collision: every case is refused with the parameter named, or, for
# a grazing impact, resolved (cmake -P, -DEXE=collision -DWORKDIR=...).
include(${CMAKE_CURRENT_LIST_DIR}/support/expect.cmake)

# Grazing impacts: the step follows the chord time 2 (2R) cos(angle) / v when it is shorter than
# t_c. Before, 89.999 degrees took t_c(v_n) / 1000 = 2.9e-8 s for a 3.7e-8 s contact and
# reported e = 1.79 for an elastic pair; now e = 1 to 0.2 % (the exit measurement's 2 / N).
expect_between(KEY restitution_normal LO 0.995 HI 1.005 ARGS --angle 89.999 --json)
expect_between(KEY restitution_normal LO 0.999 HI 1.001 ARGS --angle 89 --json)
# Closer to grazing, the normal motion per step is rounding: refused.
expect_refused(RC 1 MESSAGE "'angle' = 89.999[0-9]*;.*rounding" ARGS --angle 89.9995 --json)
expect_refused(RC 1 MESSAGE "'angle' = 90; valid range: \\[0, 90\\)" ARGS --angle 90 --json)
expect_refused(RC 1 MESSAGE "'angle' = nan" ARGS --angle nan --json)
# Too few steps per contact (e = 17.6 for an elastic pair at 1 step, before).
expect_refused(RC 1 MESSAGE "'steps_per_contact' = 1;" ARGS --steps-per-contact 1 --json)
expect_refused(RC 1 MESSAGE "'steps_per_contact' = nan" ARGS --steps-per-contact nan --json)
# A tangential spring too stiff for the step.
expect_refused(RC 1 MESSAGE "'kt' = 1000000000000; valid range: \\(0, [0-9.e+]+\\] N/m"
               ARGS --tangential history --kt 1e12 --json)
# The curve's memory is bounded before the run (2e10 points, 640 GB, before: bad_alloc or worse).
expect_refused(RC 1 MESSAGE "--curve: too large: .* 640 GB"
               ARGS --steps-per-contact 1e9 --curve ${WORKDIR}/collision_hostile.csv --json)
expect_refused(RC 105 MESSAGE "--curve: cannot write output: .* is a directory"
               ARGS --curve ${WORKDIR} --json)
# Bad physical values and options the chosen laws would not read.
expect_refused(RC 1 MESSAGE "'speed' = -1" ARGS --speed -1 --json)
expect_refused(RC 1 MESSAGE "'radius' = 0" ARGS --radius 0 --json)
expect_refused(RC 1 MESSAGE "--restitution needs --damping restitution"
               ARGS --restitution 0.5 --json)
expect_refused(RC 1 MESSAGE "--naive-switch needs --hysteresis" ARGS --naive-switch --json)
expect_refused(RC 105 MESSAGE "--normal" ARGS --normal nonsense --json)
expect_refused(RC 104|105 MESSAGE "--speed" ARGS --speed fast --json)
