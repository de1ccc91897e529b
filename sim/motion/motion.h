// Every motion in the simulator is a smooth pose(t) behind one interface (docs/architecture.md).
#pragma once

#include <memory>

#include "mmvo/geometry/pose.h"
#include "sim/scenario/scenario.h"

namespace sim {

class Motion {
 public:
  virtual ~Motion() = default;
  // world_from_body at time t [s]; defined for every t (constant before the start and after the
  // end of the motion).
  virtual Pose3 PoseAt(double t) const = 0;
};

// The robot base (REP-103: x forward, y left, z up; origin on the floor): a differential drive
// that follows the scenario's path with speed, acceleration and turn-rate limits, or drives
// forward and back. The drive is integrated once at construction on a fine fixed step, and
// PoseAt interpolates it, so PoseAt is cheap and exact to what the renderer and ground truth use.
class RobotMotion : public Motion {
 public:
  // duration_s: integrate at least this long. Throws std::invalid_argument for an unusable path.
  RobotMotion(const Robot& robot, double duration_s);
  ~RobotMotion() override;
  Pose3 PoseAt(double t) const override;
  // Distance the base has travelled from time 0 to t [m].
  double DistanceAt(double t) const;
  // Position of the base's own path at arc length s travelled (for movers that lead the robot).
  Pose3 PoseAtDistance(double s) const;
  // Time at which the robot has finished its path and stopped [s].
  double EndTime() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// world_from_object for a mover (object frame: box centre, axes along the box edges; the box
// rests on the floor, so its centre is at z = size.z / 2). `robot` is used by kLead scripts.
std::unique_ptr<Motion> MakeMoverMotion(const Mover& mover, const RobotMotion& robot);

}  // namespace sim
