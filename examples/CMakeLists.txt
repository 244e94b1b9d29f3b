# Example programs; each folder below holds one short program a user can copy.
foreach(dir experiments demo algebra kinematics cdts optim render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
