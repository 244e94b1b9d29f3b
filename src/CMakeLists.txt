# Compiled components. Each subdirectory adds its target to CONGA_EXPORTED_TARGETS (PARENT_SCOPE)
# when its dependencies are found, and says so when they are not.
foreach(component precompiled sim urdf render ceres mujoco)
  add_subdirectory(${component})
endforeach()

# CONGA_COMPONENT_OPTIONS: compile options added to the compiled components only (after the build
# type's flags, so an -O given here wins). The sanitizer presets compile the suite at -O0, where
# clang is fastest, and the components at -O1: the simulation tests spend their time in
# conga::sim's controller and plant, which run ~10x slower at -O0 under ASan.
set(CONGA_COMPONENT_OPTIONS "" CACHE STRING "Extra compile options for conga's compiled components")
foreach(target conga_precompiled conga_sim conga_urdf conga_render conga_mujoco)
  if(TARGET ${target})
    target_compile_options(${target} PRIVATE ${CONGA_COMPONENT_OPTIONS})
  endif()
endforeach()
set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} PARENT_SCOPE)
