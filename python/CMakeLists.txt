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
# g++'s garbage collection, as for conga's own targets (cmake/conga_gcc_heap.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/conga_gcc_heap.cmake)
conga_gcc_large_heap()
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
    src/batch_kernels.cpp
    src/dynamics.cpp
    src/cdts.cpp
    src/optim.cpp
    src/ilqr.cpp
    src/sim.cpp
    src/residuals_77.cpp
    src/residuals_66.cpp
    src/residuals_76.cpp)
# The batch loops (src/batch_kernels.cpp: a portable and an AVX2 + FMA copy, chosen at run time)
# at -O3: it changes no result (no -ffast-math), and the loop over configurations gains from it
# (docs/python.md: the C++ loop's measurements). The last -O on the command line wins.
set_source_files_properties(src/batch_kernels.cpp PROPERTIES COMPILE_OPTIONS -O3)
# CONGA_PYTHON_PREBUILT: the build directory of a CMake preset of this same source tree (e.g.
# build/release, after `cmake --build`). scripts/test_python.sh passes it so that the extension
# links the component archives already compiled there (PIC static libraries: conga::precompiled,
# and conga::sim, conga::urdf, conga::render, conga::mujoco when this configuration has them)
# instead of compiling them a second time. A component whose archive is missing there is compiled
# here.
set(CONGA_PYTHON_PREBUILT "" CACHE PATH "conga build tree whose component archives to link")
# conga_python_component(<component>): sets conga_python_<component> to the target to link: an
# imported archive of CONGA_PYTHON_PREBUILT carrying the usage requirements of conga_<component>
# (its dependencies on other components mapped to their imported archives), or conga::<component>.
function(conga_python_component component)
  set(archive ${CONGA_PYTHON_PREBUILT}/src/${component}/libconga_${component}.a)
  if(NOT CONGA_PYTHON_PREBUILT OR NOT EXISTS ${archive})
    set(conga_python_${component} conga::${component} PARENT_SCOPE)
    return()
  endif()
  set(imported conga_python_prebuilt_${component})
  add_library(${imported} STATIC IMPORTED)
  set_target_properties(${imported} PROPERTIES IMPORTED_LOCATION ${archive})
  foreach(property INTERFACE_LINK_LIBRARIES INTERFACE_INCLUDE_DIRECTORIES
                   INTERFACE_SYSTEM_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS)
    get_target_property(value conga_${component} ${property})
    if(value)
      foreach(other precompiled sim urdf render)
        if(TARGET conga_python_prebuilt_${other})
          list(TRANSFORM value REPLACE "^conga::${other}$" conga_python_prebuilt_${other})
        endif()
      endforeach()
      set_target_properties(${imported} PROPERTIES ${property} "${value}")
    endif()
  endforeach()
  message(STATUS "conga python: linking ${archive}")
  set(conga_python_${component} ${imported} PARENT_SCOPE)
endfunction()

conga_python_component(precompiled)
conga_python_component(sim)
target_link_libraries(_core PRIVATE ${conga_python_precompiled} ${conga_python_sim} Python::NumPy)
target_compile_options(_core PRIVATE -Wall -Wextra -Wpedantic -Werror)
# nanobind's own headers are not ours to keep -Wpedantic-clean: include them as system headers.
target_include_directories(_core SYSTEM PRIVATE ${nanobind_DIR}/../include
                                               ${nanobind_DIR}/../ext/robin_map/include)
if(TARGET conga::urdf)
  # The urdf archive's usage requirements name urdfdom's imported targets: find them here too.
  find_package(urdfdom REQUIRED)
  conga_python_component(urdf)
  target_link_libraries(_core PRIVATE ${conga_python_urdf})
  target_compile_definitions(_core PRIVATE CONGA_PYTHON_URDF=1)
endif()
if(TARGET conga::render)
  conga_python_component(render)
  target_sources(_core PRIVATE src/render.cpp)
  target_link_libraries(_core PRIVATE ${conga_python_render})
  target_compile_definitions(_core PRIVATE CONGA_PYTHON_RENDER=1)
endif()
if(TARGET conga::mujoco)
  conga_python_component(mujoco)
  target_link_libraries(_core PRIVATE ${conga_python_mujoco})
  target_compile_definitions(_core PRIVATE CONGA_PYTHON_MUJOCO=1)
endif()
if(TARGET conga::ceres)
  # Header-only: the back-end's templates are compiled in src/ceres.cpp against Ceres itself.
  find_package(Ceres 2.1 REQUIRED)
  target_sources(_core PRIVATE src/ceres.cpp)
  target_link_libraries(_core PRIVATE Ceres::ceres)
  target_compile_definitions(_core PRIVATE CONGA_PYTHON_CERES=1)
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
add_executable(conga_python_reference src/reference.cpp src/reference_sim.cpp
                                      src/batch_kernels.cpp)
target_link_libraries(conga_python_reference PRIVATE ${conga_python_precompiled}
                                                     ${conga_python_sim})
target_compile_options(conga_python_reference PRIVATE -Wall -Wextra -Wpedantic -Werror)
if(TARGET conga::ceres)
  target_link_libraries(conga_python_reference PRIVATE Ceres::ceres)
  target_compile_definitions(conga_python_reference PRIVATE CONGA_PYTHON_CERES=1)
endif()
if(TARGET conga::render)
  target_link_libraries(conga_python_reference PRIVATE ${conga_python_render})
  target_compile_definitions(conga_python_reference PRIVATE CONGA_PYTHON_RENDER=1)
endif()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/reference_path.txt
     CONTENT "$<TARGET_FILE:conga_python_reference>")
