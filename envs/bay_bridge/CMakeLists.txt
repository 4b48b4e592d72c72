# envs/bay_bridge: the I-80 W Bay Bridge outflow tracking env on the Godunov LWR simulator.
add_library(lwrl_bay_bridge STATIC bay_bridge.cpp)
target_include_directories(lwrl_bay_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_bay_bridge PUBLIC lwrl_core lwrl_lwr)
lwrl_warnings(lwrl_bay_bridge)
lwrl_register_env(lwrl_bay_bridge register_bay_bridge.cpp)
