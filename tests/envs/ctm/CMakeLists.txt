lwrl_test(test_ctm SOURCES test_ctm.cpp LIBS lwrl_ctm lwrl_scenario)
