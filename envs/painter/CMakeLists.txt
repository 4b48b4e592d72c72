# envs/painter: the interior-domain painter env (on-ramp actions, target density images).
add_library(lwrl_painter STATIC painter.cpp target_image.cpp)
target_include_directories(lwrl_painter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_painter PUBLIC lwrl_core lwrl_lwr)
lwrl_warnings(lwrl_painter)
lwrl_register_env(lwrl_painter register_painter.cpp)
