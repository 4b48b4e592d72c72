# envs/scenario: freeway corridor data (Scenario), YAML form, BeATS XML importer, built-in i210e.
file(GLOB LWRL_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(pugixml REQUIRED)
add_library(lwrl_scenario STATIC ${LWRL_SCENARIO_SOURCES})
target_include_directories(lwrl_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_scenario PUBLIC lwrl_core PRIVATE pugixml::pugixml)
lwrl_warnings(lwrl_scenario)
