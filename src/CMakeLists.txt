# Compiled components. Each subdirectory adds its target to CONGA_EXPORTED_TARGETS (PARENT_SCOPE)
# when its dependencies are found, and says so when they are not.
foreach(component urdf render ceres)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} PARENT_SCOPE)
