conga_add_test(umbrella_test SOURCES umbrella_test.cpp)
