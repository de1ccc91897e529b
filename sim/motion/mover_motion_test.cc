// MakeMoverMotion: every script's defining property, checked on the pose it produces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/motion/motion.h"

namespace sim {
namespace {

Vec2 Position(const Pose3& pose) { return pose.translation().head<2>(); }
double Yaw(const Pose3& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }
double AngleDiff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

Mover MakeMover(MoverScript::Type type) {
  Mover mover;
  mover.name = "box";
  mover.size = Vec3(0.5, 0.4, 1.7);
  mover.script.type = type;
  return mover;
}

RobotMotion StraightRobot() {
  Robot robot;
  robot.path = {Vec2(0, 0), Vec2(8, 0), Vec2(8, 6)};
  return RobotMotion(robot, 30.0);
}

// Largest step between consecutive 1 ms poses over [t0, t1], and checks every box's height.
double LargestStep(const Motion& motion, double t0, double t1, double z) {
  double largest = 0;
  for (double t = t0; t < t1; t += 1e-3) {
    const Pose3 a = motion.PoseAt(t);
    EXPECT_EQ(a.translation().z(), z) << t;
    largest = std::max(largest, (Position(motion.PoseAt(t + 1e-3)) - Position(a)).norm());
  }
  return largest;
}

TEST(MoverMotion, PathFollowsTheWaypointsSmoothly) {
  Mover mover = MakeMover(MoverScript::Type::kPath);
  mover.script.start_s = 2.0;
  mover.script.waypoints = {Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)};
  const RobotMotion robot = StraightRobot();
  const auto motion = MakeMoverMotion(mover, robot);
  EXPECT_TRUE(motion->PoseAt(0).isApprox(motion->PoseAt(2.0)));
  EXPECT_LE(LargestStep(*motion, 0, 25, 0.85), 0.5e-3 * (1 + 1e-9));
  EXPECT_NEAR((Position(motion->PoseAt(100)) - Vec2(4, 3)).norm(), 0.0, 1e-9);
  // The box's x axis points along its direction of travel.
  for (double t = 3.0; t < 15.0; t += 0.5) {
    const Vec2 velocity = Position(motion->PoseAt(t + 1e-3)) - Position(motion->PoseAt(t));
    EXPECT_NEAR(AngleDiff(Yaw(motion->PoseAt(t)), std::atan2(velocity.y(), velocity.x())), 0.0,
                1e-2)
        << t;
  }
}

TEST(MoverMotion, PathStopsSmoothlyAtEnd) {
  Mover mover = MakeMover(MoverScript::Type::kPath);
  mover.script.waypoints = {Vec2(0, 0), Vec2(20, 0)};
  mover.script.end_s = 10.0;
  const RobotMotion robot = StraightRobot();
  const auto motion = MakeMoverMotion(mover, robot);
  EXPECT_TRUE(motion->PoseAt(10.0).isApprox(motion->PoseAt(50.0)));
  double previous = 0;
  for (double t = 0; t < 11.0; t += 1e-2) {
    const double speed = (Position(motion->PoseAt(t + 1e-2)) - Position(motion->PoseAt(t))).norm();
    ASSERT_LE(std::abs(speed - previous), 1.0 * 1e-2 * 1e-2) << t;  // |accel| < 1 m/s^2
    previous = speed;
  }
}

TEST(MoverMotion, LeadStaysAheadWithinTheGap) {
  Mover mover = MakeMover(MoverScript::Type::kLead);
  mover.script.gap_min_m = 1.5;
  mover.script.gap_max_m = 3.0;
  mover.script.gap_period_s = 8.0;
  const RobotMotion robot = StraightRobot();
  const auto motion = MakeMoverMotion(mover, robot);
  EXPECT_LE(LargestStep(*motion, 0, 40, 0.85), 1.2e-3);  // robot 0.5 m/s + the gap rate 0.59
  for (double t = 0; t < 35.0; t += 0.1) {
    // Where is the box on the robot's path? Search the arc length ahead of the robot.
    const double robot_s = robot.DistanceAt(t);
    const Vec2 box = Position(motion->PoseAt(t));
    double best_s = 0, best = 1e9;
    for (double s = robot_s; s < robot_s + 3.5; s += 1e-3) {
      const double d = (Position(robot.PoseAtDistance(s)) - box).norm();
      if (d < best) best = d, best_s = s;
    }
    if (robot_s + 3.0 > robot.DistanceAt(1e3)) break;  // the box walks past the robot's goal
    ASSERT_LT(best, 2e-3) << t;
    EXPECT_GE(best_s - robot_s, 1.5 - 2e-3) << t;
    EXPECT_LE(best_s - robot_s, 3.0 + 2e-3) << t;
    // Facing along the path there, and in front of the robot (at corners it is off to the side).
    EXPECT_NEAR(AngleDiff(Yaw(motion->PoseAt(t)), Yaw(robot.PoseAtDistance(best_s))), 0.0, 0.3);
    const Pose3 base_from_box = robot.PoseAt(t).inverse() * motion->PoseAt(t);
    EXPECT_GT(base_from_box.translation().x(), 0.2) << t;
  }
}

TEST(MoverMotion, LeadAheadOfAForwardBackRobotKeepsItsHeading) {
  Robot robot;
  robot.mode = Robot::Mode::kForwardBack;
  robot.path = {Vec2(0, 0), Vec2(1, 0)};
  const RobotMotion robot_motion(robot, 30.0);
  Mover mover = MakeMover(MoverScript::Type::kLead);
  const auto motion = MakeMoverMotion(mover, robot_motion);
  double largest_turn = 0;
  for (double t = 0; t < 40.0; t += 1e-3) {
    largest_turn = std::max(
        largest_turn, std::abs(AngleDiff(Yaw(motion->PoseAt(t + 1e-3)), Yaw(motion->PoseAt(t)))));
  }
  EXPECT_LT(largest_turn, 1e-9);
}

TEST(MoverMotion, SquareReturnsToItsPoseAfterALap) {
  Mover mover = MakeMover(MoverScript::Type::kSquare);
  mover.script.centre = Vec2(3, 4);
  mover.script.side_m = 2.0;
  mover.script.corner_radius_m = 0.4;
  mover.script.speed_mps = 0.8;
  const RobotMotion robot = StraightRobot();
  const auto motion = MakeMoverMotion(mover, robot);
  // A lap is about 4 (2 - 2 r) + 2 pi r (the blends are a little longer than arcs).
  const double t0 = 5.0;
  const Pose3 start = motion->PoseAt(t0);
  double lap_s = 0, best = 1e9;
  for (double t = t0 + 8.0; t < t0 + 10.5; t += 1e-3) {
    const double d = (Position(motion->PoseAt(t)) - Position(start)).norm();
    if (d < best) best = d, lap_s = t - t0;
  }
  EXPECT_LT(best, 1e-3);
  EXPECT_NEAR(lap_s, (4 * 1.2 + 2 * M_PI * 0.4) / 0.8, 0.2);
  EXPECT_NEAR(AngleDiff(Yaw(motion->PoseAt(t0 + lap_s)), Yaw(start)), 0.0, 1e-3);
  for (double t = 0; t < 30.0; t += 0.05) {
    const Vec2 p = Position(motion->PoseAt(t)) - Vec2(3, 4);
    ASSERT_LE(p.cwiseAbs().maxCoeff(), 1.0 + 1e-9) << t;
    ASSERT_GE(p.cwiseAbs().maxCoeff(), 0.6) << t;  // on the rounded track, not inside it
  }
  EXPECT_LE(LargestStep(*motion, 0, 20, 0.85), 0.8e-3 * (1 + 1e-9));
}

TEST(MoverMotion, RotateSpinsInPlaceAtTheRate) {
  Mover mover = MakeMover(MoverScript::Type::kRotate);
  mover.script.centre = Vec2(1, -2);
  mover.script.start_s = 1.0;
  mover.script.start_yaw_rad = 0.3;
  mover.script.yaw_rate_rad_s = 0.5;
  const RobotMotion robot = StraightRobot();
  const auto motion = MakeMoverMotion(mover, robot);
  EXPECT_NEAR(Yaw(motion->PoseAt(0.5)), 0.3, 1e-12);
  double previous_rate = 0;
  for (double t = 0; t < 10.0; t += 1e-3) {
    const Pose3 pose = motion->PoseAt(t);
    ASSERT_NEAR((pose.translation() - Vec3(1, -2, 0.85)).norm(), 0.0, 1e-12);
    const double rate = AngleDiff(Yaw(motion->PoseAt(t + 1e-3)), Yaw(pose)) / 1e-3;
    ASSERT_LT(std::abs(rate - previous_rate), 2e-3) << t;  // spin-up without a jump
    previous_rate = rate;
    if (t > 2.1) {
      ASSERT_NEAR(rate, 0.5, 1e-6) << t;
    }
  }
}

TEST(MoverMotion, BackForthStaysOnTheSegmentFacingOneWay) {
  Mover mover = MakeMover(MoverScript::Type::kBackForth);
  mover.script.waypoints = {Vec2(1, 1), Vec2(4, 5)};
  const RobotMotion robot = StraightRobot();
  const auto motion = MakeMoverMotion(mover, robot);
  double nearest_far_end = 1e9, nearest_start_later = 1e9;
  for (double t = 0; t < 40.0; t += 1e-2) {
    const Pose3 pose = motion->PoseAt(t);
    const Vec2 p = Position(pose) - Vec2(1, 1);
    ASSERT_NEAR(p.x() * 4 - p.y() * 3, 0.0, 1e-9) << t;  // on the line through both points
    ASSERT_GE(p.dot(Vec2(3, 4)), -1e-9) << t;            // and between them
    ASSERT_LE(p.dot(Vec2(3, 4)), 25 + 1e-9) << t;
    ASSERT_NEAR(Yaw(pose), std::atan2(4, 3), 1e-12) << t;
    nearest_far_end = std::min(nearest_far_end, (p - Vec2(3, 4)).norm());
    if (t > 12) nearest_start_later = std::min(nearest_start_later, p.norm());
  }
  EXPECT_LT(nearest_far_end, 1e-3);
  EXPECT_LT(nearest_start_later, 1e-3);
  EXPECT_LE(LargestStep(*motion, 0, 30, 0.85), 0.5e-3 * (1 + 1e-9));
}

TEST(MoverMotion, StopGoStandsStillInStopPhases) {
  Mover mover = MakeMover(MoverScript::Type::kStopGo);
  mover.script.waypoints = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)};
  mover.script.start_s = 1.0;
  mover.script.go_s = 3.0;
  mover.script.stop_s = 2.0;
  const RobotMotion robot = StraightRobot();
  const auto motion = MakeMoverMotion(mover, robot);
  for (int cycle = 0; cycle < 5; ++cycle) {
    const double stop_begin = 1.0 + cycle * 5.0 + 3.0;
    const Pose3 held = motion->PoseAt(stop_begin);
    for (double t = stop_begin; t <= stop_begin + 2.0; t += 0.1) {
      ASSERT_TRUE(motion->PoseAt(t).isApprox(held, 1e-12)) << t;
    }
    const double moved =
        (Position(motion->PoseAt(stop_begin)) - Position(motion->PoseAt(stop_begin - 3.0))).norm();
    EXPECT_GT(moved, 0.3) << cycle;
  }
  EXPECT_LE(LargestStep(*motion, 0, 40, 0.85), 0.5e-3 * (1 + 1e-9));
}

TEST(MoverMotion, RejectsUnusableInput) {
  const RobotMotion robot = StraightRobot();
  Mover path = MakeMover(MoverScript::Type::kPath);
  path.script.waypoints = {Vec2(1, 1)};
  EXPECT_THROW(MakeMoverMotion(path, robot), std::invalid_argument);
  path.script.waypoints = {Vec2(1, 1), Vec2(1, 1)};
  EXPECT_THROW(MakeMoverMotion(path, robot), std::invalid_argument);
  path.script.waypoints = {Vec2(1, 1), Vec2(2, 1)};
  path.script.speed_mps = 0;
  EXPECT_THROW(MakeMoverMotion(path, robot), std::invalid_argument);
  path.script.speed_mps = 0.5;
  path.script.end_s = -1;
  EXPECT_THROW(MakeMoverMotion(path, robot), std::invalid_argument);
  Mover back_forth = MakeMover(MoverScript::Type::kBackForth);
  back_forth.script.waypoints = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)};
  EXPECT_THROW(MakeMoverMotion(back_forth, robot), std::invalid_argument);
  Mover square = MakeMover(MoverScript::Type::kSquare);
  square.script.corner_radius_m = 1.5;
  EXPECT_THROW(MakeMoverMotion(square, robot), std::invalid_argument);
  Mover lead = MakeMover(MoverScript::Type::kLead);
  lead.script.gap_min_m = 5.0;
  EXPECT_THROW(MakeMoverMotion(lead, robot), std::invalid_argument);
  Mover stop_go = MakeMover(MoverScript::Type::kStopGo);
  stop_go.script.waypoints = {Vec2(0, 0), Vec2(2, 0)};
  stop_go.script.go_s = 0;
  EXPECT_THROW(MakeMoverMotion(stop_go, robot), std::invalid_argument);
}

}  // namespace
}  // namespace sim
