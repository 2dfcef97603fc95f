# Smoke run of examples/piston (seconds): a tiny unit (4 x 4 wall particles, 100 free particles
# at 0.3) driven at 20 kHz so that a cycle is a few thousand steps. Checks the JSON keys, a
# dissipating loop, the energy-budget cross-check (the disc's loop work against the budget's
# dissipation + change of stored energy: 1.5 % apart at dt 4 ns and 1.2 % at 1 ns here, so both
# must be within 3 %; booking the truncated trial energy of sliding springs as dissipation, as
# the tangential law once did, put them 22 % and 7 % apart), a bit-exact restart of the loop
# work and refusals of bad input.
set(tiny --preset demo --cell-width 4 --hole-radius 90e-6 --chamber-height 250e-6
         --solid-fraction 0.3 --frequency 20000 --amplitude 20e-6 --discard 1 --quiet --json)

include(${CMAKE_CURRENT_LIST_DIR}/support/json.cmake)

run_example(coarse ${tiny} --cycles 4 --dt 4e-9 --csv ${WORKDIR}/piston.csv)
foreach(key energy_per_cycle energy_per_cycle_spread budget_dissipation_per_cycle agreement
            cycles solid_fraction particles particle_steps_per_second)
  string(JSON value ERROR_VARIABLE missing GET "${coarse}" ${key})
  if(missing)
    message(SEND_ERROR "no key ${key}: ${coarse}")
  endif()
endforeach()
string(JSON particles GET "${coarse}" particles)
string(JSON cycles GET "${coarse}" cycles)
string(JSON energy GET "${coarse}" energy_per_cycle)
string(JSON dissipation GET "${coarse}" budget_dissipation_per_cycle)
if(NOT particles EQUAL 100 OR NOT cycles EQUAL 3)
  message(SEND_ERROR "particles ${particles}, kept cycles ${cycles}: expected 100 and 3")
endif()
if(NOT energy GREATER 0 OR NOT dissipation GREATER 0)
  message(SEND_ERROR "energy per cycle ${energy}, budget dissipation ${dissipation}: expected > 0")
endif()
if(NOT EXISTS ${WORKDIR}/piston.csv)
  message(SEND_ERROR "--csv wrote nothing")
endif()

run_example(fine ${tiny} --cycles 4 --dt 1e-9)
string(JSON a_coarse GET "${coarse}" agreement)
string(JSON a_fine GET "${fine}" agreement)
if(NOT a_coarse LESS 0.03 OR NOT a_fine LESS 0.03)
  message(SEND_ERROR "budget cross-check: relative difference ${a_coarse} at 4 ns, ${a_fine} at 1 ns, not both below 0.03")
endif()

# Restart: 2 cycles with a checkpoint, then on to 4 from it; the loop work is bit-exact.
file(REMOVE ${WORKDIR}/piston.ckpt ${WORKDIR}/piston.ckpt.run)
run_example(half ${tiny} --cycles 2 --dt 4e-9 --checkpoint ${WORKDIR}/piston.ckpt)
run_example(resumed ${tiny} --cycles 4 --dt 4e-9 --restart ${WORKDIR}/piston.ckpt)
foreach(key energy_per_cycle energy_per_cycle_spread cycles)
  string(JSON a GET "${coarse}" ${key})
  string(JSON b GET "${resumed}" ${key})
  if(NOT a STREQUAL b)
    message(SEND_ERROR "restart: ${key} ${b}, the uninterrupted run ${a}")
  endif()
endforeach()
execute_process(COMMAND ${EXE} ${tiny} --cycles 4 --dt 4e-9 --mu 0.1
                        --restart ${WORKDIR}/piston.ckpt
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--mu")
  message(SEND_ERROR "restart with another --mu: rc ${rc}, ${err}")
endif()

# Bad input: refused at once with the parameter, the value and the valid range.
foreach(bad "--solid-fraction;0.7;solid_fraction" "--hole-radius;10e-6;hole_radius"
            "--amplitude;300e-6;amplitude" "--discard;9;--discard" "--dt;1e-7;time_step")
  list(GET bad 0 option)
  list(GET bad 1 value)
  list(GET bad 2 expected)
  execute_process(COMMAND ${EXE} --preset demo --quiet --json --cycles 4 ${option} ${value}
                  RESULT_VARIABLE rc
                  OUTPUT_QUIET ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "${expected}")
    message(SEND_ERROR "${option} ${value}: rc ${rc}, expected a refusal naming ${expected}: ${err}")
  endif()
endforeach()
