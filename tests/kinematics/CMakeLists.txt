# The kinematics tests, one file per header (tests mirror include/conga/kinematics/), in one
# program.
find_package(Ceres QUIET)
set(kinematics_tests joint link_inertial motor_parts twist chain batch)
if(Ceres_FOUND)
  # float and ceres::Jet instantiations of every Chain member (needs only ceres/jet.h).
  list(APPEND kinematics_tests scalar_types)
endif()
conga_add_test_group(kinematics_tests TESTS ${kinematics_tests}
                     LIBS $<$<BOOL:${Ceres_FOUND}>:Ceres::ceres>)
