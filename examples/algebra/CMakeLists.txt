add_executable(motor_tour motor_tour.cpp)
target_link_libraries(motor_tour PRIVATE conga::conga)
conga_target_warnings(motor_tour)
add_test(NAME example_motor_tour COMMAND motor_tour)
set_tests_properties(example_motor_tour PROPERTIES PASS_REGULAR_EXPRESSION "exp\\(log\\(M\\)/2\\)\\^2 equals M: yes")

# Until the dual-arm demo exists, the demo is the algebra tour.
if(NOT TARGET conga_demo)
  add_executable(conga_demo motor_tour.cpp)
  target_link_libraries(conga_demo PRIVATE conga::conga)
endif()
