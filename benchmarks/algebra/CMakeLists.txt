conga_add_benchmark(algebra_products_bench SOURCES products_bench.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/exp_log_bench.cpp)
  conga_add_benchmark(algebra_exp_log_bench SOURCES exp_log_bench.cpp)
endif()
