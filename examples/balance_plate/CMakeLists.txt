# Experiment D (balancing a plate): the main demo. Plots need gnuplot at run time, the video the
# renderer (conga::render) and ffmpeg (a PNG sequence without ffmpeg).
include(${PROJECT_SOURCE_DIR}/examples/common/experiments.cmake)
add_executable(balance_plate balance_plate.cpp)
conga_example_experiment_setup(balance_plate)
target_link_libraries(balance_plate PRIVATE conga::sim)
