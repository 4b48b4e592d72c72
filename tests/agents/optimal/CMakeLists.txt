if(TARGET lwrl_optimal)  # built only with COIN-OR CLP
  lwrl_test(test_optimal SOURCES test_optimal.cpp LIBS lwrl_optimal lwrl_controllers lwrl_freeway)
  lwrl_test(test_lp_cache SOURCES test_lp_cache.cpp LIBS lwrl_optimal)
  lwrl_test(test_lp_robust SOURCES test_lp_robust.cpp LIBS lwrl_optimal lwrl_controllers lwrl_freeway)
  lwrl_test(test_mpc SOURCES test_mpc.cpp LIBS lwrl_optimal lwrl_controllers lwrl_freeway)
  lwrl_test(test_lp_relaxation SOURCES test_lp_relaxation.cpp
            LIBS lwrl_optimal lwrl_controllers lwrl_freeway lwrl_scenario)
  lwrl_test(test_optimal_corpus SOURCES test_optimal_corpus.cpp
            LIBS lwrl_optimal lwrl_controllers lwrl_freeway lwrl_scenario)
  # The LP tests measure solves: no reuse from an earlier run.
  set_property(TEST test_optimal test_lp_robust test_lp_relaxation test_mpc test_optimal_corpus
               APPEND PROPERTY
               ENVIRONMENT "LWRL_CACHE_DIR=off")
endif()
