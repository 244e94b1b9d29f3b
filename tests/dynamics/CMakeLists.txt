# Dynamics tests: one executable per header (tests/dynamics/<header>_test.cpp).
find_package(Ceres QUIET)
set(_conga_dynamics_tests
    spatial_inertia model joint_transform rnea crba aba forward_dynamics friction energy
    from_chain twist_bivector cholesky sin_cos data status)
foreach(t ${_conga_dynamics_tests})
  conga_add_test(dynamics_${t}_test SOURCES ${t}_test.cpp)
  if(Ceres_FOUND)
    target_link_libraries(dynamics_${t}_test PRIVATE Ceres::ceres)
    target_compile_definitions(dynamics_${t}_test PRIVATE CONGA_HAVE_CERES=1)
  endif()
endforeach()
