add_executable(mmvo main.cc commands.cc run_commands.cc segment_commands.cc generate_command.cc check_command.cc progress.cc)
target_include_directories(mmvo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mmvo PRIVATE sim_dataset sim_generate tools_check sim_scenario mmvo_eval mmvo_bench mmvo_pipeline mmvo_segmentation CLI11::CLI11)
