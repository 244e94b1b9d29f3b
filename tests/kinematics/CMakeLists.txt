# One test executable per kinematics header (tests mirror include/conga/kinematics/).
find_package(Ceres QUIET)
conga_add_test(kinematics_joint_test SOURCES joint_test.cpp)
conga_add_test(kinematics_link_inertial_test SOURCES link_inertial_test.cpp)
conga_add_test(kinematics_motor_parts_test SOURCES motor_parts_test.cpp)
conga_add_test(kinematics_twist_test SOURCES twist_test.cpp)
conga_add_test(kinematics_chain_test SOURCES chain_test.cpp)
conga_add_test(kinematics_sincos_test SOURCES sincos_test.cpp)
if(Ceres_FOUND)
  # float and ceres::Jet instantiations of every Chain member (needs only ceres/jet.h).
  conga_add_test(kinematics_scalar_types_test SOURCES scalar_types_test.cpp LIBS Ceres::ceres)
endif()
