mmvo_library(mmvo_frontend SOURCES features.cc stereo_matcher.cc
  DEPS mmvo_geometry mmvo_io opencv_core opencv_features2d)
mmvo_test(frontend_test SOURCES features_test.cc stereo_matcher_test.cc DEPS mmvo_frontend)
