// Motion-only bundle adjustment (one camera pose against fixed points) by Levenberg-Marquardt
// on its 6 x 6 normal equations. Ceres solves the same problem per frame (DENSE_QR), but for a
// 6-parameter problem most of its time is setting the problem up: one cost and one loss object
// per observation, its program and evaluator built anew each time. The model and the loop are
// Ceres' (levenberg_marquardt.h, the same Huber loss and optional pose prior).
#pragma once

#include <vector>

#include "mmvo/odometry/bundle_adjustment.h"
#include "mmvo/odometry/levenberg_marquardt.h"

namespace mmvo {

// Refines *cam_from_ref against the observations flagged in `active` (one flag per
// observation), with `prior` (optional) as one more term, over options.pose_iterations
// iterations at most. The pose changes only by steps that lower the cost.
LmSummary SolvePoseOnly(const StereoRig& rig, const BundleAdjustmentOptions& options,
                        const std::vector<PoseObservation>& observations,
                        const std::vector<bool>& active, const PosePrior* prior,
                        Pose3* cam_from_ref);

}  // namespace mmvo
