// Small hand-built scenarios with analytic answers, for the simulator's tests.
#pragma once

#include "sim/scenario/scenario.h"

namespace sim::testing {

// A straight corridor from x = 0 to x = length along y = 0 (walls at y = +-width/2, end walls
// at x = 0 and x = length, ceiling at height), no props, no skirting; the robot stands still at
// (robot_x, 0) facing +x with a level camera. Noise-free camera unless noise is set.
Scenario StraightCorridor(double length = 10.0, double width = 2.0, double height = 2.7,
                          double robot_x = 5.0);

// Adds a static box mover (id) centred at (x, y) on the floor with the given size and yaw.
void AddStaticBox(Scenario& scenario, int id, const Vec2& xy, const Vec3& size, double yaw_rad);

}  // namespace sim::testing
