# One test executable per sim header (tests mirror include/conga/sim/).
foreach(name plant rigid_plate_plant)
  conga_add_test(sim_${name}_test SOURCES ${name}_test.cpp)
endforeach()
