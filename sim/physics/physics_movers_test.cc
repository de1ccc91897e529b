// Physics movers against mechanics with closed-form answers: free fall, sliding to rest under
// Coulomb friction, a box pushed by the robot, a tall box tipped over; and the same
// trajectory on every run.
#include "sim/physics/physics_movers.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/physics/collision_check.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

Mover PhysicsBox(int id, const Vec2& centre, const Vec3& size) {
  Mover m;
  m.id = id;
  m.name = "physics" + std::to_string(id);
  m.size = size;
  m.texture = TextureSpec{"crate", uint64_t(40 + id)};
  m.script.type = MoverScript::Type::kPhysics;
  m.script.centre = centre;
  return m;
}

Scenario Corridor(double duration_s) {
  Scenario s = testing::StraightCorridor(12.0, 2.4, 2.7, 3.0);
  s.duration_s = duration_s;
  return s;
}

std::vector<std::unique_ptr<Motion>> Motions(const Scenario& s) {
  const World world = BuildWorld(s);
  const RobotMotion robot(s.robot, s.duration_s);
  return MakeAllMoverMotions(s, world, robot);
}

TEST(PhysicsMovers, ADroppedBoxFallsFreelyThenRestsOnTheFloor) {
  Scenario s = Corridor(2.0);
  s.movers.push_back(PhysicsBox(1, Vec2(7, 0), Vec3(0.5, 0.5, 0.5)));
  s.movers[0].script.drop_height_m = 0.6;
  s.movers[0].script.restitution = 0;
  const auto motions = Motions(s);
  // Free fall until the bottom meets the floor at t = sqrt(1.2 / g) = 0.35 s. The integrator
  // (semi-implicit Euler, step dt) falls exactly z0 - g t (t + dt) / 2 at whole steps.
  const double dt = PhysicsOptions{}.step_s;
  for (int steps : {24, 48, 72}) {
    const double t = steps * dt;
    EXPECT_NEAR(motions[0]->PoseAt(t).translation().z(), 0.85 - 9.81 * t * (t + dt) / 2, 1e-6) << t;
    EXPECT_NEAR(motions[0]->PoseAt(t).translation().z(), 0.85 - 9.81 * t * t / 2, 0.01) << t;
  }
  const Pose3 rest = motions[0]->PoseAt(2.0);
  EXPECT_NEAR(rest.translation().z(), 0.25, 0.01);
  EXPECT_NEAR(rest.translation().x(), 7.0, 0.01);
  EXPECT_NEAR(Eigen::AngleAxisd(rest.linear()).angle(), 0.0, 0.01);
}

TEST(PhysicsMovers, ABouncyBoxRisesAboutESquaredTimesItsDrop) {
  Scenario s = Corridor(1.5);
  s.movers.push_back(PhysicsBox(1, Vec2(7, 0), Vec3(0.5, 0.5, 0.5)));
  s.movers[0].script.drop_height_m = 0.6;
  s.movers[0].script.restitution = 0.6;
  const auto motions = Motions(s);
  double apex = 0;  // the bottom's highest point after the first contact (t > 0.4 s)
  for (double t = 0.4; t < 1.0; t += 0.002) {
    apex = std::max(apex, motions[0]->PoseAt(t).translation().z() - 0.25);
  }
  EXPECT_GT(apex, 0.5 * 0.36 * 0.6);  // e^2 h = 0.22 m
  EXPECT_LT(apex, 1.5 * 0.36 * 0.6);
  std::printf("bounced to %.3f m (e^2 h = %.3f m)\n", apex, 0.36 * 0.6);
}

TEST(PhysicsMovers, ASlidingBoxStopsAfterVSquaredOverTwoMuG) {
  Scenario s = Corridor(2.0);
  s.movers.push_back(PhysicsBox(1, Vec2(5, 0), Vec3(0.5, 0.5, 0.3)));
  s.movers[0].script.velocity = Vec2(2.0, 0);
  s.movers[0].script.friction = 0.5;
  const auto motions = Motions(s);
  // The floor's friction is 1, Bullet combines the two by their product: mu = 0.5.
  const double distance = motions[0]->PoseAt(2.0).translation().x() - 5.0;
  const double expected = 2.0 * 2.0 / (2 * 0.5 * 9.81);  // 0.41 m, stopped after 0.41 s
  EXPECT_NEAR(distance, expected, 0.1 * expected);
  EXPECT_NEAR(motions[0]->PoseAt(1.0).translation().x(), motions[0]->PoseAt(2.0).translation().x(),
              0.002)
      << "at rest";
  std::printf("slid %.3f m (v^2 / 2 mu g = %.3f m)\n", distance, expected);
}

TEST(PhysicsMovers, TheRobotPushesABoxAlongItsPath) {
  Scenario s = Corridor(14.0);
  s.robot.path = {Vec2(3, 0), Vec2(10, 0)};
  s.robot.start_delay_s = 0;
  s.movers.push_back(PhysicsBox(1, Vec2(6, 0), Vec3(0.4, 0.4, 0.4)));
  s.movers[0].script.mass_kg = 5;
  FrameSource source(s, false);  // the Bullet sweep must accept the pushed box
  const RobotMotion& robot = source.robot();
  const FrameTruth end = source.Truth(int(13.9 * 30));
  const double robot_front = robot.PoseAt(end.time_s).translation().x() + 0.25;
  const double box_back = end.world_from_objects[0].translation().x() - 0.2;
  EXPECT_GT(end.world_from_objects[0].translation().x(), 9.0) << "pushed about 4 m";
  EXPECT_GT(box_back, robot_front - 0.02) << "in front of the robot, not inside it";
}

TEST(PhysicsMovers, ATallBoxSlidingOnAGrippyFloorTripsOver) {
  // Friction at the base decelerates it; about its centre that is a forward torque which tips
  // a box whose width over height is below mu (here 0.2 / 1.5 = 0.13 < 1).
  Scenario s = Corridor(4.0);
  s.movers.push_back(PhysicsBox(1, Vec2(5, 0), Vec3(0.2, 0.2, 1.5)));
  s.movers[0].script.velocity = Vec2(2.5, 0);
  s.movers[0].script.friction = 1.0;
  const auto motions = Motions(s);
  const Vec3 up = motions[0]->PoseAt(4.0).linear() * Vec3::UnitZ();
  EXPECT_LT(std::abs(up.z()), std::cos(60.0 * M_PI / 180))
      << "its axis must end more than 60 deg off vertical";
  EXPECT_LT(motions[0]->PoseAt(4.0).translation().z(), 0.2) << "lying on the floor";
  // A wide box (0.8 / 0.5 > mu = 0.5) slides and stays upright.
  Scenario wide = Corridor(4.0);
  wide.movers.push_back(PhysicsBox(1, Vec2(5, 0), Vec3(0.8, 0.8, 0.5)));
  wide.movers[0].script.velocity = Vec2(2.5, 0);
  const Vec3 wide_up = Motions(wide)[0]->PoseAt(4.0).linear() * Vec3::UnitZ();
  EXPECT_GT(wide_up.z(), 0.999);
}

TEST(PhysicsMovers, TheSameTrajectoryOnEveryRun) {
  Scenario s = Corridor(3.0);
  s.movers.push_back(PhysicsBox(1, Vec2(5, 0.3), Vec3(0.5, 0.4, 0.6)));
  s.movers.push_back(PhysicsBox(2, Vec2(7, -0.2), Vec3(0.4, 0.4, 0.4)));
  s.movers[0].script.velocity = Vec2(3.0, -0.2);
  s.movers[0].script.friction = 0.1;
  s.movers[0].script.spin_rad_s = 2.0;
  s.movers[0].script.drop_height_m = 0.3;
  const auto a = Motions(s), b = Motions(s);
  for (double t = 0; t <= 3.0; t += 0.1) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(a[k]->PoseAt(t).matrix(), b[k]->PoseAt(t).matrix()) << "mover " << k << " t " << t;
    }
  }
  EXPECT_GT(a[1]->PoseAt(3.0).translation().x(), 7.05) << "the first box hits the second";
}

TEST(PhysicsMovers, TheCommittedPhysicsScenarioDoesWhatItsCommentSays) {
  const Scenario s = LoadScenario("scenarios/stress/physics_boxes.yaml");
  const auto overlap = FindOverlap(s);  // the sweep the simulator runs, physics slop allowed
  EXPECT_FALSE(overlap) << overlap->first << " and " << overlap->second << " at " << overlap->time_s
                        << " s, " << overlap->depth_m << " m";
  const auto motions = Motions(s);
  auto at = [&](int id, double t) {
    for (size_t k = 0; k < s.movers.size(); ++k) {
      if (s.movers[k].id == id) return motions[k]->PoseAt(t);
    }
    throw std::logic_error("no mover " + std::to_string(id));
  };
  const double end = s.duration_s;
  EXPECT_GT(at(1, end).translation().x(), 30.0) << "pushed by the robot most of the way";
  EXPECT_GT(at(3, end).translation().x(), 15.5 + 1e-3) << "struck by the slider";
  EXPECT_LT((at(4, end).linear() * Vec3::UnitZ()).z(), 0.5) << "the tripper lies down";
  EXPECT_GT(at(6, end).translation().x(), 29.0) << "shoved ahead of the scripted box";
}

}  // namespace
}  // namespace sim
