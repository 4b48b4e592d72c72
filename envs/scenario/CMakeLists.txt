# envs/scenario: freeway corridor data (Scenario), YAML form, BeATS XML importer, built-in i210e.
add_library(lwrl_scenario STATIC scenario.cpp)
target_include_directories(lwrl_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_scenario PUBLIC lwrl_core)
lwrl_warnings(lwrl_scenario)
