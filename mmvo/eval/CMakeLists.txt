mmvo_library(mmvo_eval
  SOURCES robot_metrics.cc object_metrics.cc segmentation_metrics.cc apparent_motion.cc evaluate.cc
          evaluation_report.cc report.cc svg_plot.cc paper_table.cc
  DEPS mmvo_io mmvo_geometry yaml-cpp nlohmann_json::nlohmann_json)
mmvo_test(eval_test
  SOURCES robot_metrics_test.cc object_metrics_test.cc segmentation_metrics_test.cc
          apparent_motion_test.cc
          evaluate_test.cc report_test.cc paper_table_test.cc
  DEPS mmvo_eval)
