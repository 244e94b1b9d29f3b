# conga::urdf — serial chains from URDF files. Needs urdfdom (Debian: liburdfdom-dev), whose CMake
# config defines the imported targets urdfdom::urdfdom_model (and _world, _sensor, _model_state)
# and pulls in console_bridge::console_bridge and urdfdom_headers::urdfdom_headers.
find_package(urdfdom QUIET)
if(NOT urdfdom_FOUND OR NOT TARGET urdfdom::urdfdom_model)
  message(STATUS "conga: urdfdom not found; the conga::urdf component is not built")
  return()
endif()

# Kept in a variable so that the fuzz target can compile the same sources with its own
# instrumentation (fuzz/CMakeLists.txt).
set(CONGA_URDF_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/chain_description.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/console_capture.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/inertia.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/load_chain.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/load_chain_description.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/load_error.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/xml_precheck.cpp)

add_library(conga_urdf ${CONGA_URDF_SOURCES})
add_library(conga::urdf ALIAS conga_urdf)
set_target_properties(conga_urdf PROPERTIES EXPORT_NAME urdf POSITION_INDEPENDENT_CODE ON)
target_link_libraries(conga_urdf
    PUBLIC conga::conga
    PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge)
conga_target_warnings(conga_urdf)

set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} conga_urdf PARENT_SCOPE)

if(CONGA_FUZZ)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_BINARY_DIR}/fuzz)
endif()
