# End-to-end check of examples/bed: pour and settle a small bed, write it as a LAMMPS data file,
# time it from that file (300 spheres are about one layer on the 20 d x 20 d floor, so about
# one contact each), and check the JSON line (keys of issue 3, null rate with --steps 0).
set(data ${WORKDIR}/bed_check.data)
execute_process(COMMAND ${EXE} --settle --n 300 --steps 0 --seed 3 --write-data ${data} --json
                OUTPUT_VARIABLE settled RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bed --settle failed (${rc}): ${settled}")
endif()
string(JSON rate TYPE "${settled}" particle_steps_per_second)
if(NOT rate STREQUAL "NULL")
  message(FATAL_ERROR "--steps 0 must give particle_steps_per_second null: ${settled}")
endif()
string(JSON n GET "${settled}" n)
string(JSON ratio GET "${settled}" kinetic_to_potential)
if(NOT n EQUAL 300 OR ratio GREATER 1e-3)
  message(FATAL_ERROR "settling: n = ${n}, kinetic/potential = ${ratio}: ${settled}")
endif()

execute_process(COMMAND ${EXE} --data ${data} --steps 200 --threads 2 --json
                OUTPUT_VARIABLE timed RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bed --data failed (${rc}): ${timed}")
endif()
foreach(key particle_steps_per_second contacts_per_particle bytes_per_particle solid_fraction
            kinetic_to_potential n steps threads)
  string(JSON value ERROR_VARIABLE missing GET "${timed}" ${key})
  if(missing)
    message(FATAL_ERROR "key ${key} missing: ${timed}")
  endif()
endforeach()
string(JSON rate GET "${timed}" particle_steps_per_second)
string(JSON contacts GET "${timed}" contacts_per_particle)
string(JSON threads GET "${timed}" threads)
if(NOT rate GREATER 0 OR NOT contacts GREATER 0.5 OR NOT threads EQUAL 2)
  message(FATAL_ERROR "unexpected timing results: ${timed}")
endif()
message(STATUS "bed: ${timed}")

# --compare-threads: both speeds, and the median per-round speed-up within its range.
execute_process(COMMAND ${EXE} --data ${data} --steps 50 --threads 2 --compare-threads 3 --json
                OUTPUT_VARIABLE scaling RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bed --compare-threads failed (${rc}): ${scaling}")
endif()
foreach(key particle_steps_per_second one_thread_particle_steps_per_second speedup_median
            speedup_min speedup_max rounds)
  string(JSON ${key} ERROR_VARIABLE missing GET "${scaling}" ${key})
  if(missing)
    message(FATAL_ERROR "key ${key} missing: ${scaling}")
  endif()
endforeach()
if(NOT particle_steps_per_second GREATER 0 OR NOT one_thread_particle_steps_per_second GREATER 0
   OR speedup_median LESS speedup_min OR speedup_median GREATER speedup_max OR NOT rounds EQUAL 3)
  message(FATAL_ERROR "unexpected --compare-threads results: ${scaling}")
endif()
execute_process(COMMAND ${EXE} --data ${data} --steps 0 --compare-threads 3 --json
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "bed --compare-threads with --steps 0 must be refused (exit 2), got ${rc}")
endif()
message(STATUS "bed --compare-threads: ${scaling}")
