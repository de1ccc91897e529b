// Time parametrisation of a SmoothPath for a unicycle (differential drive or a walking box): the
// fastest rest-to-rest speed profile under speed, acceleration, turn-rate and lateral
// acceleration limits, with turns on the spot at the path's pivots. The vehicle follows the path
// exactly (feed-forward tracking: v from the profile, omega = v * curvature), so the
// cross-track error is the path's own corner rounding.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "sim/motion/profile.h"
#include "sim/motion/smooth_path.h"

namespace sim::motion {

struct DriveLimits {
  double speed_mps = 0.5;          // cruise speed
  double accel_mps2 = 0.5;         // along the path, both signs
  double turn_rate_rad_s = 0.6;    // |omega|
  double turn_accel_rad_s2 = 1.2;  // |d omega / dt| of turns on the spot
  double lateral_accel_mps2 = std::numeric_limits<double>::infinity();  // v^2 * curvature
};

// A planar pose with the arc length travelled so far.
struct PlanarState {
  Vec2 position = Vec2::Zero();
  double yaw = 0;       // unwrapped [rad]
  double distance = 0;  // [m]
};

class PathTrajectory {
 public:
  // start_yaw: the initial heading; when it differs from the path's, the drive first turns on
  // the spot towards it. Limits must be positive (checked by the callers).
  PathTrajectory(SmoothPath path, const DriveLimits& limits, std::optional<double> start_yaw);

  // Time from the start until the vehicle stops at the path's end [s].
  double Duration() const { return duration_; }
  // State at time t since the start (clamped to [0, Duration()]).
  PlanarState At(double t) const;
  const SmoothPath& path() const { return path_; }

 private:
  // The speed profile between two stops, on a uniform arc-length grid: v^2 is linear in s
  // between nodes (constant acceleration), so the time at each node is exact.
  struct Stretch {
    double s0 = 0;
    double ds = 0;
    std::vector<double> speed;  // at the nodes [m/s], 0 at both ends
    std::vector<double> time;   // at the nodes, from the start of the stretch [s]
  };
  // Either a stretch of driving or a turn on the spot.
  struct Phase {
    double t0 = 0;
    double duration = 0;
    int stretch = -1;  // index into stretches_, or -1 for a turn
    double s = 0;      // turn: where
    double yaw_in = 0;
    double turn = 0;
    TrapezoidProfile turn_profile;
  };

  Stretch PlanStretch(double s0, double s1) const;
  void AddTurn(double s, double yaw_in, double turn);
  PlanarState DriveAt(const Stretch& stretch, double t) const;

  SmoothPath path_;
  DriveLimits limits_;
  std::vector<Stretch> stretches_;
  std::vector<Phase> phases_;
  double duration_ = 0;
};

}  // namespace sim::motion
