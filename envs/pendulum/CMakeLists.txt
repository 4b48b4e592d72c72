add_library(lwrl_pendulum STATIC pendulum.cpp)
target_include_directories(lwrl_pendulum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_pendulum PUBLIC lwrl_core)
lwrl_warnings(lwrl_pendulum)
