# One program for the folder (lwrl_test_suite), a ctest entry per test file.
lwrl_test_suite(test_nets TORCH LIBS lwrl_nets
  TESTS test_mlp.cpp test_conv1d_encoder.cpp test_ramp_heads.cpp)
