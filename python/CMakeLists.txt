# The Python extension conga._core (nanobind), built by scikit-build-core from pyproject.toml.
# conga itself is added below EXCLUDE_FROM_ALL, so only the components the extension links are
# compiled (conga::precompiled for the solver and the CDTS workspaces, conga::urdf when urdfdom
# is found); nothing of the C++ test suite, examples or benchmarks.
cmake_minimum_required(VERSION 3.25)
project(conga_python LANGUAGES CXX)

if(NOT SKBUILD)
  message(WARNING "python/CMakeLists.txt is meant to be built by `pip install .` (scikit-build-core)")
endif()

set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CONGA_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(CONGA_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
set(CONGA_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. conga EXCLUDE_FROM_ALL)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(nanobind CONFIG REQUIRED)

# One translation unit per module area, so that the two build jobs share the work evenly.
# NOMINSIZE: nanobind would compile the bindings with -Os, which also slows down the kinematics
# inlined into them; they keep the project's -O2 instead.
nanobind_add_module(_core NOMINSIZE
    src/module.cpp
    src/common.cpp
    src/algebra.cpp
    src/dense.cpp
    src/kinematics.cpp
    src/batch.cpp
    src/dynamics.cpp
    src/cdts.cpp
    src/optim.cpp
    src/residuals_77.cpp
    src/residuals_66.cpp
    src/residuals_76.cpp)
# CONGA_PYTHON_PREBUILT: the build directory of a CMake preset of this same source tree (e.g.
# build/release, after `cmake --build`). scripts/test_python.sh passes it so that the extension
# links the conga::precompiled and conga::urdf archives already compiled there (PIC static
# libraries) instead of compiling them a second time.
set(CONGA_PYTHON_PREBUILT "" CACHE PATH "conga build tree whose component archives to link")
set(prebuilt_precompiled ${CONGA_PYTHON_PREBUILT}/src/precompiled/libconga_precompiled.a)
set(prebuilt_urdf ${CONGA_PYTHON_PREBUILT}/src/urdf/libconga_urdf.a)
if(CONGA_PYTHON_PREBUILT AND EXISTS ${prebuilt_precompiled})
  message(STATUS "conga python: linking the archives of ${CONGA_PYTHON_PREBUILT}")
  add_library(conga_python_precompiled INTERFACE)
  target_link_libraries(conga_python_precompiled INTERFACE conga::conga ${prebuilt_precompiled})
  target_compile_definitions(conga_python_precompiled INTERFACE CONGA_PRECOMPILED=1)
  set(precompiled_target conga_python_precompiled)
else()
  set(precompiled_target conga::precompiled)
endif()
target_link_libraries(_core PRIVATE ${precompiled_target} Python::NumPy)
target_compile_options(_core PRIVATE -Wall -Wextra -Wpedantic)
# nanobind's own headers are not ours to keep -Wpedantic-clean: include them as system headers.
target_include_directories(_core SYSTEM PRIVATE ${nanobind_DIR}/../include
                                               ${nanobind_DIR}/../ext/robin_map/include)
if(TARGET conga::urdf)
  if(CONGA_PYTHON_PREBUILT AND EXISTS ${prebuilt_urdf})
    find_package(urdfdom REQUIRED)
    target_link_libraries(_core PRIVATE ${prebuilt_urdf} urdfdom::urdfdom_model
                                        console_bridge::console_bridge)
  else()
    target_link_libraries(_core PRIVATE conga::urdf)
  endif()
  target_compile_definitions(_core PRIVATE CONGA_PYTHON_URDF=1)
endif()
find_package(Threads REQUIRED)
target_link_libraries(_core PRIVATE Threads::Threads)
install(TARGETS _core LIBRARY DESTINATION conga COMPONENT python)

# The type stubs, generated from the compiled module's signatures and docstrings.
nanobind_add_stub(_core_stub
    MODULE _core
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi
    PYTHON_PATH $<TARGET_FILE_DIR:_core>
    DEPENDS _core)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi DESTINATION conga COMPONENT python)

# A small C++ program printing the same quantities as the bindings with every bit (hex floats);
# tests/python compares against it. Built beside the extension, never installed.
add_executable(conga_python_reference src/reference.cpp)
target_link_libraries(conga_python_reference PRIVATE ${precompiled_target})
target_compile_options(conga_python_reference PRIVATE -Wall -Wextra -Wpedantic)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/reference_path.txt
     CONTENT "$<TARGET_FILE:conga_python_reference>")
