# envs/lwr: fundamental diagrams, the Godunov scheme for LWR, accidents, road randomisation.
add_library(lwrl_lwr STATIC fundamental_diagram.cpp godunov.cpp road.cpp accidents.cpp)
target_include_directories(lwrl_lwr PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_lwr PUBLIC lwrl_core)
lwrl_warnings(lwrl_lwr)
