# nets: LibTorch modules: Mlp, Conv1dEncoder, RampHeads (shared | independent | mwr).
add_library(lwrl_nets STATIC activation.cpp mlp.cpp conv1d_encoder.cpp ramp_heads.cpp)
target_link_libraries(lwrl_nets PUBLIC lwrl_core_torch)
lwrl_use_torch(lwrl_nets)
lwrl_warnings(lwrl_nets)
