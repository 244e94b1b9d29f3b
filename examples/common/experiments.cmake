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
