# conga::sim — the simulated dual-Franka torque loop (docs/sim.md): conga's own plant and the
# experiment-D controller, compiled once. Their headers declare concrete classes for the two
# Pandas; compiling them here keeps the CDTS, OCP and solver instantiations (about 30 s of
# compiler time per translation unit) out of every program that uses them. Needs only the core.
add_library(conga_sim
    plate_balance_controller.cpp
    plate_grasp_configuration.cpp
    rigid_plate_plant.cpp)
add_library(conga::sim ALIAS conga_sim)
set_target_properties(conga_sim PROPERTIES EXPORT_NAME sim POSITION_INDEPENDENT_CODE ON)
target_link_libraries(conga_sim PUBLIC conga::conga)
conga_target_warnings(conga_sim)

set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} conga_sim PARENT_SCOPE)
