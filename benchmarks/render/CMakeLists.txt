if(NOT TARGET conga::render)
  return()
endif()
conga_add_benchmark(render_bench SOURCES render_bench.cpp LIBS conga::render)
# The test-only Panda model (DH table) of tests/render/panda_dh.hpp, until kinematics draws robots.
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
