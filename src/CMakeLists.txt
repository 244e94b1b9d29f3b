# Compiled components. Each subdirectory adds its target to CONGA_EXPORTED_TARGETS (PARENT_SCOPE)
# when its dependencies are found, and says so when they are not.
foreach(component precompiled sim urdf render ceres mujoco)
  add_subdirectory(${component})
endforeach()
set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} PARENT_SCOPE)
