# Distributed training. Each gtest program runs as one process, where every test runs on the
# single-process communicator and on ThreadWorld's rank threads (tests/dist/ranks.hpp), and,
# when lwrl was built with MPI, again under `mpiexec -n 2` on MPI_COMM_WORLD. A program whose
# tests skipped exits with LWRL_SKIP_CODE (ctest: skipped).
function(lwrl_dist_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} mpi_gtest_main.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} lwrl_dist GTest::gtest)
  lwrl_warnings(${name})
  target_compile_definitions(${name} PRIVATE LWRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                       SKIP_RETURN_CODE ${LWRL_SKIP_CODE})
  if(LWRL_HAVE_MPI)
    add_test(NAME ${name}_mpi2 COMMAND ${LWRL_MPIEXEC_2} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_mpi2 PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE ${LWRL_SKIP_CODE}
                         ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};${LWRL_MPI_ENV}")
  endif()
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

lwrl_dist_test(test_communicator SOURCES test_communicator.cpp LIBS lwrl_core)
lwrl_dist_test(test_shard SOURCES test_shard.cpp LIBS lwrl_core_torch)
lwrl_use_torch(test_shard)
lwrl_dist_test(test_baseline_fit SOURCES test_baseline_fit.cpp LIBS lwrl_policies)
lwrl_use_torch(test_baseline_fit)
lwrl_dist_test(test_distributed_training SOURCES test_distributed_training.cpp
               LIBS lwrl_experiments)
lwrl_use_torch(test_distributed_training)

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
