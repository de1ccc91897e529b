mmvo_library(mmvo_geometry SOURCES pose.cc camera.cc stereo.cc DEPS Eigen3::Eigen)
mmvo_test(geometry_test SOURCES pose_test.cc camera_test.cc stereo_test.cc DEPS mmvo_geometry)
