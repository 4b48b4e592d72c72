# CTM cell updates per second and one 4.5 h I-210 NoRM episode (tools/bench.sh ctm).
find_package(benchmark REQUIRED)
add_executable(bench_ctm ${CMAKE_CURRENT_LIST_DIR}/bench_ctm.cpp)
target_link_libraries(bench_ctm PRIVATE lwrl_controllers lwrl_freeway lwrl_ctm benchmark::benchmark)
lwrl_warnings(bench_ctm)
