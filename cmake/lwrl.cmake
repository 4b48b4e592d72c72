# Shared build helpers.

# Warnings for lwrl's own code (not for torch's headers, which come in as system includes).
function(lwrl_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# One precompiled torch header, built once (target lwrl_torch_pch) and reused by every
# target that includes torch: compiling <torch/torch.h> from scratch takes ~20 s per file.
function(lwrl_use_torch target)
  target_link_libraries(${target} PUBLIC ${TORCH_LIBRARIES})
  target_include_directories(${target} SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
  if(TARGET lwrl_torch_pch)
    target_precompile_headers(${target} REUSE_FROM lwrl_torch_pch)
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
  target_compile_definitions(${name} PRIVATE
    LWRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                       SKIP_RETURN_CODE ${LWRL_SKIP_CODE})
endfunction()
