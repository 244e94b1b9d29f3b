# Solver timings: our Levenberg–Marquardt / augmented Lagrangian beside Ceres on the same
# problems in the same run (Ceres cases only when the conga::ceres component is built).
if(TARGET conga::ceres)
  conga_add_benchmark(optim_bench SOURCES optim_bench.cpp LIBS conga::ceres
                      DEFINITIONS CONGA_HAVE_CERES_BACKEND=1)
else()
  conga_add_benchmark(optim_bench SOURCES optim_bench.cpp)
endif()
# The experiments' definitions come from conga_example_experiments (defined here when the examples
# are not built, as in the bench preset).
include(${PROJECT_SOURCE_DIR}/examples/common/experiments.cmake)
conga_add_example_experiments()
conga_add_benchmark(solve_experiments_bench SOURCES solve_experiments_bench.cpp
                    LIBS conga_example_experiments
                         $<$<TARGET_EXISTS:conga_ceres>:conga::ceres>
                    DEFINITIONS $<$<TARGET_EXISTS:conga_ceres>:CONGA_HAVE_CERES_BACKEND=1>)
# iLQR on two Pandas: the problem crocoddyl_ilqr_peer.py builds in Crocoddyl, and eq. 26 (docs/math/ilqr.md).
conga_add_benchmark(ilqr_bench SOURCES ilqr_bench.cpp)
