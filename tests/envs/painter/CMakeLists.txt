lwrl_test(test_painter SOURCES test_painter.cpp LIBS lwrl_painter)
