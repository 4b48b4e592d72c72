lwrl_test(test_pendulum SOURCES test_pendulum.cpp LIBS lwrl_pendulum)
