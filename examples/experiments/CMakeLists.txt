# The paper's experiments (section IV and Fig. 2) as programs; tests/examples asserts their
# claims. Each program is a thin main() around examples/experiments/<name>.hpp, whose definitions
# (<name>_experiment.cpp) are compiled once into conga_example_experiments, which the programs,
# the demo (examples/demo) and the tests share.
include(${PROJECT_SOURCE_DIR}/examples/common/experiments.cmake)
conga_add_example_experiments()
foreach(experiment reach_point reach_circle align_axes reach_plane)
  add_executable(${experiment} ${experiment}.cpp)
  conga_example_experiment_setup(${experiment})
  target_link_libraries(${experiment} PRIVATE conga_example_experiments)
endforeach()
if(NOT TARGET conga::render)
  message(STATUS "conga: the experiment programs are built without pictures (--png says that "
                 "conga::render is missing)")
endif()
