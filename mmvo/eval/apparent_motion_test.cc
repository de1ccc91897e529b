// Known answers for the judge's measure of when a mover's motion shows in the images.
#include "mmvo/eval/apparent_motion.h"

#include <gtest/gtest.h>

namespace mmvo {
namespace {

constexpr double kFps = 30;
constexpr int kFrames = 60;

// A camera at rest at the world's origin (its optical frame is the world's), or moving along
// its optical axis at `speed_mps`.
Trajectory Camera(double speed_mps = 0) {
  Trajectory camera;
  for (int i = 0; i < kFrames; ++i) {
    Pose3 pose = Pose3::Identity();
    pose.translation() = Vec3(0, 0, speed_mps * i / kFps);
    camera.push_back({i / kFps, pose});
  }
  return camera;
}

// A mover starting at `start` and moving at `velocity_mps`.
Trajectory Mover(const Vec3& start, const Vec3& velocity_mps) {
  Trajectory mover;
  for (int i = 0; i < kFrames; ++i) {
    Pose3 pose = Pose3::Identity();
    pose.translation() = start + velocity_mps * (i / kFps);
    mover.push_back({i / kFps, pose});
  }
  return mover;
}

StereoRig Rig() {
  StereoRig rig;
  rig.left.fx = rig.left.fy = 350;
  rig.baseline_m = 0.12;
  return rig;
}

TEST(ApparentMotion, ASidewaysMoverShiftsByFocalTimesTravelOverDepth) {
  // 0.6 m/s across at 7 m: over 0.5 s, 0.3 m, so 350 * 0.3 / 7 = 15 px in u.
  const std::vector<double> px =
      ApparentMotionPx(Camera(), Mover(Vec3(0, 0, 7), Vec3(0.6, 0, 0)), Vec3::Zero(), Rig(), 0.5);
  EXPECT_DOUBLE_EQ(px[0], 0) << "no pose half a second before the first frame";
  EXPECT_NEAR(px[15], 15, 1e-9);
  EXPECT_NEAR(px[59], 15, 1e-9);
}

TEST(ApparentMotion, AMoverRecedingAlongTheAxisShowsOnlyItsDisparity) {
  // The box's centre on the optical axis, 7 m away, receding at 0.4 m/s: over 0.5 s from 7 to
  // 7.2 m, its disparity 350 * 0.12 (1/7 - 1/7.2) = 0.1667 px; its image does not move.
  const Trajectory mover = Mover(Vec3(0, 0, 7), Vec3(0, 0, 0.4));
  const std::vector<double> px = ApparentMotionPx(Camera(), mover, Vec3::Zero(), Rig(), 0.5);
  EXPECT_NEAR(px[15], 42 * (1 / 7.0 - 1 / 7.2), 1e-9);
  // A box 1 m tall (its y across the optical axis): its corners 0.5 m off the axis move by
  // 350 * 0.5 (1/7 - 1/7.2) = 0.694 px in v, more than the disparity.
  const std::vector<double> box = ApparentMotionPx(Camera(), mover, Vec3(0, 1, 0), Rig(), 0.5);
  EXPECT_NEAR(box[15], 350 * 0.5 * (1 / 7.0 - 1 / 7.2), 1e-9);
}

TEST(ApparentMotion, TheRobotsOwnMotionIsNotTheMovers) {
  // The camera drives towards a box that stands still: its image grows, but not by its motion.
  const std::vector<double> px = ApparentMotionPx(Camera(0.5), Mover(Vec3(1, 0, 7), Vec3::Zero()),
                                                  Vec3(0.6, 0.6, 1), Rig(), 0.5);
  for (double p : px) EXPECT_DOUBLE_EQ(p, 0);
}

TEST(ApparentMotion, NoPoseNoMotion) {
  Trajectory mover = Mover(Vec3(0, 0, 7), Vec3(0.6, 0, 0));
  mover.erase(mover.begin() + 30, mover.end());  // the mover's trajectory ends at frame 29
  const std::vector<double> px = ApparentMotionPx(Camera(), mover, Vec3::Zero(), Rig(), 0.5);
  EXPECT_GT(px[29], 0);
  EXPECT_DOUBLE_EQ(px[30], 0);
}

TEST(ApparentMotion, OptionsAreChecked) {
  ApparentMotionOptions o;
  EXPECT_EQ(o.Check(), "");
  o.window_s = 0;
  EXPECT_NE(o.Check().find("window_s"), std::string::npos);
  o = {};
  o.min_px = -1;
  EXPECT_NE(o.Check().find("min_px"), std::string::npos);
}

}  // namespace
}  // namespace mmvo
