# The CDTS tests, one file per header (tests mirror include/conga/cdts/), in one program.
find_package(Ceres QUIET)
set(cdts_tests jacobian_products half_motor relative_motor absolute_motor cooperative_pointpair
               dual_arm motor_target_residual primitive_reaching_residual
               cooperative_reaching_residual containment_residual distance_residual
               line_alignment_residual absolute_line_residual cooperative_task_space)
if(Ceres_FOUND)
  list(APPEND cdts_tests scalar_types)  # float and ceres::Jet instantiations
endif()
conga_add_test_group(cdts_tests TESTS ${cdts_tests} LIBS $<$<BOOL:${Ceres_FOUND}>:Ceres::ceres>)

# The concurrency test (label `concurrency`: CI's ThreadSanitizer stage runs ctest -L concurrency).
conga_add_test(cdts_residual_test SOURCES residual_test.cpp LABELS concurrency)
