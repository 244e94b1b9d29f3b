# conga::precompiled — the common instantiations of conga's templates, compiled once (issue 13): the
# built-in Panda; a double chain of 6, 7 or a run-time number of joints evaluated at its
# Configuration (forward kinematics, both Jacobians), its dynamics model and the sweep of
# gravity_torque; the solver for 6, 7, 12, 13, 14 and a run-time number of variables; the iLQR
# solver of eq. 26 for two 7-joint arms and run-time sizes; the CDTS workspace of 7 + 7, 6 + 6 and
# 7 + 6 arms and, for those rigs, the residuals' call operators at an optim::Problem's argument
# types (residuals.cpp). A target that links conga::precompiled gets CONGA_PRECOMPILED defined, under
# which the headers declare these instantiations `extern template`, so its translation units do not
# compile them again. Other sizes, argument types and scalars (float, ceres::Jet) still instantiate
# from the headers, as with conga::conga.
add_library(conga_precompiled chain.cpp dual_arm.cpp dynamics.cpp ilqr.cpp residuals.cpp robots.cpp
                              solver.cpp)
add_library(conga::precompiled ALIAS conga_precompiled)
set_target_properties(conga_precompiled PROPERTIES EXPORT_NAME precompiled
                                                   POSITION_INDEPENDENT_CODE ON)
target_link_libraries(conga_precompiled PUBLIC conga::conga)
target_compile_definitions(conga_precompiled INTERFACE CONGA_PRECOMPILED=1)
conga_target_warnings(conga_precompiled)

set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} conga_precompiled PARENT_SCOPE)
