# One test executable per optim header (tests mirror include/conga/optim/), plus the allocation
# tests, which replace the global allocation functions and so need programs of their own.
foreach(name problem options summary solver cholesky box_qp ilqr ilqr_dual_arm joint_change_residual)
  conga_add_test(optim_${name}_test SOURCES ${name}_test.cpp)
endforeach()
conga_add_test(optim_solver_allocation_test SOURCES solver_allocation_test.cpp NO_PCH)
conga_add_test(optim_ilqr_allocation_test SOURCES ilqr_allocation_test.cpp NO_PCH)
if(TARGET conga::ceres)
  conga_add_test(optim_ceres_test SOURCES ceres_test.cpp LIBS conga::ceres)
endif()
