# Tests of the example programs (examples/experiments, examples/demo): each runs a program, reads
# its JSON (nlohmann-json, Debian nlohmann-json3-dev) and asserts the paper's claim from the joint
# vectors; reach_point_test also calls the experiment's function for the edge cases.
if(NOT CONGA_BUILD_EXAMPLES)
  message(STATUS "conga: CONGA_BUILD_EXAMPLES is OFF, tests/examples skipped")
  return()
endif()
find_package(nlohmann_json 3 QUIET)
if(NOT nlohmann_json_FOUND)
  message(WARNING "conga: nlohmann-json3-dev not found, tests/examples skipped")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/examples/common/experiments.cmake)

set(have_ceres 0)
if(TARGET conga::ceres)
  set(have_ceres 1)
endif()
set(have_render 0)
if(TARGET conga::render)
  set(have_render 1)
endif()

# The example programs' tests, in one program: each of the first six files tests one program,
# which it runs; solver_iterations checks the solver's iteration claim on the four constrained
# experiments (docs/benchmarks.md, optim): both constraint methods, default options, through the
# experiments' own functions; example_runner tests the helper that runs them (its scratch
# directories are removed after each test).
set(example_programs reach_point reach_circle align_axes reach_plane demo balance_plate)
conga_add_test_group(examples_tests TESTS ${example_programs} solver_iterations example_runner
                     COST 10 LIBS nlohmann_json::nlohmann_json)
conga_example_experiment_setup(examples_tests)
target_link_libraries(examples_tests PRIVATE conga_example_experiments)
target_compile_definitions(examples_tests PRIVATE
    CONGA_TEST_HAVE_CERES=${have_ceres} CONGA_TEST_HAVE_RENDER=${have_render})
foreach(test ${example_programs})
  set(program ${test})
  if(test STREQUAL "demo")
    set(program conga_demo)
  endif()
  string(TOUPPER ${test} upper)
  target_compile_definitions(examples_tests PRIVATE CONGA_${upper}_PROGRAM="$<TARGET_FILE:${program}>")
  add_dependencies(examples_tests ${program})
endforeach()
