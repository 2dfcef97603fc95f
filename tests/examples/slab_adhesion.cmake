# End-to-end check of examples/slab_adhesion (demo preset: 200 Å slabs, 71 x 71 sites, 30 layers,
# 4 Å gap, A = 4e-19 J) against values computed independently of the library (python3, once):
# - the smooth force: every (lower layer p, upper layer q) pair summed separately over the site
#   displacements with their multiplicities (n - |di|)(n - |dj|), the shift (q mod 2 - p mod 2)/2
#   taken as it comes: 5.659468126583759e-07 N, the face layers 0.6947745594540123 of it, the
#   first 10 layers 0.9978304776257158; per area (198.8 Å)^2: 1.4319994733450396e9 Pa;
# - a = 2 sqrt(2) 1.4 Å = 3.9597979746446663 Å, rho = 4/a^3, C = A/(pi^2 rho^2)
#   = 9.765139197409197e-18 J Å^6, the continuum gap D = 4 - a/2 = 2.020101012677667 Å and
#   A/(6 pi) [1/D^3 - 2/(D+T)^3 + 1/(D+2T)^3] with T = 30 a/2: 2.57401296946952e9 Pa;
# - the hand-off: Hamaker -A R*/(6 z^2) with R* = 2.5 um, z = 4 Å: -1.0416666666666667e-06 N;
#   Rabinovich with rms 1.4 nm, lambda 5.6 nm: -1.9338086789663758e-08 N.
# Every value check is tight to 1e-6 except the seed's claims (> 40 %, 99 %, about 1 % at a depth
# of 20 atomic diameters), which are checked as the seed states them. A 1 % change of A or of
# the gap fails the force checks. CMake compares as floating point in if(LESS/GREATER).
include(${CMAKE_CURRENT_LIST_DIR}/support/json.cmake)

run_json(demo --csv ${WORKDIR}/slab_adhesion --png ${WORKDIR}/slab_adhesion)
expect_between("${demo}" smooth_force 5.659462467e-07 5.659473786e-07)
expect_between("${demo}" first_pair_fraction 0.6947738647 0.6947752542)
expect_between("${demo}" ten_layer_fraction 0.9978294798 0.9978314755)
expect_between("${demo}" smooth_force_per_area 1431998041 1432000905)
expect_between("${demo}" lattice_constant_angstrom 3.959794015 3.959801934)
expect_between("${demo}" london_c_joule_angstrom6 9.765129432e-18 9.765148963e-18)
expect_between("${demo}" continuum_gap_angstrom 2.020098993 2.020103033)
expect_between("${demo}" continuum_force_per_area 2574010395 2574015543)
expect_between("${demo}" sphere_force_smooth -1.041667708e-06 -1.041665625e-06)
expect_between("${demo}" sphere_force_rabinovich -1.933810613e-08 -1.933806745e-08)
# the seed's claims
expect_between("${demo}" first_pair_fraction 0.4 1.0)
expect_between("${demo}" ten_layer_fraction 0.99 1.0)
expect_between("${demo}" deepest_ratio_low 0.005 0.02)
expect_between("${demo}" deepest_ratio_high 0.005 0.02)
# the continuum needs a wider gap than D at 4 Å, and less than the centre distance
expect_between("${demo}" matching_gap_angstrom 2.0202 4.0)
foreach(file slab_adhesion_layers.csv slab_adhesion_roughness.csv)
  if(NOT EXISTS ${WORKDIR}/${file})
    message(SEND_ERROR "--csv did not write ${file}")
  endif()
endforeach()
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  foreach(file slab_adhesion_layers.png slab_adhesion_roughness.png)
    if(NOT EXISTS ${WORKDIR}/${file})
      message(SEND_ERROR "--png did not write ${file}")
    endif()
  endforeach()
endif()

# A 1 % wider gap must move the smooth force out of its window (a check that can fail).
run_json(wider --gap 4.04 --max-depth 0)
string(JSON wider_force GET "${wider}" smooth_force)
if(NOT wider_force LESS 5.6e-07)
  message(SEND_ERROR "a 1 % wider gap left the force at ${wider_force}")
endif()

function(expect_refused pattern)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc EQUAL 0 OR NOT err MATCHES "${pattern}")
    message(SEND_ERROR "slab_adhesion ${ARGN} must be refused with '${pattern}': rc ${rc}, ${err}")
  endif()
endfunction()
expect_refused("'gap_angstrom'" --gap 0)
expect_refused("'side_angstrom'" --side 1)
expect_refused("'hamaker_constant'" --hamaker -1)
expect_refused("'layers'" --layers 5)
expect_refused("'rough_layers'" --rough-layers 10)
expect_refused("'depth_step'" --depth-step 0)
expect_refused("'max_depth'" --max-depth -1)
expect_refused("'cutoff_angstrom'" --cutoff 0)
expect_refused("'roughness_period_diameters'" --period 0)
expect_refused("'sphere_radius'" --sphere-radius 0)
expect_refused("cannot write output" --csv ${WORKDIR}/no/such/dir/x)
