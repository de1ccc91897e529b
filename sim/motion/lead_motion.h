// kLead movers: a box walking ahead of the robot along the robot's own path (a person walking
// in front of it).
#pragma once

#include <memory>
#include <string>

#include "sim/motion/motion.h"

namespace sim::motion {

// The box's arc length on the robot's path is the robot's distance travelled plus a gap that
// oscillates between gap_min_m and gap_max_m (starting at gap_max_m) with period gap_period_s.
// It copies what it needs of `robot`, so it may outlive it. Throws std::invalid_argument
// (prefixed with `where`) for unusable gaps.
std::unique_ptr<Motion> MakeLeadMotion(const Mover& mover, const RobotMotion& robot,
                                       const std::string& where);

}  // namespace sim::motion
