#include "sim/world/validate.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace {

constexpr double kCheckStep_s = 0.05;
constexpr double kRobotRadius_m = 0.2;  // the base's footprint for the wall-clearance check

std::string Seconds(double t) {
  std::ostringstream s;
  s.precision(3);
  s << t << " s";
  return s.str();
}

// Points around a box footprint every 5 cm.
std::vector<Vec2> FootprintPerimeter(const Pose3& world_from_object, const Vec3& size) {
  std::vector<Vec2> points;
  const Vec2 half(size.x() / 2, size.y() / 2);
  const Vec2 corners[4] = {
      {-half.x(), -half.y()}, {half.x(), -half.y()}, {half.x(), half.y()}, {-half.x(), half.y()}};
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = corners[i], b = corners[(i + 1) % 4];
    const int steps = std::max(1, int(std::ceil((b - a).norm() / 0.05)));
    for (int k = 0; k < steps; ++k) {
      const Vec2 local = a + (b - a) * (double(k) / steps);
      const Vec3 world = world_from_object * Vec3(local.x(), local.y(), 0);
      points.push_back(world.head<2>());
    }
  }
  return points;
}

void CheckMover(const Mover& mover, const Motion& motion, const FloorOutline& outline,
                double duration_s) {
  for (double t = 0; t <= duration_s + 1e-9; t += kCheckStep_s) {
    for (const Vec2& p : FootprintPerimeter(motion.PoseAt(t), mover.size)) {
      if (!outline.Contains(p)) {
        const bool at_start = t <= std::max(mover.script.start_s, 0.0) + 1e-9;
        throw ScenarioError(mover.where + ": mover '" + mover.name + "' (id " +
                            std::to_string(mover.id) + ") is inside a wall " +
                            (at_start ? "where it starts" : "at t = " + Seconds(t)) +
                            ": its footprint reaches (" + std::to_string(p.x()) + ", " +
                            std::to_string(p.y()) + "), outside the floor");
      }
    }
  }
}

void CheckRobot(const Scenario& scenario, const FloorOutline& outline, const RobotMotion& robot) {
  for (double t = 0; t <= scenario.duration_s + 1e-9; t += kCheckStep_s) {
    const Vec2 p = robot.PoseAt(t).translation().head<2>();
    if (!outline.Contains(p) || outline.DistanceToWall(p) < kRobotRadius_m) {
      throw ScenarioError(scenario.robot.where + ": the robot comes within " +
                          std::to_string(kRobotRadius_m) + " m of a wall (or leaves the floor) " +
                          (t == 0 ? "where it starts" : "at t = " + Seconds(t)) + ", at (" +
                          std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")");
    }
  }
}

}  // namespace

void CheckScenarioGeometry(const Scenario& scenario, const FloorOutline& outline,
                           const RobotMotion& robot) {
  std::vector<std::unique_ptr<Motion>> owned;
  std::vector<const Motion*> movers;
  CheckRobot(scenario, outline, robot);  // before the movers: their scripts may need the robot
  for (const Mover& mover : scenario.movers) {
    owned.push_back(MakeMoverMotion(mover, robot));
    movers.push_back(owned.back().get());
  }
  CheckScenarioGeometry(scenario, outline, robot, movers);
}

void CheckScenarioGeometry(const Scenario& scenario, const FloorOutline& outline,
                           const RobotMotion& robot, const std::vector<const Motion*>& movers) {
  if (movers.size() != scenario.movers.size()) {
    throw std::invalid_argument("CheckScenarioGeometry: one motion per mover expected");
  }
  CheckRobot(scenario, outline, robot);
  for (size_t k = 0; k < movers.size(); ++k) {
    CheckMover(scenario.movers[k], *movers[k], outline, scenario.duration_s);
  }
}

}  // namespace sim
