// Bundle adjustment with Ceres for stereo tracking: motion-only (one camera pose against fixed
// points) and local (a window of key-frame poses and the points they see), both with a Huber
// loss and outlier classification by a chi-square test, as ORB-SLAM2 does.
#pragma once

#include <string>
#include <vector>

#include "mmvo/odometry/pose_prior.h"
#include "mmvo/odometry/reprojection_error.h"

namespace mmvo {

struct BundleAdjustmentOptions {
  double pixel_sigma_px = 0.7;  // measurement noise of (u, v, u_right) [px]
  double chi2_stereo = 7.815;   // 95 % of chi-square with 3 DoF: outlier above
  double chi2_mono = 5.991;     // 95 % of chi-square with 2 DoF: outlier above
  int pose_iterations = 10;     // Levenberg-Marquardt iterations per motion-only round
  int pose_rounds = 2;          // rounds of optimise, classify, drop outliers
  int local_iterations = 5;     // Levenberg-Marquardt iterations of local BA
  // The solvers of both: "mmvo" (ours: pose_bundle.h for motion-only BA, schur_bundle.h for
  // local BA) or "ceres" (Ceres' DENSE_QR and DENSE_SCHUR on the same model; the reference
  // the tests hold ours to).
  std::string solver = "mmvo";
  std::string Check() const;
};

struct PoseObservation {
  Vec3 point_ref;           // fixed point in the rigid body's reference frame [m]
  Measurement measurement;  // u_right < 0: monocular
};

// Refines *cam_from_ref, with `prior` (optional) as one more term; returns an inlier flag per
// observation (false also for points behind the camera). Leaves the pose as it was if fewer
// than 3 observations are given.
std::vector<bool> OptimizePose(const StereoRig& rig,
                               const std::vector<PoseObservation>& observations,
                               const BundleAdjustmentOptions& options, Pose3* cam_from_ref,
                               const PosePrior* prior = nullptr);

struct LocalBundle {
  struct Observation {
    int camera = 0, point = 0;
    Measurement measurement;  // u_right < 0: monocular
  };
  std::vector<Pose3> cam_from_ref;  // one per key frame
  std::vector<bool> fixed;          // poses held constant (the gauge)
  std::vector<Vec3> points_ref;
  std::vector<Observation> observations;
  int prior_camera = -1;  // the pose `prior` applies to (-1: none)
  PosePrior prior;
};

// Refines the free poses and all points in place; returns an inlier flag per observation
// after the optimisation.
std::vector<bool> OptimizeLocalBundle(const StereoRig& rig, const BundleAdjustmentOptions& options,
                                      LocalBundle* bundle);

}  // namespace mmvo
