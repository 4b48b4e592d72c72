# Distributed training. Each gtest program runs as one process, where every test runs on the
# single-process communicator and on ThreadWorld's rank threads (tests/dist/ranks.hpp), and,
# when lwrl was built with MPI, again under `mpiexec -n 2` on MPI_COMM_WORLD. A program whose
# tests skipped exits with LWRL_SKIP_CODE (ctest: skipped). As lwrl_test_suite (cmake/lwrl.cmake),
# a program may hold several test files: every file is a ctest entry named after it (and
# <name>_mpi2) that runs the program with --lwrl_test_file=<file>.
#   lwrl_dist_test(PROGRAM TESTS test_a.cpp ... LIBS ... [TORCH])
function(lwrl_dist_test program)
  cmake_parse_arguments(T "TORCH" "" "TESTS;LIBS" ${ARGN})
  add_executable(${program} ${T_TESTS} mpi_gtest_main.cpp)
  target_link_libraries(${program} PRIVATE ${T_LIBS} lwrl_dist GTest::gtest)
  lwrl_warnings(${program})
  target_compile_definitions(${program} PRIVATE LWRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_TORCH)
    lwrl_use_torch(${program})
  else()
    lwrl_test_reuse_pch(${program})
  endif()
  lwrl_file_tests(${program} ${T_TESTS})
  foreach(f ${T_TESTS})
    get_filename_component(name ${f} NAME_WE)
    get_filename_component(file ${f} NAME)
    if(LWRL_HAVE_MPI)
      add_test(NAME ${name}_mpi2
               COMMAND ${LWRL_MPIEXEC_2} $<TARGET_FILE:${program}> --lwrl_test_file=${file})
      set_tests_properties(${name}_mpi2 PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE ${LWRL_SKIP_CODE}
                           ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};${LWRL_MPI_ENV}")
    endif()
  endforeach()
endfunction()

if(LWRL_HAVE_MPI)
  # Open MPI refuses root (CI) without these and more ranks than cores without --oversubscribe.
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpi_version
                  ERROR_QUIET)
  set(LWRL_MPIEXEC_2 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
  set(LWRL_MPI_ENV "")
  if(mpi_version MATCHES "Open MPI|OpenRTE")
    list(APPEND LWRL_MPIEXEC_2 --oversubscribe)
    # (and no CMA single-copy transport: containers often forbid the ptrace it needs)
    set(LWRL_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
  endif()
  # Under the sanitizers, Open MPI's plugins (dlopen'ed, unloaded at MPI_Finalize) leak at exit
  # in frames LeakSanitizer cannot name: the MPI runs check memory errors and undefined
  # behaviour, the single-process runs of the same tests check leaks as well.
  if(LWRL_SANITIZE)
    list(APPEND LWRL_MPI_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endif()

lwrl_dist_test(test_communicator TESTS test_communicator.cpp LIBS lwrl_core)
# The torch ones in one program (one link, one unity build).
lwrl_dist_test(test_dist_torch TORCH LIBS lwrl_core_torch lwrl_policies lwrl_experiments
               TESTS test_shard.cpp test_baseline_fit.cpp test_distributed_training.cpp)

if(LWRL_HAVE_MPI)
  # A rank that throws ends the job; the lwrl command under mpiexec (train, resume, sweep).
  add_executable(rank_failure rank_failure.cpp)
  target_link_libraries(rank_failure PRIVATE lwrl_dist)
  string(REPLACE ";" " " mpiexec_2 "${LWRL_MPIEXEC_2}")
  lwrl_test(test_mpi_cli SOURCES test_mpi_cli.cpp LIBS lwrl_core)
  target_compile_definitions(test_mpi_cli PRIVATE LWRL_BINARY="$<TARGET_FILE:lwrl>"
                             RANK_FAILURE="$<TARGET_FILE:rank_failure>"
                             LWRL_MPIEXEC_2="${mpiexec_2}")
  add_dependencies(test_mpi_cli lwrl rank_failure)
  set_tests_properties(test_mpi_cli PROPERTIES TIMEOUT 600
                       ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};${LWRL_MPI_ENV}")
endif()
