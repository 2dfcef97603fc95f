# End-to-end check of examples/collision against values computed independently of the library
# (analytic, or an integrator written separately; each comment says how). Every value check is
# tight enough to fail when the physics is perturbed by 1 % (tried, with a wrapper that scaled
# one option by 1.01: --kn, --kd, --kt, --mu, --youngs, --poisson, --density, --speed,
# --restitution, --gamma, --wall-youngs, --wall-poisson; each check failed under the options
# its physics depends on; the stuck/parting pair is 2 % either side of the sticking speed by
# design, and its e and W checks catch 1 %). CMake has no floating-point arithmetic, so the bounds
# [expected (1 - tol), expected (1 + tol)] are written out; if(LESS/GREATER) compares as floating
# point. A failed check is reported with SEND_ERROR, so one run lists every failing check.
include(${CMAKE_CURRENT_LIST_DIR}/support/json.cmake)

function(expect_stuck json expected)
  string(JSON stuck GET "${json}" stuck)
  if((stuck AND NOT expected) OR (expected AND NOT stuck))
    message(SEND_ERROR "stuck = ${stuck}, expected ${expected}: ${json}")
  endif()
endfunction()

# Elastic Hertz, 1.2 mm steel pair (rho 7900), K_n = 3.44e9 N m^-3/2, v = 1 m/s. Analytic:
# alpha_max = (5 m* v^2 / (4 K_n))^{2/5} = 1.1101877e-6 m, F_max = K_n alpha_max^{3/2}
# = 4.0239545 N, t_c = 2 (alpha_max / v) (2/5) B(2/5, 1/2) = 3.2675879e-6 s; e = 1. All to 1e-4.
run_json(elastic --normal hertz --kn 3.44e9 --speed 1)
expect_between("${elastic}" restitution_normal 0.9999 1.0001)
expect_between("${elastic}" contact_duration 3.267261143e-06 3.26791466e-06)
expect_between("${elastic}" max_overlap 1.110076679e-06 1.110298717e-06)
expect_between("${elastic}" max_force 4.023552078 4.024356869)
expect_stuck("${elastic}" FALSE)

# Viscoelastic damping (K_d = 380) with the history spring (K_t = 4.34e5 N/m, mu = 0.5) at 30
# degrees, the steel defaults (E 271.1 GPa, nu 0.3, R 0.6 mm), 1 m/s. Expected values from an
# independent integration (python3, once): the pair in its centre-of-mass frame, Hertz +
# K_d sqrt(alpha) alpha_dot (total >= 0), the spring ds/dt = v_s.t in the rotating tangent
# (v_s with the arms R - alpha/2 and the spin), truncated at mu max(F_e + F_d, 0), torques
# -arm n x F_t; RK4 with 8e4 and 1.6e5 steps per contact, Richardson-extrapolated (first order,
# from the truncation): e_n = 0.8871306, e_t = 0.5936762, omega = -423.2540 rad/s (forward spin
# is negative). 20000 steps per contact here (the example agrees with the limit to 3e-6 then).
run_json(damped --damping viscoelastic --tangential history --angle 30 --steps-per-contact 20000
         --curve ${WORKDIR}/collision_curve.csv)
expect_between("${damped}" restitution_normal 0.8870418869 0.8872193131)
expect_between("${damped}" restitution_tangential 0.5936168324 0.5937355676)
expect_between("${damped}" rebound_angular_velocity -423.2963254 -423.2116746)
if(NOT EXISTS ${WORKDIR}/collision_curve.csv)
  message(SEND_ERROR "--curve did not write the CSV")
endif()

# A rigid wall (the default): Chung & Ooi (2011) Test 2, R 0.1 m at 0.2 m/s on a rigid flat,
# E* = E/(1 - nu^2), R* = R, m* = m; analytic Hertz as above with 15 m* v^2 / (16 E* sqrt(R*)).
# Aluminium alloy (E 70 GPa, nu 0.33, rho 2700): alpha_max 4.9308844e-5 m, F_max 11468.261 N,
# t_c 7.2564748e-4 s. (Before the wall was rigid: 6.506e-5 m, 8691 N, 9.575e-4 s.)
run_json(al --target wall --radius 0.1 --density 2700 --youngs 70e9 --poisson 0.33 --speed 0.2)
expect_between("${al}" max_overlap 4.930391277e-05 4.931377453e-05)
expect_between("${al}" max_force 11467.11395 11469.4076)
expect_between("${al}" contact_duration 0.0007255749147 0.0007257200442)
# Magnesium alloy (E 40 GPa, nu 0.35, rho 1800): 5.2123288e-5 m, 7232.681 N, 7.6706591e-4 s.
run_json(mg --target wall --radius 0.1 --density 1800 --youngs 40e9 --poisson 0.35 --speed 0.2)
expect_between("${mg}" max_overlap 5.211807599e-05 5.212850065e-05)
expect_between("${mg}" max_force 7231.957758 7233.404294)
expect_between("${mg}" contact_duration 0.0007669891986 0.0007671426118)
# The aluminium sphere on a steel wall (E_w 210 GPa, nu_w 0.3): 1/E* = (1 - nu^2)/E +
# (1 - nu_w^2)/E_w: 5.5439462e-5 m, 10200.075 N, 8.1586796e-4 s.
run_json(al_steel --target wall --radius 0.1 --density 2700 --youngs 70e9 --poisson 0.33
         --speed 0.2 --wall-youngs 210e9 --wall-poisson 0.3)
expect_between("${al_steel}" max_overlap 5.543391796e-05 5.544500586e-05)
expect_between("${al_steel}" max_force 10199.05514 10201.09516)
expect_between("${al_steel}" contact_duration 0.0008157863756 0.0008159495492)

# Restitution damping with the default damping limit returns the requested e to 1e-3 (before the
# limited calibration: 0.2526 for 0.1).
run_json(e_hertz --damping restitution --restitution 0.1)
expect_between("${e_hertz}" restitution_normal 0.0999 0.1001)
run_json(e_hertz_high --damping restitution --restitution 0.9)
expect_between("${e_hertz_high}" restitution_normal 0.8991 0.9009)
run_json(e_linear --normal linear --kn 2e5 --damping restitution --tangential history
         --restitution 0.05)
expect_between("${e_linear}" restitution_normal 0.04995 0.05005)

# JKR sticking, a 10 um steel pair with gamma = 0.16 J/m^2 per surface (P_c = 3 pi gamma R*).
# With Thornton's rule (forms at alpha = 0, breaks at -alpha_f, (1.39)) a collision loses
# W = -int_{-alpha_f}^0 P d alpha, evaluated on the parametric JKR curve in s = sqrt(a/a_s):
# W/(P_c alpha_f) = -(4/3) [s^10/90 - s^7/9 + s^4/6]_1^{4^{1/3}} = 0.93550278, W = 1.2820706e-15 J
# (python3, once). The pair parts iff 1/2 m* v^2 > W: v_stick = sqrt(2 W / m*) = 0.0352106 m/s,
# and then e = sqrt(1 - (v_stick/v)^2). Tested 2 % below (sticks) and 2 % above (parts with
# e = 0.197056 to 5e-3 and loses W to 1e-3).
run_json(sticky --normal jkr --gamma 0.16 --radius 5e-6 --speed 0.03450636)
expect_stuck("${sticky}" TRUE)
run_json(parting --normal jkr --gamma 0.16 --radius 5e-6 --speed 0.03591479)
expect_stuck("${parting}" FALSE)
expect_between("${parting}" restitution_normal 0.1960711028 0.1980416667)
expect_between("${parting}" dissipated_energy 1.280788555e-15 1.283352696e-15)

execute_process(COMMAND ${EXE} --normal jkr --damping linear RESULT_VARIABLE rc ERROR_VARIABLE err
                OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "not one of the compiled compositions")
  message(SEND_ERROR "an uncompiled combination must be refused: ${err}")
endif()
execute_process(COMMAND ${EXE} --target wall --wall-poisson 0.2 RESULT_VARIABLE rc
                ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "'wall_poisson'")
  message(SEND_ERROR "--wall-poisson without --wall-youngs must be refused: ${err}")
endif()

# Options the chosen laws would not read, and a step coarser than the time-step check allows,
# are refused naming the option.
function(expect_refused pattern)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc EQUAL 0 OR NOT err MATCHES "${pattern}")
    message(SEND_ERROR "collision ${ARGN} must be refused with '${pattern}': rc ${rc}, ${err}")
  endif()
endfunction()
expect_refused("--restitution needs --damping restitution" --restitution 0.5)
expect_refused("--kd needs" --kd 100)
expect_refused("--naive-switch needs --hysteresis" --normal jkr --gamma 0.1 --naive-switch)
expect_refused("'steps_per_contact'" --steps-per-contact 10)
