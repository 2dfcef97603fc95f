# The checks of the hostile-input scripts (tests/examples/hostile/NAME.cmake, run with cmake -P
# and -DEXE=<the example binary> -DWORKDIR=<a scratch directory>). A failed check is reported
# with SEND_ERROR, so one run lists every failing case.

# run_case(): runs ${EXE} with the calling check's ${case_ARGS} (a macro: rc, out and err land in
# the caller); run_successfully(): the same, and a non-zero exit is reported and ends the check.
macro(run_case)
  execute_process(COMMAND ${EXE} ${case_ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 60)
endmacro()
macro(run_successfully)
  run_case()
  if(NOT rc EQUAL 0)
    message(SEND_ERROR "${case_ARGS}: exit ${rc}, expected 0; stderr: ${err}")
    return()
  endif()
endmacro()

# expect_refused(RC <exit codes> MESSAGE <regex> ARGS <arguments...>): the program exits with one
# of RC (a regex alternative, e.g. "105" or "1|105"; a timeout or a signal never matches), names
# the parameter on stderr (MESSAGE) and prints no results on stdout.
function(expect_refused)
  cmake_parse_arguments(PARSE_ARGV 0 case "" "RC;MESSAGE" "ARGS")
  run_case()
  if(NOT rc MATCHES "^(${case_RC})$")
    message(SEND_ERROR "${case_ARGS}: exit ${rc}, expected ${case_RC}; stderr: ${err}")
  elseif(NOT err MATCHES "${case_MESSAGE}")
    message(SEND_ERROR "${case_ARGS}: the message does not match '${case_MESSAGE}': ${err}")
  elseif(NOT out STREQUAL "")
    message(SEND_ERROR "${case_ARGS}: a refused run printed results: ${out}")
  endif()
endfunction()

# expect_null(KEYS <json keys> MESSAGE <regex> ARGS <arguments...>): the run succeeds, its one
# JSON line has each of KEYS present and null, and stderr warns (MESSAGE).
function(expect_null)
  cmake_parse_arguments(PARSE_ARGV 0 case "" "MESSAGE" "KEYS;ARGS")
  run_successfully()
  foreach(key IN LISTS case_KEYS)
    string(JSON type ERROR_VARIABLE missing TYPE "${out}" ${key})
    if(missing OR NOT type STREQUAL "NULL")
      message(SEND_ERROR "${case_ARGS}: ${key} is ${type} (${missing}), expected null: ${out}")
    endif()
  endforeach()
  if(NOT err MATCHES "${case_MESSAGE}")
    message(SEND_ERROR "${case_ARGS}: no warning matching '${case_MESSAGE}': ${err}")
  endif()
endfunction()

# expect_between(KEY <json key> LO <lo> HI <hi> ARGS <arguments...>): the run succeeds and its
# JSON value of KEY lies in [LO, HI].
function(expect_between)
  cmake_parse_arguments(PARSE_ARGV 0 case "" "KEY;LO;HI" "ARGS")
  run_successfully()
  string(JSON value GET "${out}" ${case_KEY})
  if(NOT (value GREATER_EQUAL ${case_LO} AND value LESS_EQUAL ${case_HI}))
    message(SEND_ERROR "${case_ARGS}: ${case_KEY} = ${value}, expected in [${case_LO}, "
                       "${case_HI}]: ${out}")
  endif()
endfunction()

file(MAKE_DIRECTORY ${WORKDIR})
