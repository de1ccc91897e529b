mmvo_library(mmvo_geometry SOURCES pose.cc camera.cc stereo.cc assignment.cc DEPS Eigen3::Eigen)
mmvo_test(geometry_test SOURCES pose_test.cc camera_test.cc stereo_test.cc assignment_test.cc DEPS mmvo_geometry)
