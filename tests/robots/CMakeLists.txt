# Tests of the built-in robots (tests mirror include/conga/robots/).
find_package(nlohmann_json 3 QUIET)
find_package(Ceres QUIET)
if(nlohmann_json_FOUND)
  conga_add_test(robots_franka_panda_test SOURCES franka_panda_test.cpp
                 LIBS nlohmann_json::nlohmann_json $<$<BOOL:${Ceres_FOUND}>:Ceres::ceres>)
  if(Ceres_FOUND)
    target_compile_definitions(robots_franka_panda_test PRIVATE CONGA_TEST_HAVE_CERES=1)
  endif()
else()
  message(WARNING "conga: nlohmann-json3-dev not found, the Panda oracle test is skipped")
endif()
conga_add_test(robots_dual_panda_rig_test SOURCES dual_panda_rig_test.cpp)
