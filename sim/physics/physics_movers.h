// Physics-driven movers (script type `physics`): rigid boxes under gravity and friction,
// simulated with Bullet at a fixed step over the whole sequence before anything is rendered.
// The floor, walls and props are static; the robot's body box and every scripted mover are
// kinematic bodies that push them; the physics boxes collide with all of these and with each
// other. The trajectories are recorded every step and interpolated, so PoseAt(t) is cheap and
// the same bytes come out on every run (one thread, fixed step).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/motion/motion.h"
#include "sim/world/world.h"

namespace sim {

struct PhysicsOptions {
  double step_s = 1.0 / 240;   // fixed simulation step [s]
  int solver_iterations = 20;  // sequential-impulse iterations per step
  double gravity_mps2 = 9.81;  // [m/s^2]
  std::string Check() const;   // empty when valid
};

// Poses recorded at a fixed step from t = 0, interpolated (linear position, slerp rotation);
// held at the ends.
class RecordedMotion : public Motion {
 public:
  RecordedMotion(double step_s, std::vector<Pose3> poses);
  Pose3 PoseAt(double t) const override;

 private:
  double step_s_;
  std::vector<Pose3> poses_;
};

// Simulates the scenario's `physics` movers. `scripted[k]` is mover k's motion, null for the
// physics movers. Returns one motion per mover slot: the recorded trajectory for each physics
// mover, null for the others. Throws std::invalid_argument for bad options.
std::vector<std::unique_ptr<Motion>> SimulatePhysicsMovers(
    const Scenario& scenario, const World& world, const RobotMotion& robot,
    const std::vector<const Motion*>& scripted, const PhysicsOptions& options = {});

// Every mover's motion in scenario order: scripted ones from their scripts, the physics ones
// simulated among them.
std::vector<std::unique_ptr<Motion>> MakeAllMoverMotions(const Scenario& scenario,
                                                         const World& world,
                                                         const RobotMotion& robot,
                                                         const PhysicsOptions& options = {});

}  // namespace sim
