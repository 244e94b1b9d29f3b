# The paper's experiments (section IV and Fig. 2) as programs; tests/examples asserts their
# claims. Each program is a thin main() around examples/experiments/<name>.hpp, which the demo
# (examples/demo) and the tests share.
include(${PROJECT_SOURCE_DIR}/examples/common/experiments.cmake)
foreach(experiment reach_point reach_circle align_axes reach_plane)
  add_executable(${experiment} ${experiment}.cpp)
  conga_example_experiment_setup(${experiment})
endforeach()
if(NOT TARGET conga::render)
  message(STATUS "conga: the experiment programs are built without pictures (--png says that "
                 "conga::render is missing)")
endif()
