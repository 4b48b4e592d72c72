# lwrl_dist: the communicator of distributed training. The MPI implementation is compiled only
# when CMake found MPI (LWRL_HAVE_MPI); otherwise world() is the single process. ThreadWorld
# (R rank threads in one process) is always built.
if(LWRL_HAVE_MPI)
  add_library(lwrl_dist STATIC communicator.cpp thread_world.cpp mpi_communicator.cpp)
  target_link_libraries(lwrl_dist PRIVATE MPI::MPI_C)
  target_compile_definitions(lwrl_dist PUBLIC LWRL_HAVE_MPI=1)
else()
  add_library(lwrl_dist STATIC communicator.cpp thread_world.cpp world_local.cpp)
endif()
target_link_libraries(lwrl_dist PUBLIC Threads::Threads)
target_include_directories(lwrl_dist PUBLIC ${PROJECT_SOURCE_DIR})
lwrl_warnings(lwrl_dist)
