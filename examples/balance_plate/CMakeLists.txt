# Experiment D (balancing a plate): the main demo. Plots need gnuplot at run time, the video the
# renderer (conga::render) and ffmpeg (a PNG sequence without ffmpeg).
include(${PROJECT_SOURCE_DIR}/examples/common/experiments.cmake)
add_executable(balance_plate balance_plate.cpp)
conga_example_experiment_setup(balance_plate)
target_link_libraries(balance_plate PRIVATE conga::sim)
# --plant mujoco: experiment D on MuJoCo, where the component is built.
if(TARGET conga::mujoco)
  target_link_libraries(balance_plate PRIVATE conga::mujoco)
  target_compile_definitions(balance_plate PRIVATE CONGA_EXAMPLES_HAVE_MUJOCO=1)
endif()
