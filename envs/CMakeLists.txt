# envs: torch-free simulators and environments, a library per subfolder. Every subfolder with a
# CMakeLists.txt is added, so a new environment is a new folder (docs/adding_an_environment.md).
# lwrl_envs is the registry; each env folder registers its types with lwrl_register_env
# (cmake/lwrl.cmake), which also makes lwrl_envs link that env's library.
add_library(lwrl_envs STATIC registry.cpp)
target_link_libraries(lwrl_envs PUBLIC lwrl_core)
lwrl_warnings(lwrl_envs)

file(GLOB lwrl_env_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${lwrl_env_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
