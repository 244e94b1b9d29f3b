# conga_example_experiment_setup(<target>): what a program (or test) that includes
# examples/experiments/*.hpp needs: the examples/ include path, conga, and the Ceres back-end and
# the renderer when their components were built (then CONGA_HAVE_CERES_BACKEND and
# CONGA_EXAMPLES_HAVE_RENDER are defined; without them --solver ceres and --png say what is
# missing).
include_guard(GLOBAL)
function(conga_example_experiment_setup target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_link_libraries(${target} PRIVATE conga::precompiled)
  if(TARGET conga::ceres)
    target_link_libraries(${target} PRIVATE conga::ceres)
    target_compile_definitions(${target} PRIVATE CONGA_HAVE_CERES_BACKEND=1)
  endif()
  if(TARGET conga::render)
    target_link_libraries(${target} PRIVATE conga::render)
    target_compile_definitions(${target} PRIVATE CONGA_EXAMPLES_HAVE_RENDER=1)
  endif()
  conga_target_warnings(${target})
endfunction()

# conga_add_example_experiments(): the library conga_example_experiments, the experiments'
# definitions (examples/experiments/*_experiment.cpp and examples/common/experiment.cpp) compiled
# once for the programs, the demo, their tests and the solver benchmarks. Whichever of examples/
# and benchmarks/ is configured first defines it.
function(conga_add_example_experiments)
  if(TARGET conga_example_experiments)
    return()
  endif()
  set(dir ${PROJECT_SOURCE_DIR}/examples)
  add_library(conga_example_experiments STATIC
      ${dir}/common/experiment.cpp
      ${dir}/experiments/reach_point_experiment.cpp
      ${dir}/experiments/reach_circle_experiment.cpp
      ${dir}/experiments/align_axes_experiment.cpp
      ${dir}/experiments/reach_plane_experiment.cpp)
  conga_example_experiment_setup(conga_example_experiments)
  # The experiments' solves get the components' options too (src/CMakeLists.txt).
  target_compile_options(conga_example_experiments PRIVATE ${CONGA_COMPONENT_OPTIONS})
endfunction()
