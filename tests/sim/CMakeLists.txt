# One test executable per sim header (tests mirror include/conga/sim/), plus the allocation test,
# which replaces the global allocation functions and so needs a program of its own.
foreach(name plant rigid_plate_plant atomic_file json_writer log)
  conga_add_test(sim_${name}_test SOURCES ${name}_test.cpp)
endforeach()
conga_add_test(sim_plant_allocation_test SOURCES plant_allocation_test.cpp)
