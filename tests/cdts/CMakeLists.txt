# One test executable per CDTS header (tests mirror include/conga/cdts/).
foreach(name jacobian_products half_motor relative_motor absolute_motor cooperative_pointpair dual_arm
             motor_target_residual primitive_reaching_residual cooperative_reaching_residual
             containment_residual distance_residual line_alignment_residual absolute_line_residual
             cooperative_task_space)
  conga_add_test(cdts_${name}_test SOURCES ${name}_test.cpp)
endforeach()
find_package(Ceres QUIET)
if(Ceres_FOUND)
  conga_add_test(cdts_scalar_types_test SOURCES scalar_types_test.cpp LIBS Ceres::ceres)
endif()

# The concurrency test (label `concurrency`: CI's ThreadSanitizer stage runs ctest -L concurrency).
conga_add_test(cdts_residual_test SOURCES residual_test.cpp LABELS concurrency)
