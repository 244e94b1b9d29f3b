# The optim tests, one file per header (tests mirror include/conga/optim/), in one program, plus
# the allocation tests, which replace the global allocation functions and so need programs of
# their own.
set(optim_tests problem options summary solver cholesky box_qp ilqr ilqr_dual_arm
                joint_change_residual)
set(optim_libs)
if(TARGET conga::ceres)
  list(APPEND optim_tests ceres)
  set(optim_libs conga::ceres)
endif()
conga_add_test_group(optim_tests TESTS ${optim_tests} LIBS ${optim_libs} BATCH 3)
# The small solver sizes of the tests, compiled once (small_solvers.hpp), outside the batches.
target_sources(optim_tests PRIVATE small_solvers.cpp)
set_source_files_properties(small_solvers.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
conga_add_test(optim_solver_allocation_test SOURCES solver_allocation_test.cpp NO_PCH)
conga_add_test(optim_ilqr_allocation_test SOURCES ilqr_allocation_test.cpp NO_PCH)
