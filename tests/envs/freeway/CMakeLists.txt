lwrl_test(test_freeway SOURCES test_freeway.cpp LIBS lwrl_freeway)
