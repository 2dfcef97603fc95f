# End-to-end check of examples/isotherm: a tiny ethane sweep in one 12 Å slit unit cell, both
# branches; the JSON line has exactly the documented keys, the desorption branch comes back
# down from the top pressure, and loadings grow with pressure. Then the journal: a sweep stopped
# part-way (--stop-after) and resumed with the same command prints what the unbroken sweep prints;
# a rerun of a finished sweep computes nothing (its speeds are the journal's, unchanged). Bad
# input is refused naming the option.
set(run --species ethane --height 12 --unit-cells 1 --pressures 1000,30000,300000 --branch both
        --equilibrate 500 --moves 1500 --seed 3 --png ${WORKDIR}/isotherm.png --json)
execute_process(COMMAND ${EXE} ${run} WORKING_DIRECTORY ${WORKDIR} OUTPUT_VARIABLE out
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isotherm failed: ${rc}")
endif()
string(JSON keys LENGTH "${out}")
string(JSON species GET "${out}" species)
string(JSON temperature GET "${out}" temperature)
string(JSON height GET "${out}" height)
string(JSON n LENGTH "${out}" points)
if(NOT keys EQUAL 4 OR NOT species STREQUAL "ethane" OR NOT temperature EQUAL 300 OR NOT n EQUAL 5)
  message(FATAL_ERROR "unexpected top level: ${out}")
endif()
set(expected_branches adsorption adsorption adsorption desorption desorption)
set(expected_pressures 1000 30000 300000 30000 1000)
math(EXPR last "${n} - 1")
set(previous -1)
foreach(i RANGE ${last})
  string(JSON point_keys LENGTH "${out}" points ${i})
  if(NOT point_keys EQUAL 8)
    message(FATAL_ERROR "point ${i} has ${point_keys} keys, not 8: ${out}")
  endif()
  foreach(key pressure fugacity branch loading_per_unit_cell loading_error carbon_per_unit_cell
              equilibrated moves_per_second)
    string(JSON value GET "${out}" points ${i} ${key})
  endforeach()
  string(JSON branch GET "${out}" points ${i} branch)
  string(JSON pressure GET "${out}" points ${i} pressure)
  string(JSON loading GET "${out}" points ${i} loading_per_unit_cell)
  string(JSON carbon GET "${out}" points ${i} carbon_per_unit_cell)
  string(JSON type TYPE "${out}" points ${i} equilibrated)
  list(GET expected_branches ${i} want_branch)
  list(GET expected_pressures ${i} want_pressure)
  if(NOT branch STREQUAL want_branch OR NOT pressure EQUAL want_pressure OR NOT type STREQUAL "BOOLEAN")
    message(FATAL_ERROR "point ${i}: ${branch} at ${pressure} Pa (${type}): ${out}")
  endif()
  if(i LESS 3 AND NOT loading GREATER previous)
    message(FATAL_ERROR "adsorption loading does not grow with pressure: ${out}")
  endif()
  set(previous ${loading})
endforeach()
string(JSON l0 GET "${out}" points 2 loading_per_unit_cell)
string(JSON c0 GET "${out}" points 2 carbon_per_unit_cell)
if(NOT c0 GREATER l0)
  message(FATAL_ERROR "carbon per unit cell (ethane: 2 per molecule) must exceed molecules: ${out}")
endif()

# Journal: a sweep stopped after two points (--stop-after), resumed by the same command, equals
# the straight one.
set(journal ${WORKDIR}/isotherm_journal)
file(REMOVE_RECURSE ${journal})
execute_process(COMMAND ${EXE} ${run} --journal ${journal} --stop-after 2
                WORKING_DIRECTORY ${WORKDIR} OUTPUT_VARIABLE partial ERROR_VARIABLE err
                RESULT_VARIABLE rc)
string(JSON n_partial LENGTH "${partial}" points)
if(NOT rc EQUAL 0 OR NOT n_partial EQUAL 2 OR NOT err MATCHES "2 of 5 done")
  message(FATAL_ERROR "--stop-after 2 did not stop after two points: ${rc} ${partial} ${err}")
endif()
execute_process(COMMAND ${EXE} ${run} --journal ${journal} WORKING_DIRECTORY ${WORKDIR}
                OUTPUT_VARIABLE resumed RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resumed isotherm failed: ${rc}")
endif()
foreach(i RANGE ${last})
  foreach(key pressure fugacity branch loading_per_unit_cell loading_error carbon_per_unit_cell
              equilibrated)
    string(JSON straight GET "${out}" points ${i} ${key})
    string(JSON again GET "${resumed}" points ${i} ${key})
    if(NOT straight STREQUAL again)
      message(FATAL_ERROR "resumed sweep differs at point ${i} in ${key}: ${again} vs ${straight}")
    endif()
  endforeach()
endforeach()
# A finished sweep rerun computes nothing: every point, speed included, comes from the journal.
execute_process(COMMAND ${EXE} ${run} --journal ${journal} WORKING_DIRECTORY ${WORKDIR}
                OUTPUT_VARIABLE rerun RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT rerun STREQUAL resumed)
  message(FATAL_ERROR "a finished sweep was recomputed: ${rerun} vs ${resumed}")
endif()
# Another sweep in the same journal is refused, naming what differs.
execute_process(COMMAND ${EXE} ${run} --trials 5 --journal ${journal} WORKING_DIRECTORY ${WORKDIR}
                OUTPUT_QUIET ERROR_VARIABLE err RESULT_VARIABLE rc)
if(rc EQUAL 0 OR NOT err MATCHES "run.trials is .10. in the file, .5. here")
  message(FATAL_ERROR "a journal of another sweep was not refused: ${rc} ${err}")
endif()

# Bad input.
foreach(case "--pressures;10,-1;--pressures" "--pressures;10,nan;--pressures"
             "--pressures;100,10;strictly increasing" "--pressure-range;5:1:3;PMAX"
             "--pressure-range;1:5:1;N" "--pressure-range;0:5:3;PMIN" "--species;nonane;--species"
             "--branch;up;--branch")
  list(GET case 0 option)
  list(GET case 1 value)
  list(GET case 2 expect)
  execute_process(COMMAND ${EXE} ${option} ${value} --moves 10 --json WORKING_DIRECTORY ${WORKDIR}
                  OUTPUT_QUIET ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(rc EQUAL 0 OR NOT err MATCHES "${expect}")
    message(FATAL_ERROR "${option} ${value} must be refused naming ${expect}: rc ${rc}, ${err}")
  endif()
endforeach()
