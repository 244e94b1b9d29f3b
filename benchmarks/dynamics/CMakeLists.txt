# Panda dynamics: conga beside Pinocchio and Orocos KDL, in one program per build so that the
# numbers share a run. Each peer is its own translation unit (Pinocchio's headers are heavy).
#
# Two programs, because Debian's KDL is compiled for plain x86-64:
#  - dynamics_bench: conga + Pinocchio with the configured flags (the `bench` preset's
#    -march=native). This is the program for the goals.
#  - dynamics_bench_portable: conga + Pinocchio + KDL, every translation unit compiled with
#    -march=x86-64-v2 (no AVX). Under AVX/AVX-512 Eigen aligns heap blocks to 32/64 bytes with its
#    own offset-storing allocator, while the KDL library allocates with plain malloc; KDL classes
#    whose destructors are inline in its headers (ChainFdSolver_RNE) then free library-allocated
#    Eigen storage the wrong way and the program crashes. Without AVX both sides agree (16-byte
#    alignment, malloc), and all three libraries are compiled alike, so the ratios stay fair.
set(dynamics_bench_pinocchio "")
if(TARGET conga_peer_pinocchio)
  set(dynamics_bench_pinocchio dynamics_bench_pinocchio.cpp)
endif()
conga_add_benchmark(dynamics_bench
    SOURCES dynamics_bench.cpp ${dynamics_bench_pinocchio}
    PEERS pinocchio)
if(TARGET conga_peer_kdl)
  conga_add_benchmark(dynamics_bench_portable
      SOURCES dynamics_bench.cpp dynamics_bench_kdl.cpp ${dynamics_bench_pinocchio}
      PEERS kdl pinocchio)
  target_compile_options(dynamics_bench_portable PRIVATE -march=x86-64-v2)
  # CI's peers stage builds the portable program only: it compiles the same Pinocchio translation
  # unit (only -march differs), whose ~2 min of CPU is the stage's largest cost, and KDL's besides.
  conga_benchmark_peer_code_built_by(dynamics_bench dynamics_bench_portable)
endif()
