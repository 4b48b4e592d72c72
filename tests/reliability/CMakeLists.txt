# The malformed-input table: every input format, every failure an InputError.
lwrl_test(test_malformed_inputs SOURCES test_malformed_inputs.cpp
  LIBS lwrl_experiments lwrl_core lwrl_scenario lwrl_ctm lwrl_freeway lwrl_bay_bridge lwrl_painter)
lwrl_use_torch(test_malformed_inputs)
