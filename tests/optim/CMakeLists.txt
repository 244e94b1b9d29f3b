# One test executable per optim header (tests mirror include/conga/optim/), plus the allocation
# test, which replaces the global allocation functions and so needs a program of its own.
foreach(name problem options summary solver cholesky)
  conga_add_test(optim_${name}_test SOURCES ${name}_test.cpp)
endforeach()
conga_add_test(optim_solver_allocation_test SOURCES solver_allocation_test.cpp)
if(TARGET conga::ceres)
  conga_add_test(optim_ceres_test SOURCES ceres_test.cpp LIBS conga::ceres)
endif()
