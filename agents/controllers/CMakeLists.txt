# agents/controllers: NoRM, fixed-rate, ALINEA and HERO ramp-metering controllers (torch-free).
add_library(lwrl_controllers STATIC controllers.cpp hero.cpp residual_metering.cpp)
target_include_directories(lwrl_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_controllers PUBLIC lwrl_freeway lwrl_core)
lwrl_warnings(lwrl_controllers)
