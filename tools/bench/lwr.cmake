# Godunov cell updates per second (tools/bench.sh godunov).
find_package(benchmark REQUIRED)
add_executable(bench_godunov ${CMAKE_CURRENT_LIST_DIR}/bench_godunov.cpp)
target_link_libraries(bench_godunov PRIVATE lwrl_lwr lwrl_bay_bridge benchmark::benchmark)
lwrl_warnings(bench_godunov)
