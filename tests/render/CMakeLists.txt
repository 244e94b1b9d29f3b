# Render tests: only when the component was built (OSMesa and libpng found).
if(NOT TARGET conga::render)
  message(STATUS "conga: render tests skipped (component render not built)")
  return()
endif()

add_library(conga_render_test_support STATIC render_test_support.cpp)
target_link_libraries(conga_render_test_support PUBLIC conga::render GTest::gtest)
target_include_directories(conga_render_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(conga_render_test_support
    PRIVATE CONGA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    PUBLIC CONGA_RENDER_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")
conga_target_warnings(conga_render_test_support)

conga_add_test_group(render_tests
    TESTS image compare camera scene panda_geometry chain_robot rig context meshes renderer
          renderer_golden renderer_geometry
    LIBS conga::render conga_render_test_support)
