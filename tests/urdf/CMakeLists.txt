# Tests of conga::urdf, one file per header (plus the Panda model files), in one program.
if(NOT TARGET conga::urdf)
  message(STATUS "conga: conga::urdf not built, skipping its tests")
  return()
endif()

find_package(Threads REQUIRED)
find_package(console_bridge REQUIRED)  # the test checks that the loader restores its handler

find_package(nlohmann_json 3 REQUIRED)
conga_add_test_group(urdf_tests
    TESTS load_error chain_description load_chain_description load_chain robot_files
    LIBS conga::urdf console_bridge::console_bridge Threads::Threads nlohmann_json::nlohmann_json)
