# End-to-end check of examples/force_ratios. Expected values from the seed's formulas evaluated
# by hand (python3, once): (1.22) pi R^2 rho g / (eta v), (1.23) rho R v / eta, (1.27)
# f_r gamma / (pi R^2 rho g); the paradox diameter D = sqrt(3 c A / (2 pi rho g z0^2)) with
# c = 1/6 and 1/12. Bounds are 1e-6 relative, so a 1 % change of any input fails.
include(${CMAKE_CURRENT_LIST_DIR}/support/json.cmake)

# expect_in(json lo hi path...): the value at the JSON path lies in [lo, hi].
function(expect_in json lo hi)
  string(JSON value GET "${json}" ${ARGN})
  if(NOT (value GREATER_EQUAL ${lo} AND value LESS_EQUAL ${hi}))
    message(SEND_ERROR "${ARGN} = ${value}, expected in [${lo}, ${hi}]")
  endif()
endfunction()

# Table 1.3's material: the paradox sizes 1.631866577 mm and 1.153903922 mm, six rows, and the
# seed's printed powers attached to them (Table 1.4: 10^5 ... 10^7 at the ends).
run_json(seed)
expect_in("${seed}" 0.001631864945 0.001631868209 paradox_diameter_derivative_1_30)
expect_in("${seed}" 0.001153902769 0.001153905076 paradox_diameter_printed_1_31)
string(JSON rows LENGTH "${seed}" rows)
if(NOT rows EQUAL 6)
  message(SEND_ERROR "expected 6 rows (1 mm .. 10 nm), got ${rows}")
endif()
# R = 1 mm: 3.725376519e5, 1.208791209e3; R = 10 nm: adh./grav. 1.474885952e7.
expect_in("${seed}" 372537.2794 372538.0244 rows 0 gravity_viscous)
expect_in("${seed}" 1208.790000 1208.792418 rows 0 inertial_viscous)
expect_in("${seed}" 14748844.77 14748874.27 rows 5 adhesive_gravity)
expect_in("${seed}" 5 5 rows 0 gravity_viscous_seed_exponent)
expect_in("${seed}" 7 7 rows 5 adhesive_gravity_seed_exponent)

# Water instead of air (eta = 1e-3 Pa s) at R = 10 um: 0.6780185265 and 0.22; no seed powers
# for a material that is not Table 1.3's. A denser, stickier solid moves the paradox size:
# A = 1e-19 J, z0 = 2e-10 m, rho = 2500 kg/m^3 gives 2.848134958 mm.
run_json(water --fluid-viscosity 1e-3 --sizes 1e-5 --csv ${WORKDIR}/force_ratios.csv)
expect_in("${water}" 0.6780178485 0.6780192045 rows 0 gravity_viscous)
expect_in("${water}" 0.2199997800 0.2200002200 rows 0 inertial_viscous)
string(JSON seed_power ERROR_VARIABLE missing GET "${water}" rows 0 gravity_viscous_seed_exponent)
if(NOT missing)
  message(SEND_ERROR "seed powers must only be attached to Table 1.3's material: ${water}")
endif()
if(NOT EXISTS ${WORKDIR}/force_ratios.csv)
  message(SEND_ERROR "--csv did not write the file")
endif()
run_json(paradox --hamaker-constant 1e-19 --separation 2e-10 --density 2500)
expect_in("${paradox}" 0.002848132110 0.002848137806 paradox_diameter_derivative_1_30)

# Bad input is refused naming the parameter; --help works.
execute_process(COMMAND ${EXE} --fluid-viscosity 0 RESULT_VARIABLE rc ERROR_VARIABLE err
                OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "'fluid_viscosity' = 0")
  message(SEND_ERROR "--fluid-viscosity 0 must be refused naming it: rc ${rc}, ${err}")
endif()
execute_process(COMMAND ${EXE} --sizes 1e-3 -2 RESULT_VARIABLE rc ERROR_VARIABLE err
                OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "'size' = -2; valid range: \\(0, inf\\) m")
  message(SEND_ERROR "a negative size must be refused naming it: rc ${rc}, ${err}")
endif()
execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "--hamaker-constant")
  message(SEND_ERROR "--help failed: ${rc}")
endif()
