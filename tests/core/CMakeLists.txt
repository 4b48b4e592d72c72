foreach(t advantage running_mean_std vec_env config checkpoint csv)
  lwrl_test(test_${t} SOURCES test_${t}.cpp LIBS lwrl_core)
endforeach()
