# agents/policies: GaussianPolicy, baselines, TorchScript export and the TorchScript controller.
add_library(lwrl_policies STATIC policy_config.cpp gaussian_policy.cpp baseline.cpp export.cpp
            transfer.cpp)
target_link_libraries(lwrl_policies PUBLIC lwrl_nets lwrl_core_torch Eigen3::Eigen)
lwrl_use_torch(lwrl_policies)
lwrl_warnings(lwrl_policies)
