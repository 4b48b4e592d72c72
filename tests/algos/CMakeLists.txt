# One program for the folder (lwrl_test_suite), a ctest entry per test file. test_bandit needs
# lwrl_experiments, test_update_data and test_correlated_noise the pendulum env.
lwrl_test_suite(test_algos TORCH LIBS lwrl_algos lwrl_experiments lwrl_pendulum
  TESTS test_conjugate_gradient.cpp test_npo.cpp test_ppo.cpp test_vpg.cpp test_algo_config.cpp
        test_mean_bound.cpp test_bandit.cpp test_update_data.cpp test_correlated_noise.cpp)
