# Benchmarks: the segmentation benchmark (synthetic cases and rendered key-frame pairs) and the
# run benchmark. Above the pipeline and the judge; reads gt/ only to label cases for scoring.
mmvo_library(mmvo_bench
  SOURCES segmentation_benchmark.cc keyframe_pairs.cc segmentation_suite.cc run_benchmark.cc
  DEPS mmvo_pipeline mmvo_segmentation mmvo_frontend mmvo_io mmvo_geometry
       nlohmann_json::nlohmann_json opencv_core)
mmvo_test(bench_test
  SOURCES segmentation_benchmark_test.cc segmentation_suite_test.cc
  DEPS mmvo_bench)
