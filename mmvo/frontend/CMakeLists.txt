mmvo_library(mmvo_frontend
  SOURCES features.cc stereo_matcher.cc descriptor.cc stereo_frame.cc projection_matcher.cc
          descriptor_matcher.cc
  DEPS mmvo_geometry mmvo_io opencv_core opencv_imgproc opencv_features2d)
mmvo_test(frontend_test
  SOURCES features_test.cc stereo_matcher_test.cc descriptor_test.cc projection_matcher_test.cc
          descriptor_matcher_test.cc
  DEPS mmvo_frontend)
