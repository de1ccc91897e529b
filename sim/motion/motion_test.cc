// RobotMotion: analytic timing, the drive limits (by finite differences of PoseAt over the whole
// trajectory), path tracking, continuity and the distance bookkeeping.
#include "sim/motion/motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sim {
namespace {

Vec2 Position(const Pose3& pose) { return pose.translation().head<2>(); }
double Yaw(const Pose3& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }
double AngleDiff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

Robot PathRobot(const std::vector<Vec2>& path) {
  Robot robot;
  robot.path = path;
  return robot;
}

double DistanceToPolyline(const Vec2& p, const std::vector<Vec2>& line) {
  double best = 1e9;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 d = line[i + 1] - line[i];
    const double u = std::clamp((p - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - line[i] - u * d).norm());
  }
  return best;
}

// Largest speed, acceleration and turn rate over the whole motion, by central differences.
struct Extremes {
  double speed = 0;
  double accel = 0;
  double turn_rate = 0;
};

Extremes MeasureExtremes(const RobotMotion& motion) {
  const double h = 0.01;
  auto speed = [&](double t) {
    const Vec2 delta = Position(motion.PoseAt(t + h / 2)) - Position(motion.PoseAt(t - h / 2));
    const double yaw = Yaw(motion.PoseAt(t));
    return delta.dot(Vec2(std::cos(yaw), std::sin(yaw))) / h;  // signed: reversing is negative
  };
  Extremes e;
  for (double t = 0; t < motion.EndTime() + 1.0; t += h) {
    e.speed = std::max(e.speed, std::abs(speed(t)));
    e.accel = std::max(e.accel, std::abs(speed(t + h) - speed(t)) / h);
    const double dyaw = AngleDiff(Yaw(motion.PoseAt(t + h / 2)), Yaw(motion.PoseAt(t - h / 2)));
    e.turn_rate = std::max(e.turn_rate, std::abs(dyaw) / h);
  }
  return e;
}

TEST(RobotMotion, StraightPathReachesTheEndOnTime) {
  Robot robot = PathRobot({Vec2(1, 2), Vec2(11, 2)});
  robot.start_delay_s = 2.0;
  const RobotMotion motion(robot, 10.0);
  // 10 m at 0.5 m/s, plus v / a = 1 s lost to the two ramps, after 2 s of standstill.
  EXPECT_NEAR(motion.EndTime(), 2.0 + 20.0 + 1.0, 1e-3);
  EXPECT_NEAR((Position(motion.PoseAt(motion.EndTime())) - Vec2(11, 2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((Position(motion.PoseAt(2.0)) - Vec2(1, 2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(Position(motion.PoseAt(3.0)).x(), 1.25, 1e-4);  // 0.5 a t^2 after the delay
  EXPECT_NEAR(Position(motion.PoseAt(12.5)).x(), 1.25 + 4.75, 1e-4);
  EXPECT_NEAR(motion.DistanceAt(1e3), 10.0, 1e-9);
}

TEST(RobotMotion, LimitsHoldOnACorneredPathWithAUTurn) {
  Robot robot = PathRobot(
      {Vec2(0, 0), Vec2(4, 0), Vec2(4, 3), Vec2(1, 5), Vec2(1.3, 5.2), Vec2(5, 5), Vec2(1, 5.05)});
  robot.start_yaw_given = true;
  robot.start_yaw_rad = 2.5;
  robot.speed_mps = 0.7;
  robot.max_accel_mps2 = 0.4;
  robot.max_turn_rate_rad_s = 0.8;
  const RobotMotion motion(robot, 5.0);
  const Extremes e = MeasureExtremes(motion);
  EXPECT_LE(e.speed, 0.7 + 1e-9);
  EXPECT_GT(e.speed, 0.69);
  EXPECT_LE(e.accel, 0.4 * 1.01);
  EXPECT_LE(e.turn_rate, 0.8 * 1.001);
  EXPECT_GT(e.turn_rate, 0.7);
  EXPECT_NEAR((Position(motion.PoseAt(1e3)) - Vec2(1, 5.05)).norm(), 0.0, 1e-9);
}

TEST(RobotMotion, NinetyDegreeCornerStaysNearThePolyline) {
  const std::vector<Vec2> path = {Vec2(0, 0), Vec2(5, 0), Vec2(5, 5)};
  const RobotMotion motion(PathRobot(path), 10.0);
  double worst = 0;
  for (double t = 0; t <= motion.EndTime(); t += 0.01) {
    worst = std::max(worst, DistanceToPolyline(Position(motion.PoseAt(t)), path));
  }
  EXPECT_LT(worst, 0.15);
  EXPECT_GT(worst, 0.01);  // the corner is rounded, not driven sharp
  EXPECT_NEAR(Yaw(motion.PoseAt(motion.EndTime())), M_PI / 2, 1e-9);
  const Extremes e = MeasureExtremes(motion);
  EXPECT_LE(e.turn_rate, 0.6 * 1.001);
  EXPECT_LE(e.accel, 0.5 * 1.01);
}

TEST(RobotMotion, ConsecutiveSamplesAreContinuous) {
  Robot robot = PathRobot({Vec2(0, 0), Vec2(3, 0), Vec2(3, 2), Vec2(0, 2.2)});
  const RobotMotion motion(robot, 10.0);
  const double dt = 1e-3;
  double previous_speed = 0;
  for (double t = 0; t < motion.EndTime() + 0.1; t += dt) {
    const Pose3 a = motion.PoseAt(t);
    const Pose3 b = motion.PoseAt(t + dt);
    const double step = (Position(b) - Position(a)).norm();
    ASSERT_LE(step, robot.speed_mps * dt * (1 + 1e-9)) << t;
    ASSERT_LE(std::abs(AngleDiff(Yaw(b), Yaw(a))), robot.max_turn_rate_rad_s * dt * 1.001) << t;
    // Continuous velocity: the speed changes by at most accel * dt per step.
    ASSERT_LE(std::abs(step / dt - previous_speed), robot.max_accel_mps2 * dt * 1.01 + 1e-9) << t;
    previous_speed = step / dt;
  }
}

TEST(RobotMotion, DistanceIsMonotonicAndMatchesTheArcLength) {
  const RobotMotion motion(PathRobot({Vec2(0, 0), Vec2(5, 0), Vec2(5, 5)}), 10.0);
  double previous = 0;
  double arc = 0;
  for (double t = 0; t < motion.EndTime() + 1.0; t += 1e-3) {
    const double s = motion.DistanceAt(t);
    ASSERT_GE(s, previous) << t;
    previous = s;
    arc += (Position(motion.PoseAt(t + 1e-3)) - Position(motion.PoseAt(t))).norm();
  }
  const double total = motion.DistanceAt(motion.EndTime());
  EXPECT_NEAR(total, arc, 1e-6);
  EXPECT_LT(total, 10.0);  // the rounded corner is shorter than the polyline
  EXPECT_GT(total, 9.8);
  EXPECT_NEAR(motion.DistanceAt(1e4), total, 1e-6);
}

TEST(RobotMotion, PoseAtDistanceMatchesPoseAt) {
  const RobotMotion motion(PathRobot({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4)}), 10.0);
  for (double t = 0.5; t < motion.EndTime(); t += 0.37) {
    const Pose3 by_time = motion.PoseAt(t);
    const Pose3 by_distance = motion.PoseAtDistance(motion.DistanceAt(t));
    EXPECT_NEAR((Position(by_time) - Position(by_distance)).norm(), 0.0, 1e-6) << t;
    EXPECT_NEAR(AngleDiff(Yaw(by_time), Yaw(by_distance)), 0.0, 1e-6) << t;
  }
  EXPECT_NEAR((Position(motion.PoseAtDistance(-1)) - Vec2(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((Position(motion.PoseAtDistance(1e3)) - Vec2(4, 4)).norm(), 0.0, 1e-9);
}

TEST(RobotMotion, GivenStartYawTurnsOnTheSpotFirst) {
  Robot robot = PathRobot({Vec2(2, 1), Vec2(5, 1)});
  robot.start_yaw_given = true;
  robot.start_yaw_rad = M_PI / 2;
  const RobotMotion motion(robot, 10.0);
  EXPECT_NEAR(Yaw(motion.PoseAt(0)), M_PI / 2, 1e-12);
  // 90 degrees at 0.6 rad/s with 0.5 s ramps, without moving.
  const double turn_s = M_PI / 2 / 0.6 + 0.5;
  EXPECT_NEAR((Position(motion.PoseAt(turn_s)) - Vec2(2, 1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(Yaw(motion.PoseAt(turn_s)), 0.0, 1e-3);
  EXPECT_NEAR(motion.EndTime(), turn_s + 3.0 / 0.5 + 1.0, 2e-3);
}

TEST(RobotMotion, UTurnTurnsOnTheSpot) {
  const std::vector<Vec2> path = {Vec2(0, 0), Vec2(3, 0), Vec2(0, 0)};
  const RobotMotion motion(PathRobot(path), 10.0);
  for (double t = 0; t < motion.EndTime(); t += 0.05) {
    ASSERT_NEAR(Position(motion.PoseAt(t)).y(), 0.0, 1e-9) << t;
  }
  EXPECT_NEAR(std::abs(Yaw(motion.PoseAt(motion.EndTime()))), M_PI, 1e-9);
  EXPECT_NEAR(Position(motion.PoseAt(motion.EndTime())).x(), 0.0, 1e-6);
  EXPECT_LE(MeasureExtremes(motion).turn_rate, 0.6 * 1.001);
}

TEST(RobotMotion, ForwardBackReturnsToTheStartWithoutTurning) {
  Robot robot = PathRobot({Vec2(1, 1), Vec2(1, 5)});  // faces +y
  robot.mode = Robot::Mode::kForwardBack;
  const RobotMotion motion(robot, 10.0);
  // Two legs of 4.5 m (9 s cruise + 1 s of ramps each) and a 1 s pause.
  EXPECT_NEAR(motion.EndTime(), 21.0, 1e-9);
  EXPECT_NEAR((Position(motion.PoseAt(10.5)) - Vec2(1, 5.5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((Position(motion.PoseAt(21.0)) - Vec2(1, 1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(motion.DistanceAt(21.0), 9.0, 1e-9);
  for (double t = 0; t < 22.0; t += 0.1) {
    ASSERT_NEAR(Yaw(motion.PoseAt(t)), M_PI / 2, 1e-12) << t;
  }
  const Extremes e = MeasureExtremes(motion);
  EXPECT_LE(e.speed, 0.5 + 1e-9);
  EXPECT_LE(e.accel, 0.5 * 1.001);
  EXPECT_EQ(e.turn_rate, 0.0);
}

TEST(RobotMotion, ForwardBackOddLegsEndAtTheFarEnd) {
  Robot robot = PathRobot({Vec2(0, 0)});
  robot.mode = Robot::Mode::kForwardBack;
  robot.start_yaw_given = true;
  robot.start_yaw_rad = 0.0;
  robot.forward_back_legs = 3;
  robot.forward_back_distance_m = 2.0;
  const RobotMotion motion(robot, 10.0);
  EXPECT_NEAR(Position(motion.PoseAt(1e3)).x(), 2.0, 1e-9);
  EXPECT_NEAR(motion.DistanceAt(1e3), 6.0, 1e-9);
  EXPECT_NEAR(Position(motion.PoseAtDistance(3.0)).x(), 1.0, 1e-6);  // half way back
}

TEST(RobotMotion, BaseStaysOnTheFloorAndLevel) {
  const RobotMotion motion(PathRobot({Vec2(0, 0), Vec2(2, 0), Vec2(2, 2)}), 10.0);
  for (double t = -1; t < motion.EndTime() + 1; t += 0.25) {
    const Pose3 pose = motion.PoseAt(t);
    ASSERT_EQ(pose.translation().z(), 0.0);
    ASSERT_NEAR((pose.linear() * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  }
  EXPECT_TRUE(motion.PoseAt(-5).isApprox(motion.PoseAt(0)));
  EXPECT_TRUE(motion.PoseAt(1e6).isApprox(motion.PoseAt(motion.EndTime()), 1e-6));
}

TEST(RobotMotion, LongScenarioSamplesTheWholeMotion) {
  Robot robot = PathRobot({Vec2(0, 0), Vec2(20, 0), Vec2(20, 8), Vec2(0, 8), Vec2(0, 1)});
  const RobotMotion motion(robot, 120.0);
  EXPECT_GT(motion.EndTime(), 110.0);
  EXPECT_NEAR((Position(motion.PoseAt(120.0)) - Vec2(0, 1)).norm(), 0.0, 1e-9);
}

TEST(RobotMotion, RejectsUnusableInput) {
  EXPECT_THROW(RobotMotion(PathRobot({Vec2(0, 0)}), 1.0), std::invalid_argument);
  EXPECT_THROW(RobotMotion(PathRobot({Vec2(0, 0), Vec2(0, 0)}), 1.0), std::invalid_argument);
  Robot robot = PathRobot({Vec2(0, 0), Vec2(1, 0)});
  robot.speed_mps = 0;
  EXPECT_THROW(RobotMotion(robot, 1.0), std::invalid_argument);
  robot.speed_mps = 0.5;
  robot.max_turn_rate_rad_s = -1;
  EXPECT_THROW(RobotMotion(robot, 1.0), std::invalid_argument);
  robot.max_turn_rate_rad_s = 0.6;
  robot.mode = Robot::Mode::kForwardBack;
  robot.forward_back_legs = 0;
  EXPECT_THROW(RobotMotion(robot, 1.0), std::invalid_argument);
  Robot lonely = PathRobot({Vec2(0, 0)});
  lonely.mode = Robot::Mode::kForwardBack;
  EXPECT_THROW(RobotMotion(lonely, 1.0), std::invalid_argument);
  try {
    robot.where = "demo.yaml:3:1";
    RobotMotion motion(robot, 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("demo.yaml:3:1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sim
