# The lwrl command (CLI11): train | sweep | eval | compare | export | import | plot | bench.
add_executable(lwrl main.cpp progress_bar.cpp load_controller.cpp cmd_train.cpp cmd_sweep.cpp
               train_run.cpp cmd_eval.cpp
               cmd_compare.cpp cmd_export.cpp cmd_import.cpp cmd_plot.cpp cmd_bench.cpp)
target_link_libraries(lwrl PRIVATE lwrl_experiments)
target_compile_definitions(lwrl PRIVATE LWRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lwrl_use_torch(lwrl)
lwrl_warnings(lwrl)
