# The shared precompiled torch header, and core's torch-using helpers.
add_library(lwrl_torch_pch STATIC pch_anchor.cpp)
target_link_libraries(lwrl_torch_pch PUBLIC ${TORCH_LIBRARIES})
target_include_directories(lwrl_torch_pch SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
target_include_directories(lwrl_torch_pch PRIVATE ${PROJECT_SOURCE_DIR})
# The parts of torch lwrl uses (torch_api.hpp, which lwrl's code includes instead of <torch/torch.h>).
target_precompile_headers(lwrl_torch_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/torch_api.hpp)

add_library(lwrl_core_torch STATIC shard.cpp tensor_view.cpp threads.cpp)
target_link_libraries(lwrl_core_torch PUBLIC lwrl_core lwrl_dist ${CMAKE_DL_LIBS})
lwrl_use_torch(lwrl_core_torch)
lwrl_warnings(lwrl_core_torch)
