lwrl_test(test_ctm SOURCES test_ctm.cpp LIBS lwrl_ctm lwrl_scenario)
lwrl_test(test_ctm_inputs SOURCES test_ctm_inputs.cpp LIBS lwrl_ctm lwrl_scenario)
lwrl_test(test_split_solver SOURCES test_split_solver.cpp LIBS lwrl_ctm lwrl_scenario)
lwrl_test(test_multi_class SOURCES test_multi_class.cpp LIBS lwrl_ctm lwrl_scenario)
