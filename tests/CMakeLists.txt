# Every tests/**/NAME_test.cpp is one doctest executable, named after its path
# (tests/dem/contact/hertz_test.cpp -> dem_contact_hertz_test) and registered with ctest.
# Files named *_long_test.cpp carry the ctest label "long" (skipped under sanitizers).
find_package(doctest REQUIRED)

add_library(asperity_doctest_main STATIC doctest_main.cpp)
target_link_libraries(asperity_doctest_main PUBLIC doctest::doctest asperity::asperity asperity_dev_flags)
target_include_directories(asperity_doctest_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

file(GLOB_RECURSE asperity_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER asperity_test_sources EXCLUDE REGEX "/downstream/")
foreach(source IN LISTS asperity_test_sources)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.cpp$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE asperity_doctest_main)
  add_test(NAME ${name} COMMAND ${name})
  if(name MATCHES "_long_test$")
    set_tests_properties(${name} PROPERTIES LABELS long)
  else()
    set_tests_properties(${name} PROPERTIES LABELS unit)
  endif()
endforeach()

# Compile-failure tests: each tests/static/fail/NAME.cpp must NOT compile, and the compiler's
# diagnostic must contain the text after "// expect: " on its first line (a readable message).
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB asperity_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/static/fail/*.cpp)
foreach(source IN LISTS asperity_fail_sources)
  get_filename_component(name ${source} NAME_WE)
  file(STRINGS ${source} expect_line LIMIT_COUNT 1)
  string(REGEX REPLACE "^// expect: " "" expected "${expect_line}")
  add_test(NAME static_fail_${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
                   -I${eigen_includes} ${source})
  set_tests_properties(static_fail_${name} PROPERTIES WILL_FAIL FALSE
                       PASS_REGULAR_EXPRESSION "${expected}" LABELS static)
endforeach()

# Example programs are exercised end to end by small scripts tests/examples/NAME.cmake
# (run with cmake -P, they call the example binary and check its JSON line).
if(ASPERITY_BUILD_EXAMPLES)
  file(GLOB asperity_example_checks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.cmake)
  foreach(check IN LISTS asperity_example_checks)
    get_filename_component(example ${check} NAME_WE)
    if(TARGET ${example})
      add_test(NAME example_${example}
               COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${example}> -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}
                       -P ${check})
      set_tests_properties(example_${example} PROPERTIES LABELS example)
    endif()
  endforeach()
  # Hostile inputs, one script per example in tests/examples/hostile/: each case asserts the
  # exit code and that the message names the parameter.
  file(GLOB asperity_hostile_checks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/hostile/*.cmake)
  foreach(check IN LISTS asperity_hostile_checks)
    get_filename_component(example ${check} NAME_WE)
    if(TARGET ${example})
      add_test(NAME hostile_${example}
               COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${example}>
                       -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/hostile_${example} -P ${check})
      set_tests_properties(hostile_${example} PROPERTIES LABELS "example;hostile")
    endif()
  endforeach()
endif()

# The installed package works for a downstream project: install into a scratch prefix, then
# configure, build and run tests/downstream against it through find_package(asperity).
if(NOT ASPERITY_SANITIZE)
  add_test(NAME downstream_find_package
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream_work -DGENERATOR=${CMAKE_GENERATOR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
  set_tests_properties(downstream_find_package PROPERTIES LABELS install)
endif()
