# Shared build helpers.

# Warnings for lwrl's own code (not for torch's headers, which come in as system includes).
function(lwrl_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# Unity builds (CMake UNITY_BUILD): a target's sources compiled as a few larger translation
# units, at most LWRL_UNITY_MAX sources each, in batches of even size. Worth it for torch code:
# even with the precompiled header every torch translation unit spends ~6 s (gcc 12) on the
# template instantiations the torch headers leave pending (core/torch/torch_api.hpp), and on
# emitting the same inline torch code again. -DLWRL_UNITY_BUILD=OFF compiles every source on its own (a quicker rebuild of one
# edited file).
option(LWRL_UNITY_BUILD "Compile the torch targets and the test programs as unity builds" ON)
set(LWRL_UNITY_MAX 8 CACHE STRING "Most sources in one unity translation unit")
function(lwrl_unity target)
  if(NOT LWRL_UNITY_BUILD)
    return()
  endif()
  get_target_property(srcs ${target} SOURCES)
  list(FILTER srcs INCLUDE REGEX "\\.cpp$")
  list(LENGTH srcs n)
  if(n LESS 2)
    return()
  endif()
  math(EXPR batches "(${n} + ${LWRL_UNITY_MAX} - 1) / ${LWRL_UNITY_MAX}")
  math(EXPR size "(${n} + ${batches} - 1) / ${batches}")
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH
                                             UNITY_BUILD_BATCH_SIZE ${size})
  # A source included by the unity file counts as a header for gcc, which then warns when a
  # gtest class (global) derives from a fixture in the file's anonymous namespace.
  target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
endfunction()

# One precompiled torch header (core/torch/torch_api.hpp), built once (target lwrl_torch_pch)
# and reused by every target that includes torch: parsing it takes ~20 s per file.
# Torch targets are unity builds (lwrl_unity).
function(lwrl_use_torch target)
  target_link_libraries(${target} PUBLIC ${TORCH_LIBRARIES})
  target_include_directories(${target} SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
  if(TARGET lwrl_torch_pch)
    get_target_property(reused ${target} PRECOMPILE_HEADERS_REUSE_FROM)
    if(reused)  # a test program that had the torch-free tests' header (lwrl_test_reuse_pch)
      set_property(TARGET ${target} PROPERTY PRECOMPILE_HEADERS_REUSE_FROM lwrl_torch_pch)
      add_dependencies(${target} lwrl_torch_pch)
    else()
      target_precompile_headers(${target} REUSE_FROM lwrl_torch_pch)
    endif()
  endif()
  lwrl_unity(${target})
endfunction()

# The torch-free test programs reuse the precompiled gtest header (lwrl_test_pch,
# tests/CMakeLists.txt); lwrl_use_torch replaces it with the torch one.
function(lwrl_test_reuse_pch target)
  if(TARGET lwrl_test_pch)
    target_precompile_headers(${target} REUSE_FROM lwrl_test_pch)
  endif()
endfunction()

# A gtest executable per test file: lwrl_test(NAME SOURCES... LIBS ...). Its main
# (tests/support/gtest_main.cpp) exits with LWRL_SKIP_CODE when a test called GTEST_SKIP()
# and none failed: ctest then lists it as skipped, not passed.
set(LWRL_SKIP_CODE 77)
function(lwrl_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} lwrl_gtest_main GTest::gtest)
  lwrl_warnings(${name})
  lwrl_test_reuse_pch(${name})
  target_compile_definitions(${name} PRIVATE
    LWRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                       SKIP_RETURN_CODE ${LWRL_SKIP_CODE})
endfunction()

# Several gtest files in one program, for the torch tests (one link against libtorch and one
# unity build per folder instead of one per file):
#   lwrl_test_suite(PROGRAM TESTS test_a.cpp test_b.cpp ... [SOURCES helpers.cpp] LIBS ... [TORCH])
# ctest keeps one entry per test file, named after the file (test_a, test_b), which runs
# `PROGRAM --lwrl_test_file=test_a.cpp`: only the tests defined in that file
# (tests/support/gtest_file_filter.hpp). Properties are set on those names as for lwrl_test.
function(lwrl_test_suite program)
  cmake_parse_arguments(T "TORCH" "" "TESTS;SOURCES;LIBS" ${ARGN})
  add_executable(${program} ${T_TESTS} ${T_SOURCES})
  target_link_libraries(${program} PRIVATE ${T_LIBS} lwrl_gtest_main GTest::gtest)
  lwrl_warnings(${program})
  target_compile_definitions(${program} PRIVATE
    LWRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_TORCH)
    lwrl_use_torch(${program})
  else()
    lwrl_test_reuse_pch(${program})
    lwrl_unity(${program})
  endif()
  lwrl_file_tests(${program} ${T_TESTS})
endfunction()

# One ctest entry per test file of `program`, named after the file, that runs
# `program --lwrl_test_file=FILE` (tests/support/gtest_file_filter.hpp).
function(lwrl_file_tests program)
  foreach(f ${ARGN})
    get_filename_component(name ${f} NAME_WE)
    get_filename_component(file ${f} NAME)
    add_test(NAME ${name} COMMAND ${program} --lwrl_test_file=${file})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                         SKIP_RETURN_CODE ${LWRL_SKIP_CODE})
  endforeach()
endfunction()

# Registers the env types of library `target` (docs/adding_an_environment.md):
#   lwrl_register_env(lwrl_pendulum register_pendulum.cpp)
# The sources hold LWRL_REGISTER_ENV lines (envs/registry.hpp). They are compiled as an object
# library whose object files lwrl_envs hands, through $<TARGET_OBJECTS>, to the link line of
# every program that links it: object files on a link line are always linked in full, so the
# static registrars run, whereas in a static archive nothing would reference them and the
# linker would drop them. CMake lists each object once per link line.
function(lwrl_register_env target)
  set(obj ${target}_registration)
  add_library(${obj} OBJECT ${ARGN})
  target_link_libraries(${obj} PRIVATE ${target})
  lwrl_warnings(${obj})
  target_link_libraries(lwrl_envs INTERFACE $<TARGET_OBJECTS:${obj}> ${target})
endfunction()
