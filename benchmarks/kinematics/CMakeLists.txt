# Forward kinematics and Jacobians of the Panda: conga beside Orocos KDL and Pinocchio (when
# found), in one program so that the numbers share a run.
conga_add_benchmark(kinematics_bench SOURCES kinematics_bench.cpp PEERS kdl pinocchio)

# The compile-time translation unit (timed by scripts/measure_compile_time.sh); built here so it
# keeps compiling warnings-clean.
add_executable(compile_time_panda compile_time_panda.cpp)
target_link_libraries(compile_time_panda PRIVATE conga::conga)
conga_target_warnings(compile_time_panda)
