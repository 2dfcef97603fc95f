# End-to-end check of examples/sweep, driving the small examples built next to it
# (peng_robinson over CSV rows, force_ratios over a factorial design): the results equal direct
# runs, the table follows the list order, a rerun starts no program (the journal is unchanged),
# a torn last line is dropped, a truncated journal resumes with only the missing runs, and the
# design's effects equal the ones computed by hand from the closed-form paradox size.
get_filename_component(bin ${EXE} DIRECTORY)
set(pr ${bin}/peng_robinson)
set(fr ${bin}/force_ratios)
foreach(program ${pr} ${fr})
  if(NOT EXISTS ${program})
    message(FATAL_ERROR "${program} is not built (build the peng_robinson and force_ratios targets)")
  endif()
endforeach()
set(dir ${WORKDIR}/sweep_check)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})

function(sweep out)
  execute_process(COMMAND ${EXE} ${ARGN} --json --quiet OUTPUT_VARIABLE json RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sweep ${ARGN} failed (${rc}): ${err}")
  endif()
  set(${out} "${json}" PARENT_SCOPE)
endfunction()

function(expect json key expected)
  string(JSON value GET "${json}" ${key})
  if(NOT value STREQUAL "${expected}")
    message(SEND_ERROR "${key} = ${value}, expected ${expected}: ${json}")
  endif()
endfunction()

function(expect_between json lo hi)
  string(JSON value GET "${json}" ${ARGN})
  if(NOT (value GREATER_EQUAL ${lo} AND value LESS_EQUAL ${hi}))
    message(SEND_ERROR "${ARGN} = ${value}, expected in [${lo}, ${hi}]")
  endif()
endfunction()

# Three rows; the first run computes all three.
file(WRITE ${dir}/points.csv "species,temperature,pressure\npentane,300,1e4\npropane,250,1e5\n"
           "decane,400,2e4\n")
set(args --program ${pr} --journal ${dir}/journal.txt --csv ${dir}/table.csv)
sweep(first ${args} --points ${dir}/points.csv --jobs 2)
expect("${first}" computed 3)
expect("${first}" resumed 0)
file(STRINGS ${dir}/table.csv table)
list(LENGTH table rows)
list(GET table 0 header)
list(GET table 2 propane)
if(NOT rows EQUAL 4 OR NOT header MATCHES "^species,temperature,pressure,.*saturation_pressure"
   OR NOT propane MATCHES "^propane,250,1e5,")
  message(SEND_ERROR "table not in list order with the option columns first: ${table}")
endif()
# The propane vapour pressure in the table is the direct run's, to all printed digits.
execute_process(COMMAND ${pr} --species propane --temperature 250 --pressure 1e5 --json
                OUTPUT_VARIABLE direct)
string(JSON psat GET "${direct}" saturation_pressure)
if(NOT propane MATCHES ",${psat},")
  message(SEND_ERROR "propane saturation_pressure ${psat} not in the row: ${propane}")
endif()

# Rerun: nothing runs, the journal is untouched.
file(READ ${dir}/journal.txt journal_before)
sweep(again ${args} --points ${dir}/points.csv)
expect("${again}" computed 0)
expect("${again}" resumed 3)
file(READ ${dir}/journal.txt journal_after)
if(NOT journal_before STREQUAL journal_after)
  message(SEND_ERROR "a rerun changed the journal")
endif()

# Reordered rows resume by key; the table follows the new order.
file(WRITE ${dir}/reordered.csv "species,temperature,pressure\ndecane,400,2e4\npentane,300,1e4\n"
           "propane,250,1e5\n")
sweep(reordered ${args} --points ${dir}/reordered.csv)
expect("${reordered}" computed 0)
file(STRINGS ${dir}/table.csv table)
list(GET table 1 first_row)
if(NOT first_row MATCHES "^decane,400,2e4,")
  message(SEND_ERROR "the table must follow the reordered list: ${first_row}")
endif()

# A torn last line (a kill -9 while appending) is dropped, and nothing is recomputed.
file(APPEND ${dir}/journal.txt "species=ethane;temperature=2")
sweep(torn ${args} --points ${dir}/points.csv)
expect("${torn}" torn_line_dropped ON)
expect("${torn}" computed 0)
file(READ ${dir}/journal.txt journal_after)
if(NOT journal_before STREQUAL journal_after)
  message(SEND_ERROR "the torn line must be cut off the journal")
endif()

# A journal with only the header and its first point: the other two run, once.
string(REGEX MATCH "^[^\n]*\n[^\n]*\n" partial "${journal_before}")
file(WRITE ${dir}/journal.txt "${partial}")
sweep(partial ${args} --points ${dir}/points.csv)
expect("${partial}" computed 2)
expect("${partial}" resumed 1)
file(STRINGS ${dir}/journal.txt lines)
list(LENGTH lines line_count)
if(NOT line_count EQUAL 4)
  message(SEND_ERROR "expected the header and 3 points in the journal, got ${line_count}")
endif()

# A 2^(3-1) design, C = AB, on the paradox size D = sqrt(A/(4 pi rho g z0^2)): runs (standard
# order) (2000, 4e-20, 4e-10), (2600, 4e-20, 2e-10), (2000, 1e-19, 2e-10), (2600, 1e-19, 4e-10);
# effects computed by hand (python3, once): density -5.142640450e-4, Hamaker constant
# 9.037093244e-4, separation -1.273634592e-3 m, each aliased with the two-factor interaction
# of the other two (resolution III). Bounds 1e-6 relative.
sweep(design --program ${fr} --journal ${dir}/design.txt --design "2^(3-1): C=AB"
      --factor density=2000,2600 --factor hamaker-constant=4e-20,1e-19
      --factor separation=2e-10,4e-10 --response paradox_diameter_derivative_1_30)
expect("${design}" computed 4)
expect("${design}" defining_relation "I = ABC")
expect("${design}" resolution 3)
expect_between("${design}" -0.0005142645592 -0.0005142635307 effects 0 value)
expect_between("${design}" 0.0009037084207 0.0009037102282 effects 1 value)
expect_between("${design}" -0.001273635865 -0.001273633318 effects 2 value)
string(JSON alias GET "${design}" effects 0 aliases 0)
string(JSON factor GET "${design}" effects 1 factors)
if(NOT alias STREQUAL "BC" OR NOT factor STREQUAL "hamaker-constant")
  message(SEND_ERROR "alias ${alias} (expected BC), factor ${factor}: ${design}")
endif()

# Bad input is refused with a message that names it.
function(expect_refused pattern)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc EQUAL 0 OR NOT err MATCHES "${pattern}")
    message(SEND_ERROR "sweep ${ARGN} must be refused with '${pattern}': rc ${rc}, ${err}")
  endif()
endfunction()
set(bad --program ${fr} --journal ${dir}/bad.txt)
expect_refused("generator 'C=AA'" ${bad} --design "2^(3-1): C=AA" --factor a=1,2 --factor b=1,2
               --factor c=1,2)
expect_refused("--factor given 2 times" ${bad} --design "2^3" --factor a=1,2 --factor b=1,2)
expect_refused("exactly one of --points and --design" ${bad})
expect_refused("--factor 'density=1': expected NAME=LOW,HIGH" ${bad} --design "2^1"
               --factor density=1)
expect_refused("did not start or failed" --program ${dir}/no_such_program --journal
               ${dir}/bad.txt --points ${dir}/points.csv)
execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "--journal" OR NOT help MATCHES "--design")
  message(SEND_ERROR "--help failed: ${rc}")
endif()
