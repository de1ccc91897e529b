mmvo_library(mmvo_pipeline SOURCES stereo_sequence.cc run_options.cc sequence_run.cc
  DEPS mmvo_conversion mmvo_tracking mmvo_odometry mmvo_frontend mmvo_io yaml-cpp nlohmann_json::nlohmann_json)
mmvo_test(pipeline_test SOURCES run_options_test.cc stereo_sequence_test.cc sequence_run_test.cc
  DEPS mmvo_pipeline)
