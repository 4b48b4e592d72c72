cmake_minimum_required(VERSION 3.20)
project(lwrl LANGUAGES C CXX VERSION 0.1.0)

# Options (docs/architecture.md): MPI is built when found, tests and benchmarks can be switched off.
option(LWRL_BUILD_TESTS "Build the gtest suite" ON)
option(LWRL_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(LWRL_BUILD_FUZZ "Build the libFuzzer targets in tools/fuzz (clang only)" OFF)
set(LWRL_WITH_MPI "AUTO" CACHE STRING "MPI support: AUTO, ON or OFF")
set(LWRL_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code for the whole tree: the same objects serve the command, the tests
# and the Python module (a shared object), so every source is compiled once.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Executables too are compiled -fPIC (not -fPIE), so that they reuse the libraries' precompiled
# torch header (gcc refuses a header precompiled with other code-generation flags).
set(CMAKE_CXX_COMPILE_OPTIONS_PIE ${CMAKE_CXX_COMPILE_OPTIONS_PIC})
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # ccache caches a unit compiled with a precompiled header (-include) only when sloppy about
  # the header's defines and time macros; without it every torch unit was compiled again.
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
endif()

# ld.gold (binutils, like the default ld.bfd) links a torch program in 0.3 s instead of 1.6 s.
option(LWRL_USE_GOLD "Link with ld.gold when the compiler accepts -fuse-ld=gold" ON)
if(LWRL_USE_GOLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold LWRL_HAVE_GOLD)
  if(LWRL_HAVE_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

if(LWRL_SANITIZE)
  add_compile_options(-fsanitize=${LWRL_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${LWRL_SANITIZE})
endif()

# Torch: Debian's libtorch-dev, or a pip wheel via
#   -DCMAKE_PREFIX_PATH=$(python3 -c 'import torch;print(torch.utils.cmake_prefix_path)')
find_package(Torch REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

if(NOT LWRL_WITH_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(LWRL_HAVE_MPI ON)
  elseif(LWRL_WITH_MPI STREQUAL "ON")
    message(FATAL_ERROR "LWRL_WITH_MPI=ON but MPI was not found")
  endif()
endif()

include(cmake/lwrl.cmake)

add_subdirectory(core)
add_subdirectory(envs)
add_subdirectory(nets)
add_subdirectory(agents)
add_subdirectory(algos)
add_subdirectory(experiments)
add_subdirectory(tools)
if(LWRL_BUILD_FUZZ)
  add_subdirectory(tools/fuzz)
endif()

if(LWRL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

add_subdirectory(python)  # the Python module lwrl, when pybind11 is found
