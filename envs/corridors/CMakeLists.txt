# envs/corridors: a set of freeway corridors as one env, for the generalist policy (torch-free).
add_library(lwrl_corridors STATIC corridor_set.cpp)
target_include_directories(lwrl_corridors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_corridors PUBLIC lwrl_controllers lwrl_freeway lwrl_core)
lwrl_warnings(lwrl_corridors)
lwrl_register_env(lwrl_corridors register_corridors.cpp)
