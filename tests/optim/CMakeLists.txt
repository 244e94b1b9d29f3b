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
conga_add_test(optim_solver_allocation_test SOURCES solver_allocation_test.cpp NO_PCH)
conga_add_test(optim_ilqr_allocation_test SOURCES ilqr_allocation_test.cpp NO_PCH)
