cmake_minimum_required(VERSION 3.25)
project(conga VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Conformal geometric algebra for robotics: the cooperative dual-task space")

# Tests, examples and benchmarks are ours to build only when conga is the top-level project;
# a consumer that pulls conga in with add_subdirectory or FetchContent gets the library alone.
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" CONGA_IS_TOP_LEVEL)
option(CONGA_BUILD_TESTS "Build the test suite" ${CONGA_IS_TOP_LEVEL})
option(CONGA_BUILD_EXAMPLES "Build the example programs" ${CONGA_IS_TOP_LEVEL})
option(CONGA_BUILD_BENCHMARKS "Build the benchmarks" ${CONGA_IS_TOP_LEVEL})
option(CONGA_WERROR "Treat warnings as errors in conga's own targets" OFF)
option(CONGA_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Our own targets compile as strict ISO C++20 (-std=c++20, not gnu++20), the dialect -Wpedantic
# checks. This is a plain variable of our build only; consumers get cxx_std_20 and nothing else.
if(CONGA_IS_TOP_LEVEL AND NOT DEFINED CMAKE_CXX_EXTENSIONS)
  set(CMAKE_CXX_EXTENSIONS OFF)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(conga_warnings)
include(conga_gcc_heap)
# Our own targets only (cmake/conga_gcc_heap.cmake says why); a consumer's flags are the consumer's.
option(CONGA_GCC_LARGE_HEAP "Let g++ grow its heap to 1 GB before collecting (faster builds)" ON)
if(CONGA_IS_TOP_LEVEL AND CONGA_GCC_LARGE_HEAP)
  conga_gcc_large_heap()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# ---- the header-only core -------------------------------------------------------------------
add_library(conga INTERFACE)
add_library(conga::conga ALIAS conga)
set_target_properties(conga PROPERTIES EXPORT_NAME conga)
target_compile_features(conga INTERFACE cxx_std_20)
target_include_directories(conga INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(conga INTERFACE Eigen3::Eigen)
set(CONGA_EXPORTED_TARGETS conga)

# ---- compiled components (each optional, found dependencies decide) --------------------------
add_subdirectory(src)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/robots)
  install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/conga/robots)
endif()
# The core goes into congaTargets.cmake; each compiled component into its own
# conga_<component>Targets.cmake, so that congaConfig.cmake loads a component (and looks for its
# dependencies: urdfdom, Ceres, ...) only when it was installed and is asked for.
set(CONGA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/conga)
install(TARGETS conga EXPORT congaTargets)
install(EXPORT congaTargets NAMESPACE conga:: DESTINATION ${CONGA_INSTALL_CMAKEDIR})
set(CONGA_INSTALLED_COMPONENTS)
foreach(target IN LISTS CONGA_EXPORTED_TARGETS)
  if(target STREQUAL "conga")
    continue()
  endif()
  # The component's name is the target's EXPORT_NAME (conga_urdf exports as conga::urdf).
  get_target_property(component ${target} EXPORT_NAME)
  if(NOT component)
    string(REGEX REPLACE "^conga_" "" component ${target})
  endif()
  install(TARGETS ${target} EXPORT conga_${component}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT conga_${component}Targets NAMESPACE conga::
          DESTINATION ${CONGA_INSTALL_CMAKEDIR})
  list(APPEND CONGA_INSTALLED_COMPONENTS ${component})
endforeach()
message(STATUS "conga: installable components: ${CONGA_INSTALLED_COMPONENTS}")
set(CONGA_INSTALL_ROBOTSDIR ${CMAKE_INSTALL_DATADIR}/conga/robots)
configure_package_config_file(cmake/congaConfig.cmake.in
    ${PROJECT_BINARY_DIR}/congaConfig.cmake
    INSTALL_DESTINATION ${CONGA_INSTALL_CMAKEDIR}
    PATH_VARS CONGA_INSTALL_ROBOTSDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/congaConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/congaConfig.cmake ${PROJECT_BINARY_DIR}/congaConfigVersion.cmake
        DESTINATION ${CONGA_INSTALL_CMAKEDIR})

# The benchmarks register short smoke tests of their own (CONGA_BENCHMARK_SMOKE_TESTS), which
# ctest also runs in a build without the test suite (CI's peers stage).
if(CONGA_BUILD_TESTS OR CONGA_BUILD_BENCHMARKS)
  enable_testing()
endif()
if(CONGA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(CONGA_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CONGA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# scripts/demo.sh reads the demo program's path from here (examples/ defines conga_demo).
if(TARGET conga_demo)
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/conga_demo_path.txt CONTENT "$<TARGET_FILE:conga_demo>")
else()
  file(REMOVE ${PROJECT_BINARY_DIR}/conga_demo_path.txt)
endif()
