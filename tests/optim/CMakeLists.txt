# One test executable per optim header (tests mirror include/conga/optim/), plus the allocation
# tests, which replace the global allocation functions and so need programs of their own.
foreach(name problem options summary solver cholesky box_qp ilqr ilqr_dual_arm joint_change_residual)
  conga_add_test(optim_${name}_test SOURCES ${name}_test.cpp)
endforeach()
conga_add_test(optim_solver_allocation_test SOURCES solver_allocation_test.cpp)
conga_add_test(optim_ilqr_allocation_test SOURCES ilqr_allocation_test.cpp)
if(TARGET conga::ceres)
  conga_add_test(optim_ceres_test SOURCES ceres_test.cpp LIBS conga::ceres)
endif()
# The installed checker <conga/testing/jacobian_tester.hpp> (include/conga/testing/ is not a test
# module of tests/CMakeLists.txt yet; its test lives under tests/testing/ as the header's mirror).
conga_add_test(testing_jacobian_tester_test SOURCES ${PROJECT_SOURCE_DIR}/tests/testing/jacobian_tester_test.cpp)
