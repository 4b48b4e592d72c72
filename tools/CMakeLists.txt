# The lwrl command and the benchmarks.
add_subdirectory(lwrl)
if(LWRL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
