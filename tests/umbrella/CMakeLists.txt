# The umbrella test is the header-only path: it links conga::conga alone (not conga::precompiled,
# which every other test links), so every template it uses is instantiated from the headers.
add_executable(umbrella_test umbrella_test.cpp)
target_link_libraries(umbrella_test PRIVATE conga::conga GTest::gtest_main)
conga_target_warnings(umbrella_test)
gtest_discover_tests(umbrella_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
