# I-210 conv policy (obs [167, 3], 29 ramps) forward and forward+backward on a batch, and the
# exported TorchScript forward (tools/bench.sh nets).
find_package(benchmark REQUIRED)
add_executable(bench_nets ${CMAKE_CURRENT_LIST_DIR}/bench_nets.cpp)
target_link_libraries(bench_nets PRIVATE lwrl_policies benchmark::benchmark)
lwrl_use_torch(bench_nets)
lwrl_warnings(bench_nets)
