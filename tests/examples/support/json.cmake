# Shared by the end-to-end scripts tests/examples/NAME.cmake (run with cmake -P and
# -DEXE=<the example binary>): running the example and checking its JSON line.

# run_example(out args...): runs ${EXE} args...; a non-zero exit is fatal; out = its stdout.
function(run_example out)
  get_filename_component(name ${EXE} NAME)
  execute_process(COMMAND ${EXE} ${ARGN} OUTPUT_VARIABLE stdout RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} ${ARGN} failed (${rc}): ${err}")
  endif()
  set(${out} "${stdout}" PARENT_SCOPE)
endfunction()

# run_json(out args...): the same with --json appended: out = the one JSON line.
function(run_json out)
  run_example(json ${ARGN} --json)
  set(${out} "${json}" PARENT_SCOPE)
endfunction()

# expect_between(json key lo hi): the value of key lies in [lo, hi] (SEND_ERROR otherwise, so
# one run lists every failing check).
function(expect_between json key lo hi)
  string(JSON value GET "${json}" ${key})
  if(NOT (value GREATER_EQUAL ${lo} AND value LESS_EQUAL ${hi}))
    message(SEND_ERROR "${key} = ${value}, expected in [${lo}, ${hi}]: ${json}")
  endif()
endfunction()
