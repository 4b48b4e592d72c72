# The Python module `lwrl` (pybind11): the simulators as Gymnasium-style vector environments,
# the expert controllers, TorchScript policies, BeATS import and the traffic metrics.
# Built when pybind11 is found; the package goes to <build>/python/lwrl, so that
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import lwrl"
# works, and `cmake --install` copies it to LWRL_PYTHON_INSTALL_DIR.
option(LWRL_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
if(NOT LWRL_BUILD_PYTHON)
  return()
endif()
# The system interpreter (its NumPy and torch), not the first python3 on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the lwrl module")
endif()
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "lwrl: pybind11 or the Python headers not found, Python module not built")
  return()
endif()
message(STATUS "lwrl: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

# The module is a shared object, so the lwrl code it links must be position independent; the
# static libraries of the C++ build are not, so their sources (those lwrl_experiments needs) are
# compiled here once more with -fPIC into lwrl_pic. The list is read from the targets.
set(lwrl_pic_sources "")
set(lwrl_pic_deps "")
set(lwrl_pic_defs "")
set(lwrl_pic_torch_free "")
set(seen "")
set(queue lwrl_experiments)
while(queue)
  list(POP_FRONT queue t)
  if(t IN_LIST seen)
    continue()
  endif()
  list(APPEND seen ${t})
  get_target_property(dir ${t} SOURCE_DIR)
  get_target_property(srcs ${t} SOURCES)
  get_target_property(defs ${t} COMPILE_DEFINITIONS)
  get_target_property(libs ${t} LINK_LIBRARIES)
  get_target_property(ilibs ${t} INTERFACE_LINK_LIBRARIES)
  if(NOT libs)
    set(libs "")
  endif()
  # Libraries reached only through an interface (the env registry's env libraries); the
  # registrations' object files ($<TARGET_OBJECTS:...>) are compiled into the module below.
  if(ilibs)
    foreach(l ${ilibs})
      if(TARGET ${l} AND l MATCHES "^lwrl_")
        list(APPEND libs ${l})
      endif()
    endforeach()
  endif()
  list(FILTER libs EXCLUDE REGEX "^\\$<")
  set(uses_torch OFF)
  foreach(l ${libs})
    if(l IN_LIST TORCH_LIBRARIES)
      set(uses_torch ON)
    endif()
  endforeach()
  foreach(s ${srcs})
    if(NOT IS_ABSOLUTE ${s})
      set(s ${dir}/${s})
    endif()
    list(APPEND lwrl_pic_sources ${s})
    if(NOT uses_torch)
      list(APPEND lwrl_pic_torch_free ${s})
    endif()
  endforeach()
  if(defs)
    list(APPEND lwrl_pic_defs ${defs})
  endif()
  foreach(l ${libs})
    if(TARGET ${l} AND l MATCHES "^lwrl_")
      list(APPEND queue ${l})
    else()
      list(APPEND lwrl_pic_deps ${l})
    endif()
  endforeach()
endwhile()
list(REMOVE_DUPLICATES lwrl_pic_sources)
list(REMOVE_DUPLICATES lwrl_pic_deps)
list(REMOVE_DUPLICATES lwrl_pic_defs)
# The training code (algorithms but their configuration, trainer, run directories, reports)
# is not used by the module.
list(FILTER lwrl_pic_sources EXCLUDE REGEX "/experiments/(trainer|run_dir|report)\\.cpp$")
list(FILTER lwrl_pic_sources EXCLUDE REGEX "/algos/[^/]*\\.cpp$")
list(APPEND lwrl_pic_sources ${PROJECT_SOURCE_DIR}/algos/algo_config.cpp)
find_package(pugixml REQUIRED)  # imported in envs/scenario's scope only

add_library(lwrl_pic STATIC ${lwrl_pic_sources})
set_target_properties(lwrl_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(lwrl_pic PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(lwrl_pic SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
target_compile_definitions(lwrl_pic PUBLIC ${lwrl_pic_defs})
target_link_libraries(lwrl_pic PUBLIC ${lwrl_pic_deps})
target_precompile_headers(lwrl_pic PRIVATE <torch/torch.h>)
set_source_files_properties(${lwrl_pic_torch_free} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
lwrl_warnings(lwrl_pic)

set(LWRL_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/lwrl)
pybind11_add_module(_lwrl MODULE NO_EXTRAS
  src/module.cpp src/vec_env.cpp src/make.cpp src/controllers.cpp src/policy.cpp
  src/scenario.cpp)
# The env registrations (LWRL_REGISTER_ENV) as object files of the module itself: inside the
# static lwrl_pic nothing would reference them and the linker would drop them.
get_property(lwrl_env_registrations GLOBAL PROPERTY LWRL_ENV_REGISTRATIONS)
target_sources(_lwrl PRIVATE ${lwrl_env_registrations})
set_source_files_properties(${lwrl_env_registrations} TARGET_DIRECTORY _lwrl
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# As for the C++ build's registrations: "beats:NAME" falls back to the source tree's BeATS folder.
target_compile_definitions(_lwrl PRIVATE LWRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(_lwrl PRIVATE lwrl_pic)
target_precompile_headers(_lwrl REUSE_FROM lwrl_pic)
set_target_properties(_lwrl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LWRL_PY_DIR}
                                       CXX_VISIBILITY_PRESET hidden)
target_link_options(_lwrl PRIVATE -Wl,--exclude-libs,ALL)
lwrl_warnings(_lwrl)

# The pure-Python part of the package, copied beside the extension.
file(GLOB lwrl_py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lwrl/*.py)
foreach(f ${lwrl_py_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${LWRL_PY_DIR}/${name} COPYONLY)
endforeach()

set(LWRL_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Install folder of the Python package (relative to CMAKE_INSTALL_PREFIX)")
install(TARGETS _lwrl LIBRARY DESTINATION ${LWRL_PYTHON_INSTALL_DIR}/lwrl)
install(FILES ${lwrl_py_files} DESTINATION ${LWRL_PYTHON_INSTALL_DIR}/lwrl)

# C++ reference for python/bench/bench_python.py: the same stepping loop on a VecEnv.
add_executable(bench_vec_env bench/bench_vec_env.cpp)
target_link_libraries(bench_vec_env PRIVATE lwrl_envs lwrl_core)
lwrl_warnings(bench_vec_env)

if(LWRL_BUILD_TESTS)
  # pytest suite (tests/python); exit code 5 (no test collected) is a failure here.
  add_test(NAME test_python
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(test_python PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};LWRL_CLI=$<TARGET_FILE:lwrl>;PYTHONDONTWRITEBYTECODE=1")
endif()
