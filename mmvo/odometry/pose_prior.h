// A prior on one camera pose: where a motion model expects it, with the spread it allows.
// The per-object odometry gives one from the body's motion in the ground frame (a body seen
// from behind far away shows its yaw only through depth differences of a fraction of a pixel,
// so one frame alone leaves it uncertain by degrees; its motion from frame to frame is smooth).
#pragma once

#include <ceres/ceres.h>

#include "mmvo/geometry/pose.h"

namespace mmvo {

struct PosePrior {
  Pose3 cam_from_ref = Pose3::Identity();  // the expected pose
  Vec3 pivot_ref = Vec3::Zero();           // the point whose position position_sigma_m bounds (the
                                           // body's centre: a turn about it moves it least)
  double rotation_sigma_rad = 0;           // spread of the rotation about the expected one [rad]
  double position_sigma_m = 0;             // spread of the pivot's position in the camera [m]
  double huber_sigmas = 3;  // beyond this many sigmas the prior grows linearly only (a
                            // collision may break the motion model) [sigma]
  // A body on the floor (optional): with up_cam set, the rotation about it (the body's turn)
  // and the pivot's shift across it (along the floor) have the sigmas above, 0 leaving them
  // free; the rotation about the other two axes (tilt) and the pivot's shift along up (height)
  // have these.
  Vec3 up_cam = Vec3::Zero();  // the floor's up in the camera [unit]; zero: no floor axes
  double tilt_sigma_rad = 0;   // spread of the tilt about the expected one [rad]
  double height_sigma_m = 0;   // spread of the pivot's height about the expected one [m]
};

// The weights of the rotation and of the pivot's position residuals (a residual is its weight
// times the error): isotropic one over the sigmas, or split along and across up_cam.
void PriorWeights(const PosePrior& prior, Mat3* rotation_weight, Mat3* position_weight);

// The 6 residuals (the weights times the rotation vector of R R_expected^T, then times the
// pivot's position in the camera minus the expected one) on a pose block of seven
// (reprojection_error.h), with its tangent-space Jacobian.
class PosePriorCost : public ceres::SizedCostFunction<6, 7> {
 public:
  explicit PosePriorCost(const PosePrior& prior) : prior_(prior) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  PosePrior prior_;
};

// Adds the prior (with its Huber loss) on the pose block to `problem`.
void AddPosePrior(const PosePrior& prior, double* pose_block, ceres::Problem* problem);

}  // namespace mmvo
