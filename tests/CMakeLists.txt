# gtest suites, one executable per unit under test, mirroring the source folders.
foreach(d core envs/lwr envs/bay_bridge envs/painter envs/scenario envs/ctm envs/freeway
          envs/pendulum agents/controllers agents/optimal agents/policies nets algos experiments tools
          reliability dist)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
