# Hostile input for examples/bed (cmake -P, -DEXE=bed -DWORKDIR=...): counts, and LAMMPS data
# files that LAMMPS itself refuses.
include(${CMAKE_CURRENT_LIST_DIR}/support/expect.cmake)

expect_refused(RC 105 MESSAGE "--n: .* not '-5'" ARGS --settle --n -5 --json)
expect_refused(RC 105 MESSAGE "--n: .* not '1e9'" ARGS --settle --n 1e9 --json)
expect_refused(RC 1 MESSAGE "--n 1000000000000: too large: needs at least [0-9.e+]+ GB"
               ARGS --settle --n 1000000000000 --json)
expect_refused(RC 105 MESSAGE "--steps: .* not '-1'" ARGS --settle --steps -1 --json)
expect_refused(RC 105 MESSAGE "--threads: .* not '0'" ARGS --settle --threads 0 --json)
expect_refused(RC 2 MESSAGE "give --settle or --data" ARGS --json)
expect_refused(RC 105 MESSAGE "--data" ARGS --data ${WORKDIR} --json)

# LAMMPS data files: the header, then the Atoms lines given (id type d rho x y z).
function(data_file name atoms types lines)
  file(WRITE ${WORKDIR}/${name}
       "hostile\n\n${atoms} atoms\n${types} atom types\n0 0.024 xlo xhi\n0 0.024 ylo yhi\n"
       "0 0.05 zlo zhi\n\nAtoms # sphere\n\n${lines}")
endfunction()
set(good "1 1 0.0012 7900 0.01 0.01 0.001\n")
# Outside the box (before: read, and a solid fraction of 0.033 for a bed of 0.582).
data_file(outside.data 2 1 "${good}2 1 0.0012 7900 0.01 0.01 0.06\n")
expect_refused(RC 1 MESSAGE "line 12: atom-ID 2: z = 0.06 lies outside the box \\[0, 0.05\\]"
               ARGS --data ${WORKDIR}/outside.data --json)
data_file(id0.data 2 1 "${good}0 1 0.0012 7900 0.01 0.01 0.002\n")
expect_refused(RC 1 MESSAGE "line 12: invalid atom-ID 0" ARGS --data ${WORKDIR}/id0.data --json)
data_file(twice.data 2 1 "${good}${good}")
expect_refused(RC 1 MESSAGE "line 12: duplicate atom-ID 1" ARGS --data ${WORKDIR}/twice.data
                                                                --json)
# 10^12 atoms declared (before: bad_alloc from the reservation).
data_file(huge.data 1000000000000 1 "${good}")
expect_refused(RC 1 MESSAGE "line 3: too large: the header declares 1000000000000 atoms"
               ARGS --data ${WORKDIR}/huge.data --json)
# Type 2 would be the wall's contact parameters; no atoms would divide by zero.
data_file(type2.data 2 2 "${good}2 2 0.0012 7900 0.01 0.01 0.003\n")
expect_refused(RC 1 MESSAGE "atom-ID 2 has type 2" ARGS --data ${WORKDIR}/type2.data --json)
data_file(empty.data 0 1 "")
expect_refused(RC 1 MESSAGE "the file has no atoms" ARGS --data ${WORKDIR}/empty.data --json)
# A bed too shallow for the solid-fraction slab: null and a warning (before: 0).
data_file(single.data 1 1 "${good}")
expect_null(KEYS solid_fraction MESSAGE "bed: warning: .* solid_fraction is null"
            ARGS --data ${WORKDIR}/single.data --steps 0 --json)
