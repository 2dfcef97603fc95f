# Smoke run of examples/shear_plates (seconds): a small cell (150 particles between plates of
# 10 x 4 wall particles), demo contacts, a short shear; checks the JSON keys and their
# invariants (positive stress and viscosity for a top plate pushed along +x, the settling
# result, the counts), the CSV, a bit-exact restart (a run stopped half-way and resumed from
# its checkpoint prints the uninterrupted run's numbers) and the refusal of bad input.
set(small --preset demo --particles 150 --wall-length 10 --discard 0.004 --record-every 20
          --settle-ratio 1e-4 --quiet --json)

include(${CMAKE_CURRENT_LIST_DIR}/support/json.cmake)

run_example(full ${small} --sample 0.016 --csv ${WORKDIR}/shear_plates.csv)
foreach(key stress stress_error shear_rate shear_rate_error viscosity viscosity_error linearity
            dilatancy steady particles particle_steps_per_second settling)
  string(JSON value ERROR_VARIABLE missing GET "${full}" ${key})
  if(missing)
    message(SEND_ERROR "no key ${key}: ${full}")
  endif()
endforeach()
string(JSON particles GET "${full}" particles)
string(JSON walls GET "${full}" wall_particles)
if(NOT particles EQUAL 150 OR NOT walls EQUAL 80)
  message(SEND_ERROR "particles ${particles}, wall particles ${walls}: expected 150 and 80")
endif()
string(JSON stress GET "${full}" stress)
string(JSON viscosity GET "${full}" viscosity)
if(NOT stress GREATER 0 OR NOT viscosity GREATER 0)
  message(SEND_ERROR "stress ${stress}, viscosity ${viscosity}: expected positive")
endif()
string(JSON settled GET "${full}" settling settled)
string(JSON ratio GET "${full}" settling ratio)
if(NOT settled OR NOT ratio LESS 1e-4)
  message(SEND_ERROR "settling: settled ${settled}, ratio ${ratio}")
endif()
if(NOT EXISTS ${WORKDIR}/shear_plates.csv)
  message(SEND_ERROR "--csv wrote nothing")
endif()

# Restart: half the window with a checkpoint, then the same run extended from it.
file(REMOVE ${WORKDIR}/shear_plates.ckpt ${WORKDIR}/shear_plates.ckpt.run)
run_example(half ${small} --sample 0.008 --checkpoint ${WORKDIR}/shear_plates.ckpt)
run_example(resumed ${small} --sample 0.016 --restart ${WORKDIR}/shear_plates.ckpt)
foreach(key stress stress_error shear_rate viscosity viscosity_error linearity dilatancy strain)
  string(JSON a GET "${full}" ${key})
  string(JSON b GET "${resumed}" ${key})
  if(NOT a STREQUAL b)
    message(SEND_ERROR "restart: ${key} ${b}, the uninterrupted run ${a}")
  endif()
endforeach()
# A restart with other physics is refused, naming the option.
execute_process(COMMAND ${EXE} ${small} --sample 0.016 --mu 0.3
                        --restart ${WORKDIR}/shear_plates.ckpt
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--mu")
  message(SEND_ERROR "restart with another --mu: rc ${rc}, ${err}")
endif()

# Bad input: refused at once with the parameter, the value and the valid range.
foreach(bad "--mu;-0.1;--mu" "--polydispersity;0.6;polydispersity"
            "--particle-diameter;0.5e-3;smallest free-particle diameter"
            "--top-speed;0;top-speed")
  list(GET bad 0 option)
  list(GET bad 1 value)
  list(GET bad 2 expected)
  execute_process(COMMAND ${EXE} ${small} ${option} ${value} RESULT_VARIABLE rc OUTPUT_QUIET
                  ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "${expected}")
    message(SEND_ERROR "${option} ${value}: rc ${rc}, expected a refusal naming ${expected}: ${err}")
  endif()
endforeach()

# --restitution instead of --kd: examples/collision gives e = 0.85248897 for two 1.2 mm steel
# spheres (demo K_n 3.44e6, K_d 12.016656) head-on at 0.12 m/s (`collision --normal hertz
# --damping viscoelastic --kn 3.44e6 --kd 12.016656 --speed 0.12 --radius 6e-4 --density 7900
# --steps-per-contact 4000`); the inversion must return that K_d within 0.1 %.
run_example(calibrated ${small} --sample 0.008 --restitution 0.85248897)
string(JSON kd GET "${calibrated}" kd)
if(NOT (kd GREATER 12.00463934 AND kd LESS 12.02867266))
  message(SEND_ERROR "--restitution 0.85248897: K_d ${kd}, expected 12.016656 within 0.1 %")
endif()
