// Lidar tests with analytic answers: ranges to the walls of a straight corridor, the noise
// model, REP 117 values, beam times during a moving sweep, and the box of sequence III hit by
// beams that carry its instance id.
#include "sim/render/lidar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

// Range along a level beam at `angle` (lidar frame = world axes) from (x, 0) to the corridor
// [0, length] x [-w/2, w/2], and how close the hit is to a corner [m].
struct WallHit {
  double range, margin;
};
WallHit CorridorRange(double x, double angle, double length, double width) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double side = std::abs(s) > 1e-12 ? (width / 2) / std::abs(s) : 1e30;
  const double end = c > 1e-12 ? (length - x) / c : c < -1e-12 ? x / -c : 1e30;
  const double range = std::min(side, end);
  const double hit_x = x + range * c, hit_y = range * s;
  const double margin = side < end ? std::min(hit_x, length - hit_x) : width / 2 - std::abs(hit_y);
  return {range, margin};
}

Scenario Corridor(double length, bool noise) {
  Scenario s = testing::StraightCorridor(length, 2.0, 2.7, 5.0);
  s.lidar.noise = noise;
  return s;
}

TEST(Lidar, RangesToCorridorWallsWithin1mmWithoutNoise) {
  FrameSource source(Corridor(20.0, false), true);
  const LidarScan scan = source.Scan(0);
  const LidarModel& m = Scenario{}.lidar;
  ASSERT_EQ(int(scan.ranges.size()), m.beams);
  const double x = 5.0 + m.mount_forward_m;
  double worst = 0;
  int checked = 0;
  for (int i = 0; i < m.beams; ++i) {
    const WallHit hit = CorridorRange(x, -m.fov_rad / 2 + i * m.AngleIncrement(), 20.0, 2.0);
    if (hit.margin < 0.02) continue;
    worst = std::max(worst, std::abs(scan.ranges[i] - hit.range));
    EXPECT_EQ(scan.instance[i], 0) << "beam " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst, 0.001) << "worst range error [m] over " << checked << " beams";
  std::printf("noise-free corridor: worst range error %.3f mm over %d beams\n", worst * 1000,
              checked);
}

TEST(Lidar, NoiseIs10mmNearAnd30mmFarUnbiasedAndSeeded) {
  FrameSource source(Corridor(20.0, true), true);
  const LidarModel& m = Scenario{}.lidar;
  const double x = 5.0 + m.mount_forward_m;
  double sum[2] = {0, 0}, sum2[2] = {0, 0};
  int n[2] = {0, 0};
  for (int k = 0; k < 40; ++k) {
    const LidarScan scan = source.Scan(k);
    for (int i = 0; i < m.beams; ++i) {
      const WallHit hit = CorridorRange(x, -m.fov_rad / 2 + i * m.AngleIncrement(), 20.0, 2.0);
      if (hit.margin < 0.2 || std::abs(hit.range - m.split_m) < 0.2) continue;
      const int far = hit.range > m.split_m;
      const double e = scan.ranges[i] - hit.range;
      sum[far] += e, sum2[far] += e * e, ++n[far];
    }
  }
  ASSERT_GT(n[0], 10000);
  ASSERT_GT(n[1], 1000);
  const double expected[2] = {m.sigma_near_m, m.sigma_far_m};
  for (int far = 0; far < 2; ++far) {
    const double mean = sum[far] / n[far], sigma = std::sqrt(sum2[far] / n[far] - mean * mean);
    EXPECT_NEAR(sigma, expected[far], 0.05 * expected[far]) << (far ? "far" : "near");
    std::printf("%s: %d beams, mean error %+.3f mm, sigma %.2f mm\n",
                far ? "beyond 10 m" : "up to 10 m", n[far], mean * 1000, sigma * 1000);
    EXPECT_LT(std::abs(mean), 4 * expected[far] / std::sqrt(double(n[far])));
  }
  FrameSource again(Corridor(20.0, true), true);
  EXPECT_EQ(again.Scan(7).ranges, source.Scan(7).ranges) << "same seed, same scan";
  Scenario reseeded = Corridor(20.0, true);
  reseeded.seed = 2;
  EXPECT_NE(FrameSource(reseeded, true).Scan(7).ranges, source.Scan(7).ranges);
}

TEST(Lidar, NoReturnBeyondRangeMaxIsInfinityAndTooCloseIsMinusInfinity) {
  Scenario s = Corridor(40.0, false);  // the far end wall is 34.85 m ahead
  FrameSource far(s, true);
  const LidarModel& m = s.lidar;
  const int ahead = (m.beams - 1) / 2;
  EXPECT_TRUE(std::isinf(far.Scan(0).ranges[ahead]) && far.Scan(0).ranges[ahead] > 0);
  EXPECT_EQ(far.Scan(0).instance[ahead], LidarScan::kNoReturn);
  s.lidar.range_min_m = 1.5;  // the side walls at +-90 deg are 1 m away
  FrameSource near(s, true);
  const int left = int(std::lround((M_PI / 2 + m.fov_rad / 2) / m.AngleIncrement()));
  EXPECT_TRUE(std::isinf(near.Scan(0).ranges[left]) && near.Scan(0).ranges[left] < 0);
}

TEST(Lidar, EachBeamIsCastFromThePoseAtItsOwnTime) {
  const Scenario s = testing::StraightCorridor(20.0, 2.0, 2.7, 5.0);
  Scenario moving = s;
  moving.robot.path = {Vec2(3, 0), Vec2(17, 0)};
  moving.robot.speed_mps = 1.0;
  moving.robot.start_delay_s = 0;
  FrameSource source(moving, true);
  const int scan = 200;  // 5 s in: cruising at 1 m/s
  const ScanState state = source.LidarState(scan);
  const LidarModel& m = s.lidar;
  ASSERT_EQ(int(state.world_from_lidar.size()), m.beams);
  for (int i : {0, 540, 1080}) {
    const double t = source.ScanTime(scan) + i * m.TimeIncrement();
    const Pose3 expected = source.robot().PoseAt(t) * source.base_from_lidar();
    EXPECT_LT((state.world_from_lidar[i].translation() - expected.translation()).norm(), 1e-12);
  }
  const double moved =
      (state.world_from_lidar.back().translation() - state.world_from_lidar.front().translation())
          .norm();
  EXPECT_NEAR(moved, 1.0 * (m.beams - 1) * m.TimeIncrement(), 1e-6) << "18.75 ms at 1 m/s";
}

TEST(Lidar, TheSweepSeesTheRobotMoveBetweenItsFirstAndLastBeam) {
  // Beams 0 and 1080 point at -135 and +135 deg: both hit the back wall (x = 0) of a wide
  // corridor, at x / cos 45 deg. The robot drives away from it at 1 m/s, so the last beam,
  // 18.75 ms after the first, sees the wall 1.875 cm farther along x.
  Scenario s = testing::StraightCorridor(20.0, 8.0, 2.7, 1.0);
  s.robot.path = {Vec2(1, 0), Vec2(17, 0)};
  s.robot.speed_mps = 1.0;
  s.robot.max_accel_mps2 = 1.0;
  s.robot.start_delay_s = 0;
  s.lidar.noise = false;
  FrameSource source(s, true);
  const int scan = 100;  // 2.5 s: cruising, lidar at x = 2.65 m
  const LidarScan ranges = source.Scan(scan);
  const ScanState state = source.LidarState(scan);
  const double first_x = state.world_from_lidar.front().translation().x();
  const double last_x = state.world_from_lidar.back().translation().x();
  ASSERT_NEAR(last_x - first_x, 0.01875, 1e-4);
  const double c = std::cos(M_PI / 4);
  EXPECT_NEAR(ranges.ranges.front(), first_x / c, 0.001);
  EXPECT_NEAR(ranges.ranges.back(), last_x / c, 0.001);
  EXPECT_NEAR(ranges.ranges.back() - ranges.ranges.front(), (last_x - first_x) / c, 0.001)
      << "a renderer casting every beam from one pose gives 0";
}

// world_from_object at a beam's time as Embree moves the instance: linear between the scan's
// three steps (first, middle, last beam).
Eigen::Matrix4d InterpolatedPose(const ScanState& state, int mover, double fraction) {
  const double s = 2 * fraction;
  const int k = std::min(int(s), 1);
  const double w = s - k;
  return (1 - w) * state.world_from_objects[k][mover].matrix() +
         w * state.world_from_objects[k + 1][mover].matrix();
}

TEST(Lidar, BeamsOnTheBoxOfSequenceIIIHitItsSurfaceAndCarryItsId) {
  Scenario s = LoadScenario("scenarios/paper/seq3_l_shaped_one_box.yaml");
  s.lidar.noise = false;
  ASSERT_EQ(s.movers.size(), 1u);
  const Mover& box = s.movers[0];
  FrameSource source(s, true);
  const LidarModel& m = s.lidar;
  int box_beams = 0, scans_with_box = 0;
  double worst_mm = 0;
  for (int k = 0; source.ScanTime(k) < s.duration_s - m.sweep_s; k += 4) {
    const ScanState state = source.LidarState(k);
    const LidarScan scan = source.Scan(k);
    int on_box = 0;
    for (int i = 0; i < m.beams; ++i) {
      if (scan.instance[i] == 0 || scan.instance[i] == LidarScan::kNoReturn) continue;
      ASSERT_EQ(scan.instance[i], box.id) << "scan " << k << " beam " << i;
      const double angle = -m.fov_rad / 2 + i * m.AngleIncrement();
      const Pose3& world_from_lidar = state.world_from_lidar[i];
      const Vec3 hit =
          world_from_lidar * (scan.ranges[i] * Vec3(std::cos(angle), std::sin(angle), 0));
      const Eigen::Matrix4d world_from_object = InterpolatedPose(state, 0, i / double(m.beams - 1));
      const Vec3 p = (world_from_object.inverse() * hit.homogeneous()).head<3>();
      const double outside = ((p.cwiseAbs() - box.size / 2).maxCoeff());
      worst_mm = std::max(worst_mm, 1000 * std::abs(outside));
      ++on_box;
    }
    box_beams += on_box;
    scans_with_box += on_box > 0;
  }
  EXPECT_GT(scans_with_box, 20) << "scans (of every 4th) that see the box";
  EXPECT_GT(box_beams, 500);
  EXPECT_LT(worst_mm, 2.0) << "distance of a box beam's hit point from the box surface";
  std::printf(
      "sequence III: %d box beams in %d of the scans checked, worst %.3f mm off the surface\n",
      box_beams, scans_with_box, worst_mm);
}

}  // namespace
}  // namespace sim
