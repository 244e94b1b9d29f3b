find_package(GTest REQUIRED)
include(GoogleTest)

# conga_add_test(<name> SOURCES <files...> [LIBS <targets...>])
# One executable per header under test, so a 2-core machine builds them in parallel.
function(conga_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE conga::conga GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
      CONGA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
      CONGA_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
  conga_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# CONGA_TEST_MODULES narrows the suite while one module is being worked on (default: all).
set(CONGA_TEST_MODULES "all" CACHE STRING "Test folders to build (semicolon list, or all)")
foreach(module algebra kinematics robots urdf dynamics cdts optim sim render examples quickstart umbrella)
  if(NOT CONGA_TEST_MODULES STREQUAL "all" AND NOT module IN_LIST CONGA_TEST_MODULES)
    continue()
  endif()
  add_subdirectory(${module})
endforeach()
