# The algebra tests, one file per header (tests mirror include/conga/algebra/), in one program.
find_package(Ceres QUIET)
set(algebra_tests products basis multivector primitives motor product_matrix exp_log sandwich)
if(Ceres_FOUND)
  list(APPEND algebra_tests scalar_types)  # float and ceres::Jet instantiations
endif()
conga_add_test_group(algebra_tests TESTS ${algebra_tests}
                     LIBS $<$<BOOL:${Ceres_FOUND}>:Ceres::ceres>)
