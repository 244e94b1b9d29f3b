if(NOT TARGET conga::render)
  return()
endif()
conga_add_benchmark(render_bench SOURCES render_bench.cpp LIBS conga::render)
