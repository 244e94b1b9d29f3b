# conga_demo: the paper's experiments with their claims, numbers and pictures (scripts/demo.sh and
# the README's demo command build and run it). Shares the experiments' code in
# examples/experiments/*.hpp; conga_example_experiment_setup comes from
# examples/common/experiments.cmake.
include(${PROJECT_SOURCE_DIR}/examples/common/experiments.cmake)
add_executable(conga_demo demo.cpp)
conga_example_experiment_setup(conga_demo)
target_link_libraries(conga_demo PRIVATE conga_example_experiments)
