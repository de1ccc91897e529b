#include "mmvo/odometry/stereo_odometry.h"

#include <gtest/gtest.h>

#include "mmvo/odometry/synthetic_frames.h"

namespace mmvo {
namespace {

// Walks 3 m down the corridor at 1 m/s (30 fps), turning gently: world_from_cam per frame.
Pose3 PathPose(int frame) {
  const double t = frame / 30.0;
  Pose3 pose = Pose3::Identity();
  pose.linear() = Eigen::AngleAxisd(0.15 * std::sin(t), Vec3::UnitY()).toRotationMatrix();
  pose.translation() = Vec3(0.2 * std::sin(0.7 * t), 0.0, t);
  return pose;
}

struct Errors {
  double worst_position_m = 0, worst_rotation_rad = 0;
  int lost = 0, keyframes = 0;
};

Errors TrackPath(StereoOdometry& odometry, const testing::SyntheticWorld& world, double noise_px,
                 int frames, int blind_frame = -1) {
  const StereoRig rig;
  Errors e;
  const Pose3 ref_from_world = PathPose(0).inverse();
  for (int i = 0; i < frames; ++i) {
    StereoFrame frame = testing::ObserveWorld(world, rig, PathPose(i), i, noise_px, 11);
    if (i == blind_frame) frame = StereoFrame{i, i / 30.0, 0, {}, {}};  // lens covered
    const TrackResult r = odometry.Track(frame);
    e.lost += r.lost;
    e.keyframes += r.keyframe;
    const Pose3 truth = ref_from_world * PathPose(i);
    e.worst_position_m =
        std::max(e.worst_position_m, (r.ref_from_cam.translation() - truth.translation()).norm());
    e.worst_rotation_rad =
        std::max(e.worst_rotation_rad,
                 RotationAngle(r.ref_from_cam.rotation().transpose() * truth.rotation()));
  }
  return e;
}

TEST(StereoOdometry, ExactObservationsGiveTheExactPath) {
  const auto world = testing::MakeCorridor(6000, 8, 1);
  StereoOdometry odometry(StereoRig{}, {});
  const Errors e = TrackPath(odometry, world, 0.0, 90);
  EXPECT_LT(e.worst_position_m, 1e-4);
  EXPECT_LT(e.worst_rotation_rad, 1e-5);
  EXPECT_EQ(e.lost, 0);
  EXPECT_GE(e.keyframes, 90 / 5);
}

TEST(StereoOdometry, NoisyObservationsStayWithinCentimetres) {
  const auto world = testing::MakeCorridor(6000, 8, 2);
  StereoOdometry odometry(StereoRig{}, {});
  const Errors e = TrackPath(odometry, world, 0.3, 90);
  EXPECT_LT(e.worst_position_m, 0.02) << "3 m of travel with 0.3 px pixel noise";
  EXPECT_LT(e.worst_rotation_rad, 0.3 * M_PI / 180);
  EXPECT_EQ(e.lost, 0);
}

TEST(StereoOdometry, LossIsReportedAndTrackingResumes) {
  const auto world = testing::MakeCorridor(6000, 8, 3);
  StereoOdometry odometry(StereoRig{}, {});
  const Errors e = TrackPath(odometry, world, 0.0, 60, /*blind_frame=*/30);
  EXPECT_EQ(e.lost, 1);
  // The blind frame re-starts on an empty map, so the next frame is lost too unless the
  // restart happened at the predicted pose: the path continues with small error.
  EXPECT_LT(e.worst_position_m, 0.01);
}

TEST(StereoOdometry, WithoutRestartALossKeepsTheMapForAPoseFoundAgain) {
  const auto world = testing::MakeCorridor(6000, 8, 3);
  OdometryOptions options;
  options.restart_on_loss = 0;
  StereoOdometry odometry(StereoRig{}, options);
  const StereoRig rig;
  const Pose3 ref_from_world = PathPose(0).inverse();
  for (int i = 0; i < 45; ++i) {
    StereoFrame frame = testing::ObserveWorld(world, rig, PathPose(i), i, 0.0, 11);
    const bool blind = i >= 20 && i < 25;  // five frames without the body
    if (blind) frame = StereoFrame{i, i / 30.0, 0, {}, {}};
    const size_t points_before = odometry.map().points().size();
    const Pose3 truth = ref_from_world * PathPose(i);
    // After the gap, the pose is given (here slightly off: 2 cm, as a relocalisation finds it).
    Pose3 found = truth;
    found.translation() += Vec3(0.02, 0, 0);
    const TrackResult r = odometry.Track(frame, nullptr, i == 25 ? &found : nullptr);
    if (blind) {
      EXPECT_TRUE(r.lost) << "frame " << i;
      EXPECT_EQ(odometry.map().points().size(), points_before) << "the map stays, frame " << i;
      continue;
    }
    EXPECT_FALSE(r.lost || (i > 0 && r.initialised)) << "frame " << i;
    // Tracked against the old map: the 2 cm of the given pose are corrected.
    EXPECT_LT((r.ref_from_cam.translation() - truth.translation()).norm(), 0.005) << "frame " << i;
  }
}

TEST(StereoOdometry, TwoInstancesInOneProcessAgree) {
  const auto world = testing::MakeCorridor(4000, 8, 4);
  StereoOdometry a(StereoRig{}, {}), b(StereoRig{}, {});
  const StereoRig rig;
  for (int i = 0; i < 30; ++i) {
    const StereoFrame frame = testing::ObserveWorld(world, rig, PathPose(i), i, 0.3, 5);
    const TrackResult ra = a.Track(frame), rb = b.Track(frame);
    ASSERT_TRUE(ra.ref_from_cam.isApprox(rb.ref_from_cam, 0)) << "frame " << i;
  }
}

TEST(StereoOdometry, UsableMaskLimitsTheFeatures) {
  const auto world = testing::MakeCorridor(4000, 8, 5);
  StereoOdometry odometry(StereoRig{}, {});
  const StereoRig rig;
  const StereoFrame frame = testing::ObserveWorld(world, rig, PathPose(0), 0, 0.0, 5);
  std::vector<uint8_t> usable(frame.features.size(), 0);
  for (size_t i = 0; i < usable.size(); i += 2) usable[i] = 1;
  odometry.Track(frame, &usable);
  EXPECT_LE(odometry.map().points().size(), usable.size() / 2 + 1);
  std::vector<uint8_t> wrong_size(3, 1);
  EXPECT_THROW(odometry.Track(frame, &wrong_size), std::invalid_argument);
}

TEST(StereoOdometry, AKeyFrameWaitsForTheLeastInterval) {
  // Ask for more matches than the corridor has: by the matches rule alone every frame after
  // the first is a key frame with keyframe_min_interval 1; with 3 (the default), every third.
  const auto world = testing::MakeCorridor(6000, 8, 1);
  OdometryOptions third;
  third.keyframe_min_matches = 1000000;
  OdometryOptions every = third;
  every.keyframe_min_interval = 1;
  StereoOdometry a(StereoRig{}, every), b(StereoRig{}, third);
  const Errors ea = TrackPath(a, world, 0.0, 31);
  const Errors eb = TrackPath(b, world, 0.0, 31);
  EXPECT_EQ(ea.keyframes, 31);
  EXPECT_EQ(eb.keyframes, 1 + 30 / 3);
  EXPECT_LT(eb.worst_position_m, 1e-4);
}

TEST(OdometryOptions, BadValuesAreRejected) {
  OdometryOptions o;
  o.keyframe_min_interval = 6;  // beyond keyframe_interval (5)
  EXPECT_NE(o.Check().find("keyframe_min_interval"), std::string::npos);
  o = {};
  o.keyframe_interval = 0;
  EXPECT_NE(o.Check(), "");
  EXPECT_THROW(StereoOdometry(StereoRig{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
