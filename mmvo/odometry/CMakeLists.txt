mmvo_library(mmvo_odometry
  SOURCES reprojection_error.cc pose_prior.cc bundle_adjustment.cc schur_bundle.cc pose_bundle.cc pnp.cc local_map.cc stereo_odometry.cc
  DEPS mmvo_frontend mmvo_io mmvo_geometry Ceres::ceres opencv_core opencv_calib3d)
mmvo_test(odometry_test
  SOURCES reprojection_error_test.cc pose_prior_test.cc bundle_adjustment_test.cc schur_bundle_test.cc pose_bundle_test.cc pnp_test.cc stereo_odometry_test.cc
  DEPS mmvo_odometry)
