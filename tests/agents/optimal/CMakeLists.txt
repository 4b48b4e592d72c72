if(TARGET lwrl_optimal)  # built only with COIN-OR CLP
  lwrl_test(test_optimal SOURCES test_optimal.cpp LIBS lwrl_optimal lwrl_controllers lwrl_freeway)
  lwrl_test(test_lp_cache SOURCES test_lp_cache.cpp LIBS lwrl_optimal)
  # The LP tests measure solves: no reuse from an earlier run.
  set_property(TEST test_optimal APPEND PROPERTY ENVIRONMENT "LWRL_CACHE_DIR=off")
endif()
