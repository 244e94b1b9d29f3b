# Experiment D's loop: one plant step, one 1 kHz controller call, one MPC tick, and the closed
# loop's real-time factor (docs/sim.md).
conga_add_benchmark(sim_bench SOURCES sim_bench.cpp LIBS conga::sim)
# The MuJoCo plant's step beside ours (only where the conga::mujoco component is built).
if(TARGET conga::mujoco)
  conga_add_benchmark(mujoco_plant_bench SOURCES mujoco_plant_bench.cpp LIBS conga::mujoco)
endif()
