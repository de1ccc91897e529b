// Building blocks of the motions: profiles, the warp clock, smooth paths and their trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/motion/path_trajectory.h"
#include "sim/motion/profile.h"
#include "sim/motion/smooth_path.h"

namespace sim::motion {
namespace {

TEST(Profile, TrapezoidTimesAndDistance) {
  // 10 m at 0.5 m/s with 0.5 m/s^2: 1 s ramps (0.25 m each) and 19 s cruise.
  const TrapezoidProfile profile(10.0, 0.5, 0.5);
  EXPECT_NEAR(profile.Duration(), 21.0, 1e-12);
  EXPECT_NEAR(profile.Position(1.0), 0.25, 1e-12);
  EXPECT_NEAR(profile.Position(21.0), 10.0, 1e-12);
  EXPECT_NEAR(profile.Position(30.0), 10.0, 1e-12);
  EXPECT_NEAR(profile.Speed(10.0), 0.5, 1e-12);
  EXPECT_EQ(profile.Speed(0.0), 0.0);
}

TEST(Profile, ShortDistanceIsATriangle) {
  const TrapezoidProfile profile(0.125, 0.5, 0.5);  // peak 0.25 m/s after 0.5 s
  EXPECT_NEAR(profile.Duration(), 1.0, 1e-12);
  EXPECT_NEAR(profile.Speed(0.5), 0.25, 1e-12);
  EXPECT_NEAR(profile.Position(0.5), 0.0625, 1e-12);
}

TEST(Profile, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(0.3), 0.3, 1e-12);
}

TEST(WarpClock, RampsHoldAndLag) {
  WarpClock::Options options;
  options.start_s = 2.0;
  options.end_s = 12.0;
  options.ramp_in_s = 1.0;
  options.ramp_out_s = 1.0;
  const WarpClock clock(options);
  EXPECT_EQ(clock.Tau(1.0), 0.0);
  EXPECT_NEAR(clock.Tau(3.0), 0.5, 1e-12);  // half the ramp is lost
  EXPECT_NEAR(clock.Tau(6.0), 3.5, 1e-12);
  EXPECT_NEAR(clock.Tau(12.0), 9.0, 1e-12);
  EXPECT_NEAR(clock.Tau(20.0), 9.0, 1e-12);
  EXPECT_NEAR(clock.Rate(6.0), 1.0, 1e-12);
  EXPECT_NEAR(clock.Rate(2.5), 0.5, 1e-12);
  // The rate is the derivative of tau and never jumps.
  for (double t = 1.0; t < 13.0; t += 0.01) {
    EXPECT_NEAR((clock.Tau(t + 1e-6) - clock.Tau(t - 1e-6)) / 2e-6, clock.Rate(t), 1e-5) << t;
    EXPECT_LT(std::abs(clock.Rate(t + 0.01) - clock.Rate(t)), 0.02) << t;
  }
}

TEST(WarpClock, StopGoCycles) {
  WarpClock::Options options;
  options.go_s = 3.0;
  options.stop_s = 2.0;
  options.ramp_in_s = 1.0;
  options.ramp_out_s = 1.0;
  const WarpClock clock(options);
  // Each go phase gains 3 - 1 = 2 s of local time; stop phases gain none.
  EXPECT_NEAR(clock.Tau(3.0), 2.0, 1e-12);
  EXPECT_NEAR(clock.Tau(5.0), 2.0, 1e-12);
  EXPECT_NEAR(clock.Tau(8.0), 4.0, 1e-12);
  EXPECT_EQ(clock.Rate(4.0), 0.0);
  EXPECT_NEAR(clock.Rate(6.5), 1.0, 1e-12);
}

TEST(SmoothPath, StraightPathIsExact) {
  const SmoothPath path({Vec2(1, 1), Vec2(1, 1), Vec2(4, 5)}, {}, "test");
  EXPECT_NEAR(path.Length(), 5.0, 1e-12);
  EXPECT_NEAR((path.At(2.5).position - Vec2(2.5, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(path.At(1.0).yaw, std::atan2(4.0, 3.0), 1e-12);
  EXPECT_TRUE(path.pivots().empty());
}

TEST(SmoothPath, CornerBlendIsContinuousAndWithinTolerance) {
  SmoothPath::Options options;
  options.max_deviation_m = 0.1;
  const SmoothPath path({Vec2(0, 0), Vec2(3, 0), Vec2(3, 3)}, options, "test");
  double closest = 1e9;
  const double step = 1e-3;
  for (double s = 0; s < path.Length(); s += step) {
    const PathPoint a = path.At(s);
    const PathPoint b = path.At(s + step);
    closest = std::min(closest, (a.position - Vec2(3, 0)).norm());
    // Positions move by the arc length, headings by the curvature.
    EXPECT_NEAR((b.position - a.position).norm(), std::min(step, path.Length() - s), 1e-6);
    EXPECT_NEAR(b.yaw - a.yaw, a.curvature * step, 2e-4);
  }
  EXPECT_NEAR(closest, 0.1, 1e-3);
  EXPECT_NEAR(path.At(path.Length()).yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR((path.At(path.Length()).position - Vec2(3, 3)).norm(), 0.0, 1e-9);
  EXPECT_GT(path.MaxCurvature(0, path.Length()), 1.0);
  EXPECT_EQ(path.MaxCurvature(0, 2.0), 0.0);
}

TEST(SmoothPath, UTurnBecomesAPivot) {
  const SmoothPath path({Vec2(0, 0), Vec2(2, 0), Vec2(0, 0.01)}, {}, "test");
  ASSERT_EQ(path.pivots().size(), 1u);
  EXPECT_NEAR(path.pivots()[0].s, 2.0, 1e-12);
  EXPECT_GT(std::abs(path.pivots()[0].turn), 3.0);
  EXPECT_NEAR(path.At(2.0 + 1e-9).yaw, path.pivots()[0].yaw_in + path.pivots()[0].turn, 1e-12);
}

TEST(SmoothPath, RejectsTooFewPoints) {
  EXPECT_THROW(SmoothPath({Vec2(0, 0)}, {}, "test"), std::invalid_argument);
  EXPECT_THROW(SmoothPath({Vec2(0, 0), Vec2(0, 0)}, {}, "test"), std::invalid_argument);
  EXPECT_THROW(SmoothPath({Vec2(0, 0), Vec2(NAN, 0)}, {}, "test"), std::invalid_argument);
}

TEST(WarpClock, InvalidOptionsAreRejectedWithTheField) {
  EXPECT_EQ(WarpClock::Options{}.Check(), "");
  const double inf = std::numeric_limits<double>::infinity();
  auto rejected = [](const WarpClock::Options& o, const std::string& field) {
    EXPECT_NE(o.Check().find(field), std::string::npos) << o.Check();
    try {
      WarpClock clock(o);
      ADD_FAILURE() << "no error for bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "warp clock options: " + o.Check());
    }
  };
  WarpClock::Options o;
  o.start_s = inf;
  rejected(o, "start_s");
  o = {}, o.end_s = NAN;
  rejected(o, "end_s");
  for (double bad : {0.0, -1.0, double(NAN)}) {
    o = {}, o.go_s = bad;
    rejected(o, "go_s");
  }
  for (double bad : {-1.0, inf}) {
    o = {}, o.stop_s = bad;
    rejected(o, "stop_s");
    o = {}, o.ramp_in_s = bad;
    rejected(o, "ramp_in_s");
    o = {}, o.ramp_out_s = bad;
    rejected(o, "ramp_in_s and ramp_out_s");
  }
}

TEST(SmoothPath, InvalidOptionsAreRejectedWithTheField) {
  EXPECT_EQ(SmoothPath::Options{}.Check(), "");
  auto rejected = [](const SmoothPath::Options& o, const std::string& field) {
    EXPECT_NE(o.Check().find(field), std::string::npos) << o.Check();
    try {
      SmoothPath path({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)}, o, "mover 'a'");
      ADD_FAILURE() << "no error for bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "mover 'a': smooth path options: " + o.Check());
    }
  };
  for (double bad : {0.0, -0.1, double(NAN)}) {
    SmoothPath::Options o;
    o.max_deviation_m = bad;
    rejected(o, "max_deviation_m");
    o = {}, o.max_tangent_m = bad;
    rejected(o, "max_tangent_m");
  }
  for (double bad : {-0.1, 3.2, double(NAN)}) {
    SmoothPath::Options o;
    o.pivot_above_rad = bad;
    rejected(o, "pivot_above_rad");
  }
  // Infinite limits are valid: no limit.
  SmoothPath::Options unlimited;
  unlimited.max_deviation_m = unlimited.max_tangent_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(unlimited.Check(), "");
}

TEST(PathTrajectory, TurnOnTheSpotFirst) {
  DriveLimits limits;
  const PathTrajectory trajectory(SmoothPath({Vec2(0, 0), Vec2(2, 0)}, {}, "test"), limits,
                                  M_PI / 2);
  // 90 degrees at 0.6 rad/s with 1.2 rad/s^2 (0.5 s ramps), then 2 m (4 + 1 s).
  const double turn_s = M_PI / 2 / 0.6 + 0.5;
  EXPECT_NEAR(trajectory.Duration(), turn_s + 5.0, 1e-3);
  EXPECT_NEAR(trajectory.At(0).yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(trajectory.At(turn_s).yaw, 0.0, 1e-12);
  EXPECT_EQ(trajectory.At(turn_s).distance, 0.0);
  EXPECT_NEAR(trajectory.At(1e9).position.x(), 2.0, 1e-12);
}

}  // namespace
}  // namespace sim::motion
