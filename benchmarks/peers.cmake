# The peer libraries that benchmarks time beside conga, looked for only when
# CONGA_BENCHMARK_PEERS is ON (included by benchmarks/CMakeLists.txt). Each found peer becomes an
# INTERFACE target conga_peer_<name> that defines CONGA_HAVE_<NAME>=1, and is registered with
# conga_benchmark_peer_found(<name>); benchmarks ask for it with conga_add_benchmark(... PEERS).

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
  conga_benchmark_peer_found(kdl)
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
  conga_benchmark_peer_found(pinocchio)
  message(STATUS "conga: benchmark peer Pinocchio ${pinocchio_version} (header-only, ${cmeel_prefix})")
else()
  message(STATUS "conga: benchmark peer Pinocchio not found (pip install pin), skipped")
endif()
