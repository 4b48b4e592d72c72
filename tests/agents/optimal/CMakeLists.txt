if(TARGET lwrl_optimal)  # built only with COIN-OR CLP
  lwrl_test(test_optimal SOURCES test_optimal.cpp LIBS lwrl_optimal lwrl_controllers lwrl_freeway)
endif()
