# The dynamics tests, one file per header (tests/dynamics/<header>_test.cpp), in one program.
find_package(Ceres QUIET)
conga_add_test_group(dynamics_tests
    TESTS spatial_inertia model joint_transform rnea crba aba forward_dynamics friction energy
          from_chain twist_bivector cholesky data status
    LIBS $<$<BOOL:${Ceres_FOUND}>:Ceres::ceres> COST 5)
if(Ceres_FOUND)
  target_compile_definitions(dynamics_tests PRIVATE CONGA_HAVE_CERES=1)
endif()
