# The README quickstart is compiled and run; its output is checked.
add_executable(quickstart ${PROJECT_SOURCE_DIR}/tests/quickstart/quickstart.cpp)
target_link_libraries(quickstart PRIVATE conga::conga)
conga_target_warnings(quickstart)
add_test(NAME readme_quickstart COMMAND quickstart)
set_tests_properties(readme_quickstart PROPERTIES PASS_REGULAR_EXPRESSION
  "point  -> \\(1.000, 1.000, 0.500\\).*line direction -> \\(0.000, 1.000, 0.000\\).*circle centre -> \\(1.000, 0.000, 0.500\\), radius 0.200.*exp\\(log\\(M2\\)\\) == M2: yes")
