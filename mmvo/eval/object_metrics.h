// Accuracy of one estimated object trajectory (world_from_object of a motion label) against the
// ground-truth mover it was matched to (docs/metrics.md). The estimated object frame may
// differ from the box's (origin anywhere on the object, axes arbitrary), so:
// - position is compared as is (the estimate's origin against the box centre: the paper's
//   coordinate conversion puts it at the centroid of the object's points);
// - rotation is compared after aligning the orientation at the first matched estimate t0:
//   R_gt(t)^T R_est(t) R_est(t0)^T R_gt(t0);
// - the motion error compares world-frame motions H(t) = X(t+1) X(t)^-1 between consecutive
//   matched frames, which do not depend on the choice of body frame (as VDO-SLAM/DynoSAM do);
// - the offset position error compares the body-fixed point of the estimate that tracks the box
//   centre best (the one constant body-frame offset that minimises the position RMSE), so it
//   measures the tracking of the body whatever origin was chosen.
#pragma once

#include <vector>

#include "mmvo/eval/robot_metrics.h"

namespace mmvo {

struct ObjectMetrics {
  double rmse_position_m = 0;
  double rmse_position_offset_m = 0;  // after the best constant body-frame offset (least squares)
  Vec3 best_offset_m = Vec3::Zero();  // that offset, in the estimate's body frame [m]
  double rmse_rotation_deg = 0;
  double motion_error_position_m = 0;    // RMSE of the translation of H_gt^-1 H_est
  double motion_error_rotation_deg = 0;  // RMSE of the angle of H_gt^-1 H_est
  double coverage = 0;                   // matched estimates / frames the object is visible in
  double coverage_after_detection = 0;   // the same over the visible frames from the first
                                         // matched estimate on
  int matched = 0;
  bool failed = false;  // coverage < 0.9 or rmse_position_m > 5 % of the sequence's distance
};

// visible_times_s: the frame times at which the mover is visible (ground truth); only those
// frames are evaluated. sequence_distance_m: the robot's path length, the distance of Table I.
ObjectMetrics EvaluateObject(const Trajectory& truth, const Trajectory& estimate,
                             const std::vector<double>& visible_times_s, double sequence_distance_m,
                             const MatchOptions& options = {});

}  // namespace mmvo
