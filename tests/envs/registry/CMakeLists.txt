# The env registry, with the documented example env (point_queue.cpp) registered by this test.
lwrl_test(test_env_registry SOURCES test_registry.cpp point_queue.cpp LIBS lwrl_envs)
