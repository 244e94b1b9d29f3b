# One test executable per sim header (tests mirror include/conga/sim/), plus the allocation test,
# which replaces the global allocation functions and so needs a program of its own.
foreach(name plant rigid_plate_plant atomic_file json_writer log)
  conga_add_test(sim_${name}_test SOURCES ${name}_test.cpp)
endforeach()
conga_add_test(sim_plant_allocation_test SOURCES plant_allocation_test.cpp)

# The ten-second hold, labelled `long` (ctest -LE long skips it). conga_add_test's settings, plus
# the label.
add_executable(sim_rigid_plate_plant_long_test rigid_plate_plant_long_test.cpp)
target_link_libraries(sim_rigid_plate_plant_long_test PRIVATE conga::conga GTest::gtest_main)
target_include_directories(sim_rigid_plate_plant_long_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
conga_target_warnings(sim_rigid_plate_plant_long_test)
gtest_discover_tests(sim_rigid_plate_plant_long_test DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 LABELS long)

# Experiment D in closed loop (controller, MPC, plant).
conga_add_test(sim_plate_balance_run_test SOURCES plate_balance_run_test.cpp)
conga_add_test(sim_plate_balance_allocation_test SOURCES plate_balance_allocation_test.cpp)

# An hour of random pushes (CONGA_SOAK_SECONDS overrides), labelled `long` like the 10 s hold.
add_executable(sim_plate_balance_soak_test plate_balance_soak_test.cpp)
target_link_libraries(sim_plate_balance_soak_test PRIVATE conga::conga GTest::gtest_main)
target_include_directories(sim_plate_balance_soak_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
conga_target_warnings(sim_plate_balance_soak_test)
gtest_discover_tests(sim_plate_balance_soak_test DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 3600 LABELS long)
