# The optimal metering LP of a scenario: build and solve time, LP vehicle-hours and the replay
# gap on the CTM (tools/bench_optimal.sh runs it under /usr/bin/time -v). Needs COIN-OR CLP.
if(TARGET lwrl_optimal)
  add_executable(optimal_lp_bench ${CMAKE_CURRENT_LIST_DIR}/optimal_lp_bench.cpp)
  target_link_libraries(optimal_lp_bench PRIVATE lwrl_optimal lwrl_controllers lwrl_freeway)
  lwrl_warnings(optimal_lp_bench)
endif()
