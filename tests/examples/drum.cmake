# End-to-end smoke check of examples/drum (a few seconds): a small soft drum (the demo preset's
# contacts, 20 mm, 200 particles) settles below 1e-6 and reports every JSON key; bad input is
# refused naming the parameter; a run stopped after a checkpoint and restarted writes the same
# angle series, to the last digit, as the uninterrupted run.
set(small --preset demo --diameter 0.02 --particles 200 --discard-revolutions 0.004
          --sample-revolutions 0.006 --snapshots 6)

include(${CMAKE_CURRENT_LIST_DIR}/support/json.cmake)

function(expect_refused name)
  execute_process(COMMAND ${EXE} ${small} ${ARGN} --json OUTPUT_VARIABLE out RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "'${name}'" OR NOT err MATCHES "valid range")
    message(SEND_ERROR "drum ${ARGN}: expected a refusal naming '${name}' (rc ${rc}): ${err}")
  endif()
endfunction()

run_json(a ${small} --csv ${WORKDIR}/drum_a.csv)
foreach(key angle_of_repose_deg angle_std_deg angle_sem_deg froude particles
            contacts_per_particle particle_steps_per_second)
  string(JSON value ERROR_VARIABLE missing GET "${a}" ${key})
  if(missing)
    message(SEND_ERROR "JSON key ${key} missing: ${a}")
  endif()
endforeach()
string(JSON settled GET "${a}" settling first settled)
string(JSON ratio GET "${a}" settling first ratio)
if(NOT settled OR NOT ratio LESS 1e-6)
  message(SEND_ERROR "the fill did not settle below 1e-6: ${a}")
endif()
string(JSON n GET "${a}" particles)
if(NOT n EQUAL 200)
  message(SEND_ERROR "particles = ${n}, expected 200")
endif()
# Fr = R omega^2 / g = 0.01 (20 2 pi / 60)^2 / 9.81 = 4.4714484e-3 (to 1e-4)
string(JSON fr GET "${a}" froude)
if(fr LESS 4.471e-3 OR fr GREATER 4.4719e-3)
  message(SEND_ERROR "froude = ${fr}, expected 4.4714e-3")
endif()

expect_refused(rpm --rpm 0)
expect_refused(mu --mu -0.1)
expect_refused(inner_diameter --diameter 0.004)
expect_refused(particle_diameter --particle-diameter -1e-3)
expect_refused(restitution --restitution 1.5)

# checkpoint every 0.002 revolution, stop after 0.006 (mid-sampling), restart
file(REMOVE ${WORKDIR}/drum.ckpt ${WORKDIR}/drum_b.csv)
execute_process(COMMAND ${EXE} ${small} --checkpoint ${WORKDIR}/drum.ckpt --checkpoint-every 0.002
                        --stop-after 0.006 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORKDIR}/drum.ckpt)
  message(FATAL_ERROR "the stopped run failed (${rc}): ${err}")
endif()
run_json(b ${small} --restart ${WORKDIR}/drum.ckpt --csv ${WORKDIR}/drum_b.csv)
file(READ ${WORKDIR}/drum_a.csv csv_a)
file(READ ${WORKDIR}/drum_b.csv csv_b)
if(NOT csv_a STREQUAL csv_b OR csv_a STREQUAL "")
  message(SEND_ERROR "the restarted run differs:\n${csv_a}\nvs\n${csv_b}")
endif()
string(JSON angle_a GET "${a}" angle_of_repose_deg)
string(JSON angle_b GET "${b}" angle_of_repose_deg)
if(NOT angle_a STREQUAL angle_b)
  message(SEND_ERROR "angle ${angle_a} uninterrupted, ${angle_b} restarted")
endif()
