// Accuracy of an estimated trajectory against ground truth, as docs/metrics.md and the
// field's tools (evo) define it: origin-aligned position and rotation RMSE (evo_ape
// --align_origin), SE(3) Umeyama-aligned ATE (evo_ape --align), RPE per frame (evo_rpe
// --delta 1 --delta_unit f), end-point drift in % of the distance travelled, and coverage.
#pragma once

#include <string>
#include <vector>

#include "mmvo/io/trajectory.h"

namespace mmvo {

struct MatchOptions {
  double max_time_difference_s = 0.01;  // evo's --t_max_diff default [s]
  std::string Check() const;
};

// Indices (ground truth, estimate) of poses whose times differ by at most max_time_difference_s,
// each ground-truth pose matched to the nearest estimate, in time order.
std::vector<std::pair<size_t, size_t>> MatchByTime(const Trajectory& truth,
                                                   const Trajectory& estimate,
                                                   const MatchOptions& options);

struct TrajectoryMetrics {
  double rmse_position_m = 0;    // after aligning the first matched pose
  double rmse_rotation_deg = 0;  // after aligning the first matched pose
  double ate_se3_m = 0;          // position RMSE after the best rigid (SE(3)) alignment
  double rpe_position_m = 0;     // RMSE of the frame-to-frame relative translation error
  double rpe_rotation_deg = 0;   // RMSE of the frame-to-frame relative rotation error
  double drift_percent = 0;      // final position error (origin aligned) / distance * 100
  double distance_m = 0;         // length of the ground-truth path over the matched frames
  double coverage = 0;           // matched estimates / ground-truth poses
  int matched = 0;               // number of matched poses
  bool failed = false;           // coverage < 0.9 or rmse_position_m > 5 % of distance_m
};

// Position error over time of the matched poses: origin-aligned (align_origin, the robot) or as
// is (objects). For plots.
struct ErrorSeries {
  std::vector<double> time_s;
  std::vector<double> error_m;
};
ErrorSeries PositionErrorSeries(const Trajectory& truth, const Trajectory& estimate,
                                bool align_origin, const MatchOptions& options = {});

// world_from_X trajectories; an estimate with no match gives coverage 0 and failed = true.
TrajectoryMetrics EvaluateTrajectory(const Trajectory& truth, const Trajectory& estimate,
                                     const MatchOptions& options = {});

}  // namespace mmvo
