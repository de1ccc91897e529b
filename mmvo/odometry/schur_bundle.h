// Local bundle adjustment by Levenberg-Marquardt on the reduced camera system: the points are
// eliminated by the Schur complement, the few free key-frame poses solved densely. This is the
// problem Ceres' DENSE_SCHUR solves, written out for its one shape here (2- or 3-row
// reprojection residuals, 6-dof poses, 3-dof points, a Huber loss per residual): Ceres has no
// template specialisation for 3-row residuals on 6-dof poses, and its dynamic-size eliminator
// and per-solve problem setup took four times as long per key frame (docs/performance.md).
// The model is Ceres': Huber by reweighting (the residual and Jacobian scaled by the root of
// the loss' slope), and Ceres' Levenberg-Marquardt loop (levenberg_marquardt.h).
#pragma once

#include <vector>

#include "mmvo/odometry/bundle_adjustment.h"
#include "mmvo/odometry/levenberg_marquardt.h"

namespace mmvo {

using SchurSolveSummary = LmSummary;

// Refines the free poses and the points of `bundle` in place over `options.local_iterations`
// iterations at most, from the observations flagged in `active` (one flag per observation;
// the others take no part). The bundle is changed only by steps that lower the cost.
SchurSolveSummary SolveLocalBundleSchur(const StereoRig& rig,
                                        const BundleAdjustmentOptions& options,
                                        const std::vector<bool>& active, LocalBundle* bundle);

}  // namespace mmvo
