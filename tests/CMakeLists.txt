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

# conga_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>] [NO_PCH])
# One executable per header under test, so a 2-core machine builds them in parallel. NO_PCH: for
# a test that configures Eigen before including it (the allocation tests define
# EIGEN_RUNTIME_NO_MALLOC, tests/common/allocation_counter.hpp), which a precompiled Eigen
# would precede. LABELS go to
# every test of the executable; the label `concurrency` also adds the executable to the target
# conga_concurrency_tests, which CI's ThreadSanitizer stage builds and runs (ctest -L concurrency).
find_package(Threads REQUIRED)
add_custom_target(conga_concurrency_tests)
function(conga_add_test name)
  cmake_parse_arguments(ARG "NO_PCH" "" "SOURCES;LIBS;LABELS" ${ARGN})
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
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
  if("concurrency" IN_LIST ARG_LABELS)
    target_link_libraries(${name} PRIVATE Threads::Threads)
    add_dependencies(conga_concurrency_tests ${name})
  endif()
endfunction()

# CONGA_TEST_MODULES narrows the suite while one module is being worked on (default: all).
set(CONGA_TEST_MODULES "all" CACHE STRING "Test folders to build (semicolon list, or all)")
foreach(module algebra kinematics robots urdf dynamics cdts optim sim render testing examples quickstart
               umbrella)
  if(NOT CONGA_TEST_MODULES STREQUAL "all" AND NOT module IN_LIST CONGA_TEST_MODULES)
    continue()
  endif()
  add_subdirectory(${module})
endforeach()
