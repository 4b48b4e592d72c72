# The malformed-input table (docs/architecture.md): every input format, every failure an InputError.
lwrl_test(test_malformed_inputs SOURCES test_malformed_inputs.cpp
  LIBS lwrl_core lwrl_scenario lwrl_ctm lwrl_freeway lwrl_bay_bridge lwrl_painter)
