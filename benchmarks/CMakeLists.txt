# Google Benchmark programs: the only place where conga measures speed.
#
# Module benchmarks live in benchmarks/<module>/CMakeLists.txt and use
#
#   conga_add_benchmark(<name> SOURCES <files...> [LIBS <targets...>] [DEFINITIONS <defs...>]
#                       [PEERS <peers...>])
#
# Peer libraries, timed beside ours in the same program when they are found:
#   kdl        conga_peer_kdl        Orocos KDL (Debian liborocos-kdl-dev)        CONGA_HAVE_KDL=1
#   pinocchio  conga_peer_pinocchio  Pinocchio, header-only use (pip install pin) CONGA_HAVE_PINOCCHIO=1
# Name them with PEERS (never link conga_peer_* by hand): the benchmark then links those that were
# found, gets the ctest label `peer` when it links at least one, and joins the target
# `conga_peer_benchmarks`. Guard the peer code with `#if defined(CONGA_HAVE_...)` and keep
# everything outside those blocks used in every configuration, so that a build without the peer
# (a fresh machine, or CONGA_BENCHMARK_PEERS=OFF) is just as warning-free; CI builds both.
#
# CONGA_BENCHMARK_PEERS=OFF looks for no peer at all: the build is then exactly the one of a
# machine where none is installed, whatever this machine has (CI's werror stage). A new peer
# (MuJoCo, a Python binding, ...) is looked up in peers.cmake (read only when the option is ON), as
# an INTERFACE target conga_peer_<name> registered with conga_benchmark_peer_found(<name>), and
# added to CONGA_BENCHMARK_KNOWN_PEERS.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "conga: Google Benchmark not found (Debian: libbenchmark-dev), benchmarks are skipped")
  return()
endif()

option(CONGA_BENCHMARK_SMOKE_TESTS
       "Register every benchmark as a ctest that runs each case briefly (catches crashes, not speed)"
       ON)
option(CONGA_BENCHMARK_PEERS
       "Look for the peer libraries (KDL, Pinocchio) that benchmarks time beside conga; OFF builds what a machine without any of them builds"
       ON)

set(CONGA_BENCHMARK_KNOWN_PEERS kdl pinocchio)
set_property(GLOBAL PROPERTY CONGA_BENCHMARK_PEERS_FOUND "")
set_property(GLOBAL PROPERTY CONGA_PEER_BENCHMARKS "")
function(conga_benchmark_peer_found peer)
  set_property(GLOBAL APPEND PROPERTY CONGA_BENCHMARK_PEERS_FOUND ${peer})
endfunction()

function(conga_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;DEFINITIONS;PEERS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE conga::precompiled benchmark::benchmark ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  conga_target_warnings(${name})
  set(linked_peers "")
  foreach(peer IN LISTS ARG_PEERS)
    if(NOT peer IN_LIST CONGA_BENCHMARK_KNOWN_PEERS)
      message(FATAL_ERROR "conga_add_benchmark(${name}): unknown peer '${peer}' "
                          "(known: ${CONGA_BENCHMARK_KNOWN_PEERS})")
    endif()
    if(TARGET conga_peer_${peer})
      target_link_libraries(${name} PRIVATE conga_peer_${peer})
      list(APPEND linked_peers ${peer})
    endif()
  endforeach()
  set(labels benchmark)
  if(linked_peers)
    list(APPEND labels peer)
    set_property(GLOBAL APPEND PROPERTY CONGA_PEER_BENCHMARKS ${name})
  endif()
  if(CONGA_BENCHMARK_SMOKE_TESTS)
    # One very short repetition of every case: proves the program runs, measures nothing.
    add_test(NAME benchmark_smoke.${name} COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(benchmark_smoke.${name} PROPERTIES LABELS "${labels}" TIMEOUT 300)
  endif()
endfunction()

# Leaves <name> out of `conga_peer_benchmarks` (and its smoke test out of the label `peer`) when
# another peer benchmark compiles the same peer code, so that CI's peers stage builds it once.
function(conga_benchmark_peer_code_built_by name other)
  get_property(peer_benchmarks GLOBAL PROPERTY CONGA_PEER_BENCHMARKS)
  if(NOT name IN_LIST peer_benchmarks OR NOT other IN_LIST peer_benchmarks)
    return()
  endif()
  list(REMOVE_ITEM peer_benchmarks ${name})
  set_property(GLOBAL PROPERTY CONGA_PEER_BENCHMARKS ${peer_benchmarks})
  if(TEST benchmark_smoke.${name})
    set_tests_properties(benchmark_smoke.${name} PROPERTIES LABELS benchmark)
  endif()
endfunction()

if(NOT CONGA_BENCHMARK_PEERS)
  message(STATUS "conga: CONGA_BENCHMARK_PEERS is OFF, no benchmark peer is looked for "
                 "(${CONGA_BENCHMARK_KNOWN_PEERS})")
else()
  include(${CMAKE_CURRENT_SOURCE_DIR}/peers.cmake)
endif()

# ---- the benchmarks --------------------------------------------------------------------------
# The translation unit scripts/measure_compile_time.sh times; built here so it keeps compiling
# warnings-clean (the script compiles it by hand for the measurement).
add_executable(compile_time_motor_compose compile_time/motor_compose.cpp)
target_link_libraries(compile_time_motor_compose PRIVATE conga::conga)
conga_target_warnings(compile_time_motor_compose)

foreach(module algebra kinematics dynamics cdts optim sim render)
  add_subdirectory(${module})
endforeach()

# ---- what the peers changed ------------------------------------------------------------------
# `conga_peer_benchmarks` builds only the programs that link a peer (CI's peers stage), and
# conga_benchmark_peers.txt says which peers were found and which programs that target builds.
get_property(peers_found GLOBAL PROPERTY CONGA_BENCHMARK_PEERS_FOUND)
get_property(peer_benchmarks GLOBAL PROPERTY CONGA_PEER_BENCHMARKS)
add_custom_target(conga_peer_benchmarks)
if(peer_benchmarks)
  add_dependencies(conga_peer_benchmarks ${peer_benchmarks})
endif()
string(REPLACE ";" " " peers_found_text "${peers_found}")
string(REPLACE ";" " " peer_benchmarks_text "${peer_benchmarks}")
file(WRITE ${PROJECT_BINARY_DIR}/conga_benchmark_peers.txt
     "peers_searched=${CONGA_BENCHMARK_PEERS}\n"
     "peers_found=${peers_found_text}\n"
     "peer_benchmarks=${peer_benchmarks_text}\n")
if(peer_benchmarks)
  message(STATUS "conga: target conga_peer_benchmarks builds ${peer_benchmarks_text}")
endif()
