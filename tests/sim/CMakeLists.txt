# The sim tests, one file per header (tests mirror include/conga/sim/), in one program, plus the
# allocation tests, which replace the global allocation functions and so need programs of their
# own. COST: the runs of experiment D are the longest tests (a minute each under the sanitizers),
# so ctest starts them first.
conga_add_test_group(sim_tests
    TESTS plant rigid_plate_plant atomic_file json_writer log plate_balance_run LIBS conga::sim
    COST 30)
conga_add_test(sim_plant_allocation_test SOURCES plant_allocation_test.cpp LIBS conga::sim NO_PCH)
conga_add_test(sim_plate_balance_allocation_test SOURCES plate_balance_allocation_test.cpp
               LIBS conga::sim NO_PCH)

# Tests labelled `long`, which the test presets skip (ctest -L long runs them): conga_add_test's
# settings with the label and a longer timeout.
function(conga_add_long_test name source timeout)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE conga::sim GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  conga_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout} LABELS long)
endfunction()
# The ten-second hold, and an hour of random pushes on experiment D (CONGA_SOAK_SECONDS overrides).
conga_add_long_test(sim_rigid_plate_plant_long_test rigid_plate_plant_long_test.cpp 600)
conga_add_long_test(sim_plate_balance_soak_test plate_balance_soak_test.cpp 3600)

# MuJoCo as a second plant (component conga::mujoco): built only when the component is.
if(TARGET conga::mujoco)
  # mujoco_plant_run: experiment D on MuJoCo and on our plant.
  conga_add_test_group(sim_mujoco_tests
      TESTS mujoco_mjcf mujoco_model mujoco_plant mujoco_plant_run LIBS conga::mujoco COST 60)
  conga_add_test(sim_mujoco_plant_allocation_test SOURCES mujoco_plant_allocation_test.cpp
                 LIBS conga::mujoco NO_PCH)
endif()
