# The installed finite-difference checker <conga/testing/jacobian_tester.hpp>.
conga_add_test(testing_jacobian_tester_test SOURCES jacobian_tester_test.cpp)
