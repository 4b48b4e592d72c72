foreach(t experiment_files experiment_inputs generalist section_readers training_runs update_order)
  lwrl_test(test_${t} SOURCES test_${t}.cpp LIBS lwrl_experiments)
  lwrl_use_torch(test_${t})
endforeach()
