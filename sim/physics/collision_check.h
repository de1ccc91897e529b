// The Bullet check of a scenario: the robot's body, every mover's box and the static world
// (walls, props, pillars, skirting; not the floor the bodies stand on, nor the ceiling) swept
// over the whole sequence. Two bodies that interpenetrate deeper than a tolerance at any
// sampled time make the scenario invalid.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/motion/motion.h"
#include "sim/world/world.h"

namespace sim {

struct CollisionCheckOptions {
  double step_s = 0.02;        // sampling period of the sweep [s]
  double tolerance_m = 0.005;  // contacts shallower than this are touching, not overlapping [m]
  double physics_tolerance_m = 0.02;  // the same for a pair with a physics mover: its contacts
                                      // are resolved by the solver, which leaves some slop [m]
  std::string Check() const;          // empty when valid
};

struct Overlap {
  std::string first, second;  // "the robot", "mover 'walker' (id 1)", "the static world"
  std::string where;          // scenario file:line:column of the first body's node
  double time_s = 0;
  double depth_m = 0;  // penetration depth [m]
};

// The first interpenetration found, in time order (ties: robot before movers, movers in
// scenario order), or none.
std::optional<Overlap> FindOverlap(const Scenario& scenario, const World& world,
                                   const RobotMotion& robot,
                                   const std::vector<const Motion*>& movers,
                                   const CollisionCheckOptions& options = {});

// The same for a scenario on its own: builds its world and motions first (about a second for
// the textures of a paper scenario).
std::optional<Overlap> FindOverlap(const Scenario& scenario,
                                   const CollisionCheckOptions& options = {});

// Throws ScenarioError naming both bodies, the time and the depth when FindOverlap finds one.
void CheckCollisions(const Scenario& scenario, const World& world, const RobotMotion& robot,
                     const std::vector<const Motion*>& movers,
                     const CollisionCheckOptions& options = {});

}  // namespace sim
