# Every registered environment against the Env contract.
lwrl_test(test_env_conformance SOURCES test_env_conformance.cpp LIBS lwrl_envs)
