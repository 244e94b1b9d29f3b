# Tests of conga::urdf, one executable per header (plus the Panda model files).
if(NOT TARGET conga::urdf)
  message(STATUS "conga: conga::urdf not built, skipping its tests")
  return()
endif()

find_package(Threads REQUIRED)
find_package(console_bridge REQUIRED)  # the test checks that the loader restores its handler

conga_add_test(urdf_load_error_test SOURCES load_error_test.cpp LIBS conga::urdf)
conga_add_test(urdf_chain_description_test SOURCES chain_description_test.cpp LIBS conga::urdf)
conga_add_test(urdf_load_chain_description_test
    SOURCES load_chain_description_test.cpp
    LIBS conga::urdf console_bridge::console_bridge Threads::Threads)
conga_add_test(urdf_load_chain_test SOURCES load_chain_test.cpp LIBS conga::urdf)

# The shipped robot files against the Pinocchio oracle and the built-in rig (reads JSON with
# nlohmann-json, Debian nlohmann-json3-dev, listed in scripts/install-deps.sh).
find_package(nlohmann_json 3 REQUIRED)
conga_add_test(urdf_robot_files_test
    SOURCES robot_files_test.cpp
    LIBS conga::urdf nlohmann_json::nlohmann_json)
