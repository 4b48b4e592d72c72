foreach(t mlp conv1d_encoder ramp_heads)
  lwrl_test(test_${t} SOURCES test_${t}.cpp LIBS lwrl_nets)
  lwrl_use_torch(test_${t})
endforeach()
