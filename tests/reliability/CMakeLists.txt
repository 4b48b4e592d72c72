# The malformed-input table: every torch-free input format, every failure an InputError (the
# experiment files: tests/experiments/test_experiment_inputs.cpp).
lwrl_test(test_malformed_inputs SOURCES test_malformed_inputs.cpp
  LIBS lwrl_core lwrl_scenario lwrl_ctm lwrl_freeway lwrl_bay_bridge lwrl_painter)
