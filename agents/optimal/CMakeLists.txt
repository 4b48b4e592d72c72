# agents/optimal: optimal ramp metering as a linear program, solved with COIN-OR CLP
# (torch-free). Built only when CLP is found (Debian: coinor-libclp-dev).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CLP QUIET IMPORTED_TARGET GLOBAL clp)
endif()
if(NOT CLP_FOUND)
  message(STATUS "COIN-OR CLP not found: the optimal metering planner is not built")
  return()
endif()
message(STATUS "COIN-OR CLP ${CLP_VERSION}: building the optimal metering planner")
add_library(lwrl_optimal STATIC clp_solver.cpp lp_cache.cpp lp_isolated.cpp metering_lp.cpp
            metering_lp_build.cpp metering_lp_check.cpp metering_lp_extract.cpp metering_lp_groups.cpp metering_lp_validate.cpp
            metering_lp_warm.cpp             mpc_controller.cpp optimal_controller.cpp)
target_include_directories(lwrl_optimal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lwrl_optimal PUBLIC lwrl_freeway lwrl_ctm lwrl_core PRIVATE PkgConfig::CLP)
target_compile_definitions(lwrl_optimal INTERFACE LWRL_HAVE_OPTIMAL=1)
lwrl_warnings(lwrl_optimal)
