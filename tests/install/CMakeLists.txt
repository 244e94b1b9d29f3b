# A separate project that uses an *installed* conga, as a user would:
#
#   cmake --install build/release --prefix /tmp/conga-prefix
#   cmake -S tests/install -B /tmp/consumer -DCMAKE_PREFIX_PATH=/tmp/conga-prefix \
#         [-DCONGA_TEST_COMPONENTS="urdf;render"]
#   cmake --build /tmp/consumer && /tmp/consumer/app
#
# .ci/run does exactly this. It is not part of conga's own build. Building the project also
# builds and RUNS the user guide's programs (docs/guide/examples/*.cpp, see guide_program below):
# a guide program that fails to compile, link or run fails `cmake --build`.
cmake_minimum_required(VERSION 3.25)
project(conga_install_test LANGUAGES CXX)

set(CONGA_TEST_COMPONENTS "" CACHE STRING "conga components that must be found and link")
option(CONGA_TEST_EXPECT_ROBOTS "The installation must hold the robot descriptions" ON)

# Deliberately no CMAKE_CXX_STANDARD here: conga::conga must carry C++20 by itself.
find_package(conga 0.1 REQUIRED)
message(STATUS "consumer: found conga ${conga_VERSION} in ${conga_DIR}")

# conga must not push compile flags (warnings, sanitizers, -O levels) onto its users.
get_target_property(conga_options conga::conga INTERFACE_COMPILE_OPTIONS)
if(conga_options)
  message(FATAL_ERROR "conga::conga forces compile options on consumers: ${conga_options}")
endif()
if(CONGA_TEST_EXPECT_ROBOTS AND NOT IS_DIRECTORY "${conga_ROBOTS_DIR}")
  message(FATAL_ERROR "conga_ROBOTS_DIR is not a directory: '${conga_ROBOTS_DIR}'")
endif()

add_executable(app main.cpp)
target_link_libraries(app PRIVATE conga::conga)

# The programs scripts/measure_compile_time.sh times (a user's translation units): the Panda's
# dynamics and a cooperative dual-arm solve on the core, FK from URDF with conga::urdf below.
add_executable(panda_dynamics compile_time/panda_dynamics.cpp)
target_link_libraries(panda_dynamics PRIVATE conga::conga)
add_executable(dual_arm_solve compile_time/dual_arm_solve.cpp)
target_link_libraries(dual_arm_solve PRIVATE conga::conga)

# Components: found by name, each brings its dependencies, and links into a program.
if(CONGA_TEST_COMPONENTS)
  find_package(conga 0.1 REQUIRED COMPONENTS ${CONGA_TEST_COMPONENTS})
  set(component_targets)
  foreach(component IN LISTS CONGA_TEST_COMPONENTS)
    if(NOT conga_${component}_FOUND OR NOT TARGET conga::${component})
      message(FATAL_ERROR "conga component ${component} was not found")
    endif()
    list(APPEND component_targets conga::${component})
  endforeach()
  message(STATUS "consumer: components ${CONGA_TEST_COMPONENTS} found")
  add_executable(app_components components.cpp)
  target_link_libraries(app_components PRIVATE conga::conga ${component_targets})
  foreach(component IN LISTS CONGA_TEST_COMPONENTS)
    string(TOUPPER ${component} upper)
    target_compile_definitions(app_components PRIVATE CONGA_TEST_HAS_${upper}=1)
  endforeach()
  target_compile_definitions(app_components PRIVATE CONGA_TEST_ROBOTS_DIR="${conga_ROBOTS_DIR}")
  # The same dual-arm program on the precompiled instantiations (extern templates).
  if("precompiled" IN_LIST CONGA_TEST_COMPONENTS)
    add_executable(dual_arm_solve_precompiled compile_time/dual_arm_solve.cpp)
    target_link_libraries(dual_arm_solve_precompiled PRIVATE conga::precompiled)
  endif()
  if("urdf" IN_LIST CONGA_TEST_COMPONENTS)
    add_executable(urdf_fk compile_time/urdf_fk.cpp)
    target_link_libraries(urdf_fk PRIVATE conga::urdf)
  endif()
endif()

# The user guide (docs/guide/): every code block of a page is one of these programs, compiled
# here against the installed package and run as a POST_BUILD step. Configuring checks that each
# page still shows its program verbatim, so page and program cannot drift apart.
set(guide_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../docs/guide")
function(guide_program name)
  cmake_parse_arguments(ARG "" "" "LIBS;ARGS" ${ARGN})
  file(READ "${guide_dir}/examples/${name}.cpp" program)
  file(READ "${guide_dir}/${name}.md" page)
  string(FIND "${page}" "${program}" position)
  if(position EQUAL -1)
    message(FATAL_ERROR "docs/guide/${name}.md does not show docs/guide/examples/${name}.cpp "
                        "verbatim (copy the program into the page's code block)")
  endif()
  add_executable(guide_${name} "${guide_dir}/examples/${name}.cpp")
  target_link_libraries(guide_${name} PRIVATE conga::conga ${ARG_LIBS})
  add_custom_command(TARGET guide_${name} POST_BUILD
                     COMMAND guide_${name} ${ARG_ARGS}
                     COMMENT "guide: running docs/guide/examples/${name}.cpp")
endfunction()
guide_program(kinematics)
guide_program(eigen_interop)
guide_program(torque_controller)
guide_program(dual_arm)
guide_program(custom_residual)
if(urdf IN_LIST CONGA_TEST_COMPONENTS)
  guide_program(load_urdf LIBS conga::urdf)
  target_compile_definitions(guide_load_urdf PRIVATE CONGA_GUIDE_ROBOTS_DIR="${conga_ROBOTS_DIR}")
endif()
if(ceres IN_LIST CONGA_TEST_COMPONENTS)
  guide_program(ceres_backend LIBS conga::ceres)
endif()
if(render IN_LIST CONGA_TEST_COMPONENTS)
  guide_program(render_picture LIBS conga::render
                ARGS "${CMAKE_CURRENT_BINARY_DIR}/guide_render_picture.png")
endif()

# Asking for a component that does not exist must fail cleanly, not half-load.
find_package(conga 0.1 QUIET COMPONENTS no_such_component)
if(conga_FOUND)
  message(FATAL_ERROR "find_package(conga COMPONENTS no_such_component) claimed success")
endif()
