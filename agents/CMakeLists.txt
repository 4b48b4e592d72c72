# agents: controllers (torch-free: NoRM, fixed, ALINEA) and the torch policies.
foreach(d controllers policies)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
