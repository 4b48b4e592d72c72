# The shared precompiled torch header, and core's torch-using helpers.
add_library(lwrl_torch_pch STATIC pch_anchor.cpp)
target_link_libraries(lwrl_torch_pch PUBLIC ${TORCH_LIBRARIES})
target_include_directories(lwrl_torch_pch SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
target_precompile_headers(lwrl_torch_pch PRIVATE <torch/torch.h>)

add_library(lwrl_core_torch STATIC shard.cpp tensor_view.cpp threads.cpp)
target_link_libraries(lwrl_core_torch PUBLIC lwrl_core lwrl_dist ${CMAKE_DL_LIBS})
lwrl_use_torch(lwrl_core_torch)
lwrl_warnings(lwrl_core_torch)
