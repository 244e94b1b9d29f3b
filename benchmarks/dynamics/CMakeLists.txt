# Panda dynamics: conga beside Pinocchio and Orocos KDL (when found), in one program so that the
# numbers share a run. Each peer is its own translation unit (Pinocchio's headers are heavy).
set(dynamics_bench_sources dynamics_bench.cpp)
set(dynamics_bench_peers "")
if(TARGET conga_peer_kdl)
  list(APPEND dynamics_bench_sources dynamics_bench_kdl.cpp)
  list(APPEND dynamics_bench_peers conga_peer_kdl)
endif()
if(TARGET conga_peer_pinocchio)
  list(APPEND dynamics_bench_sources dynamics_bench_pinocchio.cpp)
  list(APPEND dynamics_bench_peers conga_peer_pinocchio)
endif()
conga_add_benchmark(dynamics_bench SOURCES ${dynamics_bench_sources} LIBS ${dynamics_bench_peers})
