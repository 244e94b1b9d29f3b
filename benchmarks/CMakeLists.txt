# Google Benchmark programs: the only place where conga measures speed.
#
# Module benchmarks live in benchmarks/<module>/CMakeLists.txt and use
#
#   conga_add_benchmark(<name> SOURCES <files...> [LIBS <targets...>] [DEFINITIONS <defs...>])
#
# Peer libraries, timed beside ours in the same program when they are found:
#   conga_peer_kdl        Orocos KDL (Debian liborocos-kdl-dev)       defines CONGA_HAVE_KDL=1
#   conga_peer_pinocchio  Pinocchio, header-only use (pip install pin) defines CONGA_HAVE_PINOCCHIO=1
# Link them through LIBS only `if(TARGET conga_peer_...)`, and guard the peer code with
# `#if defined(CONGA_HAVE_...)`, so that a machine without the peer still builds and runs ours.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "conga: Google Benchmark not found (Debian: libbenchmark-dev), benchmarks are skipped")
  return()
endif()

option(CONGA_BENCHMARK_SMOKE_TESTS
       "Register every benchmark as a ctest that runs each case briefly (catches crashes, not speed)"
       ON)

function(conga_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE conga::conga benchmark::benchmark ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  conga_target_warnings(${name})
  if(CONGA_BUILD_TESTS AND CONGA_BENCHMARK_SMOKE_TESTS)
    # One very short repetition of every case: proves the program runs, measures nothing.
    add_test(NAME benchmark_smoke.${name} COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(benchmark_smoke.${name} PROPERTIES LABELS benchmark TIMEOUT 300)
  endif()
endfunction()

# ---- Orocos KDL ------------------------------------------------------------------------------
# Debian's orocos_kdl-config.cmake defines no imported target, only orocos_kdl_LIBRARIES
# ("orocos-kdl") and orocos_kdl_INCLUDE_DIRS, so the peer target is built from the library file.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  find_library(CONGA_KDL_LIBRARY NAMES orocos-kdl HINTS ${orocos_kdl_DIR}/../..)
  find_path(CONGA_KDL_INCLUDE_DIR kdl/chain.hpp HINTS ${orocos_kdl_DIR}/../../../../include)
endif()
if(orocos_kdl_FOUND AND CONGA_KDL_LIBRARY AND CONGA_KDL_INCLUDE_DIR)
  add_library(conga_peer_kdl INTERFACE)
  target_include_directories(conga_peer_kdl SYSTEM INTERFACE ${CONGA_KDL_INCLUDE_DIR})
  target_link_libraries(conga_peer_kdl INTERFACE ${CONGA_KDL_LIBRARY} Eigen3::Eigen)
  target_compile_definitions(conga_peer_kdl INTERFACE CONGA_HAVE_KDL=1)
  message(STATUS "conga: benchmark peer Orocos KDL ${orocos_kdl_VERSION} (${CONGA_KDL_LIBRARY})")
else()
  message(STATUS "conga: benchmark peer Orocos KDL not found (Debian: liborocos-kdl-dev), skipped")
endif()

# ---- Pinocchio -------------------------------------------------------------------------------
# `pip install pin` ships Pinocchio inside a "cmeel" prefix in site-packages, together with its own
# Boost 1.90, urdfdom 6, coal, zlib and tinyxml2. We do NOT call find_package(pinocchio) on it:
# its config would find_dependency(urdfdom) and mix urdfdom 6 with Debian's urdfdom 3 that
# conga::urdf links (same symbol names, different ABI), and it would leave the cmeel prefix in
# cached *_DIR variables that later configures of conga's own components would pick up.
# Instead we use Pinocchio header-only, compiled with our flags (a fair comparison): an include
# directory that exposes only <pinocchio/...> and <boost/...> from the prefix (not its zlib.h or
# tinyxml2.h), plus the Boost.MPL limits Pinocchio's own CMake export sets. Its URDF parser is
# therefore not available: build the peer's model with pinocchio::Model::addJoint and
# appendBodyToJoint from the same numbers as ours.
# The prefix is found from the python3 on PATH, or given with -DCONGA_CMEEL_PREFIX=<dir>.
set(CONGA_CMEEL_PREFIX "" CACHE PATH "cmeel prefix holding Pinocchio (empty: ask python3)")
set(cmeel_prefix "${CONGA_CMEEL_PREFIX}")
if(NOT cmeel_prefix)
  find_program(CONGA_PYTHON3 NAMES python3)
  if(CONGA_PYTHON3)
    execute_process(
        COMMAND ${CONGA_PYTHON3} -c
            "import cmeel, pathlib; print(pathlib.Path(cmeel.__path__[0]).parent / 'cmeel.prefix')"
        OUTPUT_VARIABLE cmeel_prefix OUTPUT_STRIP_TRAILING_WHITESPACE
        ERROR_QUIET RESULT_VARIABLE cmeel_result TIMEOUT 30)
    if(NOT cmeel_result EQUAL 0)
      set(cmeel_prefix "")
    endif()
  endif()
endif()
if(NOT cmeel_prefix)
  file(GLOB cmeel_candidates
       $ENV{HOME}/.pyenv/versions/*/lib/python3*/site-packages/cmeel.prefix
       $ENV{HOME}/.local/lib/python3*/site-packages/cmeel.prefix
       /usr/local/lib/python3*/dist-packages/cmeel.prefix
       /usr/local/lib/python3*/site-packages/cmeel.prefix)
  foreach(candidate IN LISTS cmeel_candidates)
    if(EXISTS ${candidate}/include/pinocchio/algorithm/rnea.hpp)
      set(cmeel_prefix ${candidate})
      break()
    endif()
  endforeach()
endif()

set(pinocchio_version "")
if(cmeel_prefix AND EXISTS ${cmeel_prefix}/include/pinocchio/algorithm/rnea.hpp
   AND EXISTS ${cmeel_prefix}/include/boost/version.hpp)
  file(STRINGS ${cmeel_prefix}/include/pinocchio/config.hpp pinocchio_version_line
       REGEX "define PINOCCHIO_VERSION \"")
  string(REGEX REPLACE ".*\"([^\"]*)\".*" "\\1" pinocchio_version "${pinocchio_version_line}")
endif()
if(pinocchio_version)
  set(peer_include ${CMAKE_CURRENT_BINARY_DIR}/peers/pinocchio/include)
  file(MAKE_DIRECTORY ${peer_include})
  foreach(dir pinocchio boost)
    file(CREATE_LINK ${cmeel_prefix}/include/${dir} ${peer_include}/${dir} SYMBOLIC)
  endforeach()
  add_library(conga_peer_pinocchio INTERFACE)
  # Pinocchio 4 moved <pinocchio/multibody/model.hpp> and friends under include/pinocchio/deprecated
  # (new code includes <pinocchio/multibody.hpp>); its own export lists both roots, so do we.
  target_include_directories(conga_peer_pinocchio SYSTEM INTERFACE
      ${peer_include} ${peer_include}/pinocchio/deprecated)
  target_link_libraries(conga_peer_pinocchio INTERFACE Eigen3::Eigen)
  target_compile_definitions(conga_peer_pinocchio INTERFACE
      CONGA_HAVE_PINOCCHIO=1
      BOOST_MPL_LIMIT_LIST_SIZE=30
      BOOST_MPL_LIMIT_VECTOR_SIZE=30
      BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS
      BOOST_FUSION_INVOKE_MAX_ARITY=12)
  message(STATUS "conga: benchmark peer Pinocchio ${pinocchio_version} (header-only, ${cmeel_prefix})")
else()
  message(STATUS "conga: benchmark peer Pinocchio not found (pip install pin), skipped")
endif()

# ---- the benchmarks --------------------------------------------------------------------------
# The translation unit scripts/measure_compile_time.sh times; built here so it keeps compiling
# warnings-clean (the script compiles it by hand for the measurement).
add_executable(compile_time_motor_compose compile_time/motor_compose.cpp)
target_link_libraries(compile_time_motor_compose PRIVATE conga::conga)
conga_target_warnings(compile_time_motor_compose)

foreach(module algebra kinematics dynamics cdts optim render)
  add_subdirectory(${module})
endforeach()
