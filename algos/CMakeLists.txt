# algos: the sampler, advantages, and the policy-gradient algorithms (VPG, NPO: TRPO and TNPG,
# PPO with clipped surrogate or KL penalty).
add_library(lwrl_algos STATIC
  advantages.cpp algo_config.cpp algorithm.cpp conjugate_gradient.cpp npo.cpp ppo_clip.cpp
  ppo_penalty.cpp sampler.cpp vpg.cpp)
target_include_directories(lwrl_algos PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_algos PUBLIC lwrl_policies lwrl_core_torch lwrl_core)
lwrl_use_torch(lwrl_algos)
lwrl_warnings(lwrl_algos)
