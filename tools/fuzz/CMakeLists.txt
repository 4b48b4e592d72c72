# libFuzzer targets for the torch-free inputs (docs/architecture.md): YAML configs and env sections,
# scenario YAML, BeATS XML, target images (PGM / CSV). Needs clang (libclang-rt-14-dev).
#
# Standalone (what tools/fuzz.sh does):
#   CC=clang CXX=clang++ cmake -S tools/fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
# In the main tree, with clang as the compiler: add_subdirectory(tools/fuzz) when LWRL_BUILD_FUZZ.
#
# The lwrl sources the targets exercise are compiled here again with coverage instrumentation
# and ASan/UBSan (lwrl_fuzz_sources), so the fuzzer sees their branches.
cmake_minimum_required(VERSION 3.20)
if(NOT DEFINED PROJECT_NAME)
  project(lwrl_fuzz LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  endif()
  find_package(yaml-cpp REQUIRED)
  find_package(spdlog REQUIRED)
  find_package(fmt REQUIRED)
  find_package(Threads REQUIRED)
endif()
find_package(pugixml REQUIRED)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "tools/fuzz: libFuzzer needs clang (got ${CMAKE_CXX_COMPILER_ID}); fuzz targets skipped")
  return()
endif()

get_filename_component(LWRL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(LWRL_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the fuzz build")
set(fuzz_flags -g -O1 -fno-omit-frame-pointer -fsanitize=${LWRL_FUZZ_SANITIZERS}
               -fno-sanitize-recover=all)

set(fuzz_sources
  ${LWRL_ROOT}/core/config.cpp ${LWRL_ROOT}/core/csv.cpp ${LWRL_ROOT}/core/checkpoint.cpp
  ${LWRL_ROOT}/core/spaces.cpp ${LWRL_ROOT}/core/episode.cpp)
file(GLOB scenario_sources ${LWRL_ROOT}/envs/scenario/*.cpp)
file(GLOB lwr_sources ${LWRL_ROOT}/envs/lwr/*.cpp)
list(APPEND fuzz_sources ${scenario_sources} ${lwr_sources}
  ${LWRL_ROOT}/envs/ctm/ctm.cpp
  ${LWRL_ROOT}/envs/freeway/freeway.cpp ${LWRL_ROOT}/envs/freeway/make_freeway.cpp
  ${LWRL_ROOT}/envs/bay_bridge/bay_bridge.cpp
  ${LWRL_ROOT}/envs/painter/painter.cpp ${LWRL_ROOT}/envs/painter/target_image.cpp)

add_library(lwrl_fuzz_sources STATIC ${fuzz_sources})
target_include_directories(lwrl_fuzz_sources PUBLIC ${LWRL_ROOT})
target_compile_options(lwrl_fuzz_sources PUBLIC ${fuzz_flags} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(lwrl_fuzz_sources PUBLIC -fsanitize=${LWRL_FUZZ_SANITIZERS})
target_link_libraries(lwrl_fuzz_sources PUBLIC yaml-cpp pugixml::pugixml spdlog::spdlog fmt::fmt
                                               Threads::Threads)

# One executable per input format (fuzz_<name>.cpp), and the seed writer (a plain program).
foreach(t config scenario_yaml beats_xml target_image)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${t} PRIVATE lwrl_fuzz_sources)
endforeach()
add_executable(fuzz_write_seeds write_seeds.cpp)
target_link_libraries(fuzz_write_seeds PRIVATE lwrl_fuzz_sources)
