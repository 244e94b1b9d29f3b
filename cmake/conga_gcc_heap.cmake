# g++ collects the garbage of its own heap from 128 MB on and again at every doubling; a test
# translation unit of ours allocates 1.5-2 GB, and -ftime-report put those collections at 8 % of
# its compile time (tests/optim/solver_test.cpp, three alternated pairs: 1-16 % less CPU, median
# 13 %; the object file bit for bit the same; peak memory +0.25-0.4 GB). For the targets of the
# calling directory and below: conga's own build (CMakeLists.txt, CONGA_GCC_LARGE_HEAP) and the
# Python extension's (python/CMakeLists.txt), never a consumer's flags.
function(conga_gcc_large_heap)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(--param=ggc-min-expand=400 --param=ggc-min-heapsize=1048576)
  endif()
endfunction()
