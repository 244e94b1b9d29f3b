# The cooperative dual-task space on two Pandas: relative/absolute motors, pointpair and the full
# evaluation, with and without the arms' FK. DQ Robotics is timed by cdts_dqrobotics_bench.py
# (Python binding), see docs/benchmarks.md.
conga_add_benchmark(cdts_bench SOURCES cdts_bench.cpp)
