#pragma once

#include "sim/motion/motion.h"
#include "sim/world/world.h"

namespace sim {

// Geometric checks of a scenario against its floor: the robot's start and path stay clear of
// the walls, and no mover's footprint is inside a wall when it starts or at any time of the
// sequence (sampled every 0.05 s). Throws ScenarioError naming the scenario line of the robot or
// mover, the time and what is wrong.
void CheckScenarioGeometry(const Scenario& scenario, const FloorOutline& outline,
                           const RobotMotion& robot);
// The same with every mover's motion given (physics movers have no script to build one from).
void CheckScenarioGeometry(const Scenario& scenario, const FloorOutline& outline,
                           const RobotMotion& robot, const std::vector<const Motion*>& movers);

}  // namespace sim
