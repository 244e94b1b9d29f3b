find_package(GTest REQUIRED)
include(GoogleTest)

# The third-party headers every test parses (GoogleTest, Eigen, the standard library), compiled
# once per build into a precompiled header that each test reuses: about 2.5 s of g++ per test
# translation unit (docs/benchmarks.md, compile time). conga's own headers stay out of it, so
# each test still includes what it uses. The PCH's flags are the tests' flags (the same warnings,
# GoogleTest's definitions, the global sanitizer flags); the test-specific definitions
# (CONGA_TEST_DATA_DIR, ...) appear in none of these headers, which both g++ and clang require.
# -Winvalid-pch (added by CMake) and -Werror make a PCH that cannot be used an error.
option(CONGA_TEST_PCH "Precompile the tests' third-party headers" ON)
if(CONGA_TEST_PCH)
  add_library(conga_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/common/pch_anchor.cpp)
  target_link_libraries(conga_test_pch PRIVATE conga::precompiled GTest::gtest)
  target_include_directories(conga_test_pch PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  conga_target_warnings(conga_test_pch)
  target_precompile_headers(conga_test_pch PRIVATE
      <gtest/gtest.h> <Eigen/Core> <Eigen/Dense> <Eigen/Geometry>
      <algorithm> <array> <cmath> <cstdint> <functional> <limits> <memory> <numbers>
      <optional> <random> <sstream> <stdexcept> <string> <string_view> <vector>)
endif()

# conga_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>] [COST <n>]
#                [NO_PCH])
# One executable from the given test files (most modules group theirs: conga_add_test_group
# below). NO_PCH: for
# a test that configures Eigen before including it (the allocation tests define
# EIGEN_RUNTIME_NO_MALLOC, tests/common/allocation_counter.hpp), which a precompiled Eigen
# would precede. COST (ctest's scheduling weight, given to each of the program's tests): ctest
# starts the costliest tests first, and on a fresh build tree, with no timings recorded yet, only
# this tells it which programs hold the minute-long simulation runs, which would otherwise start
# last and run alone on one core. LABELS go to
# every test of the executable; the label `concurrency` also adds the executable to the target
# conga_concurrency_tests, which CI's ThreadSanitizer stage builds and runs (ctest -L concurrency).
find_package(Threads REQUIRED)
add_custom_target(conga_concurrency_tests)
function(conga_add_test name)
  cmake_parse_arguments(ARG "NO_PCH" "COST" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # conga::precompiled: the common instantiations come from the library (CONGA_PRECOMPILED), as in
  # a user's program that links it; tests/umbrella and tests/install check the header-only path.
  target_link_libraries(${name} PRIVATE conga::precompiled GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
      CONGA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
      CONGA_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
  conga_target_warnings(${name})
  if(CONGA_TEST_PCH AND NOT ARG_NO_PCH)
    target_precompile_headers(${name} REUSE_FROM conga_test_pch)
  endif()
  set(properties TIMEOUT 600)
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(ARG_COST)
    list(APPEND properties COST ${ARG_COST})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  if("concurrency" IN_LIST ARG_LABELS)
    target_link_libraries(${name} PRIVATE Threads::Threads)
    add_dependencies(conga_concurrency_tests ${name})
  endif()
endfunction()

# conga_add_test_group(<name> TESTS <stems...> [LIBS <targets...>] [COST <n>] [BATCH <n>])
# One executable for several test files <stem>_test.cpp of a module (each still mirrors one
# header). With CONGA_TEST_UNITY (default ON) CMake compiles them in unity batches of
# CONGA_TEST_UNITY_BATCH files: the files of a module instantiate the same templates (the
# workspace, the solver, Eigen's products, GoogleTest's matchers), which a batch instantiates and
# optimises once instead of once per file, and one program links instead of one per file. The
# 15 cdts test files took 280 s of g++ CPU one by one and 181 s as one unity file
# (docs/benchmarks.md, compile time). A test file must therefore keep its helpers in an anonymous
# namespace under names that are its own. BATCH lowers the batch size for a module whose files are
# each heavy: g++'s time grows faster than the size of a unity file there (the 8 optim files took
# 277 s as one batch against about 160 s one by one). Tests that must stay alone (NO_PCH allocation tests,
# the `concurrency` ones) use conga_add_test.
option(CONGA_TEST_UNITY "Compile the files of a test group in unity batches" ON)
set(CONGA_TEST_UNITY_BATCH 8 CACHE STRING "Test files per unity batch")
function(conga_add_test_group name)
  cmake_parse_arguments(ARG "" "COST;BATCH" "TESTS;LIBS" ${ARGN})
  list(TRANSFORM ARG_TESTS APPEND _test.cpp OUTPUT_VARIABLE sources)
  set(cost)
  if(ARG_COST)
    set(cost COST ${ARG_COST})
  endif()
  conga_add_test(${name} SOURCES ${sources} LIBS ${ARG_LIBS} ${cost})
  if(CONGA_TEST_UNITY)
    set(batch ${CONGA_TEST_UNITY_BATCH})
    if(ARG_BATCH AND ARG_BATCH LESS batch)
      set(batch ${ARG_BATCH})
    endif()
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()

# CONGA_TEST_MODULES narrows the suite while one module is being worked on (default: all).
set(CONGA_TEST_MODULES "all" CACHE STRING "Test folders to build (semicolon list, or all)")
foreach(module common algebra kinematics robots urdf dynamics cdts optim sim render testing examples quickstart
               umbrella)
  if(NOT CONGA_TEST_MODULES STREQUAL "all" AND NOT module IN_LIST CONGA_TEST_MODULES)
    continue()
  endif()
  add_subdirectory(${module})
endforeach()
