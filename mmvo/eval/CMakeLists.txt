mmvo_library(mmvo_eval SOURCES robot_metrics.cc DEPS mmvo_io mmvo_geometry)
mmvo_test(eval_test SOURCES robot_metrics_test.cc DEPS mmvo_eval)
