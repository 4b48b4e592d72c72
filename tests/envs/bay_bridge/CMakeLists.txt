lwrl_test(test_bay_bridge SOURCES test_bay_bridge.cpp LIBS lwrl_bay_bridge)
