#include "mmvo/odometry/bundle_adjustment.h"

#include <ceres/ceres.h>

#include <cmath>
#include <stdexcept>

#include "mmvo/odometry/pose_bundle.h"
#include "mmvo/odometry/schur_bundle.h"

namespace mmvo {
namespace {

ceres::Solver::Options QuietOptions(int iterations, ceres::LinearSolverType solver) {
  ceres::Solver::Options options;
  options.linear_solver_type = solver;
  options.max_num_iterations = iterations;
  options.num_threads = 1;  // deterministic and within the one-core budget
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

// The problems are built by this file from checked inputs; Ceres' own argument checks cost
// more than the small motion-only problems take to solve.
ceres::Problem::Options FastProblem() {
  ceres::Problem::Options options;
  options.disable_all_safety_checks = true;
  return options;
}

// The residuals' own test (reprojection_error.cc): a point must lie in front of the camera.
bool InFront(const Pose3& cam_from_ref, const Vec3& point_ref) {
  return (cam_from_ref * point_ref).z() > 1e-6;
}

double Threshold(const BundleAdjustmentOptions& o, const Measurement& m) {
  return m.u_right >= 0 ? o.chi2_stereo : o.chi2_mono;
}

ceres::CostFunction* PoseCost(const StereoRig& rig, const PoseObservation& obs, double sigma) {
  if (obs.measurement.u_right >= 0) {
    return new PoseOnlyCost<3>(rig, obs.measurement, sigma, obs.point_ref);
  }
  return new PoseOnlyCost<2>(rig, obs.measurement, sigma, obs.point_ref);
}

ceres::CostFunction* BundleCost(const StereoRig& rig, const Measurement& m, double sigma) {
  if (m.u_right >= 0) return new ReprojectionCost<3>(rig, m, sigma);
  return new ReprojectionCost<2>(rig, m, sigma);
}

// Motion-only BA by Ceres' DENSE_QR: the reference for SolvePoseOnly.
void SolvePoseCeres(const StereoRig& rig, const BundleAdjustmentOptions& o,
                    const std::vector<PoseObservation>& observations,
                    const std::vector<bool>& active, const PosePrior* prior, Pose3* cam_from_ref) {
  PoseParameters pose = ToParameters(*cam_from_ref);
  ceres::Problem problem(FastProblem());
  problem.AddParameterBlock(pose.data(), 7, new PoseManifold);
  for (size_t i = 0; i < observations.size(); ++i) {
    if (!active[i]) continue;
    problem.AddResidualBlock(
        PoseCost(rig, observations[i], o.pixel_sigma_px),
        new ceres::HuberLoss(std::sqrt(Threshold(o, observations[i].measurement))), pose.data());
  }
  if (prior) AddPosePrior(*prior, pose.data(), &problem);
  ceres::Solver::Summary summary;
  ceres::Solve(QuietOptions(o.pose_iterations, ceres::DENSE_QR), &problem, &summary);
  if (summary.IsSolutionUsable()) *cam_from_ref = FromParameters(pose);
}

// Local BA by Ceres' DENSE_SCHUR: the reference for SolveLocalBundleSchur.
void SolveLocalBundleCeres(const StereoRig& rig, const BundleAdjustmentOptions& o,
                           const std::vector<bool>& active, LocalBundle* bundle) {
  std::vector<PoseParameters> poses;
  for (const Pose3& pose : bundle->cam_from_ref) poses.push_back(ToParameters(pose));
  ceres::Problem problem(FastProblem());
  PoseManifold* manifold = new PoseManifold;  // shared by the pose blocks, owned by problem
  for (PoseParameters& pose : poses) problem.AddParameterBlock(pose.data(), 7, manifold);
  const std::vector<Vec3> start_points = bundle->points_ref;
  for (size_t i = 0; i < bundle->observations.size(); ++i) {
    const LocalBundle::Observation& obs = bundle->observations[i];
    if (!active[i]) continue;
    problem.AddResidualBlock(BundleCost(rig, obs.measurement, o.pixel_sigma_px),
                             new ceres::HuberLoss(std::sqrt(Threshold(o, obs.measurement))),
                             poses[obs.camera].data(), bundle->points_ref[obs.point].data());
  }
  for (size_t c = 0; c < poses.size(); ++c) {
    if (bundle->fixed[c]) problem.SetParameterBlockConstant(poses[c].data());
  }
  const int prior_camera = bundle->prior_camera;
  if (prior_camera >= 0 && prior_camera < int(poses.size()) && !bundle->fixed[prior_camera] &&
      problem.NumResidualBlocks() > 0) {
    AddPosePrior(bundle->prior, poses[size_t(prior_camera)].data(), &problem);
  }
  if (problem.NumResidualBlocks() > 0) {
    ceres::Solver::Summary summary;
    ceres::Solve(QuietOptions(o.local_iterations, ceres::DENSE_SCHUR), &problem, &summary);
    if (summary.IsSolutionUsable()) {
      for (size_t c = 0; c < poses.size(); ++c) bundle->cam_from_ref[c] = FromParameters(poses[c]);
    } else {
      bundle->points_ref = start_points;  // keep the bundle as it came
    }
  }
}

}  // namespace

std::string BundleAdjustmentOptions::Check() const {
  if (!(pixel_sigma_px > 0)) return "pixel_sigma_px must be > 0";
  if (!(chi2_stereo > 0) || !(chi2_mono > 0)) return "chi-square thresholds must be > 0";
  if (pose_iterations < 1 || pose_rounds < 1 || local_iterations < 1) {
    return "iterations and rounds must be >= 1";
  }
  if (solver != "mmvo" && solver != "ceres") {
    return "solver must be mmvo or ceres, not '" + solver + "'";
  }
  return "";
}

std::vector<bool> OptimizePose(const StereoRig& rig,
                               const std::vector<PoseObservation>& observations,
                               const BundleAdjustmentOptions& o, Pose3* cam_from_ref,
                               const PosePrior* prior) {
  std::vector<bool> inlier(observations.size(), true);
  if (observations.size() < 3) return inlier;
  for (int round = 0; round < o.pose_rounds; ++round) {
    // A point behind the start pose has no residual there (Ceres would refuse to start).
    int active = 0;
    for (size_t i = 0; i < observations.size(); ++i) {
      if (inlier[i] && !InFront(*cam_from_ref, observations[i].point_ref)) inlier[i] = false;
      active += inlier[i];
    }
    if (active < 3) break;
    if (o.solver == "mmvo") {
      SolvePoseOnly(rig, o, observations, inlier, prior, cam_from_ref);
    } else {
      SolvePoseCeres(rig, o, observations, inlier, prior, cam_from_ref);
    }
    for (size_t i = 0; i < observations.size(); ++i) {
      const PoseObservation& obs = observations[i];
      inlier[i] = ObservationChi2(rig, obs.measurement, o.pixel_sigma_px, *cam_from_ref,
                                  obs.point_ref) <= Threshold(o, obs.measurement);
    }
  }
  return inlier;
}

std::vector<bool> OptimizeLocalBundle(const StereoRig& rig, const BundleAdjustmentOptions& o,
                                      LocalBundle* bundle) {
  if (bundle->fixed.size() != bundle->cam_from_ref.size()) {
    throw std::invalid_argument("OptimizeLocalBundle: one fixed flag per pose expected");
  }
  // Points behind a camera at the start stay out (and come out as outliers below).
  std::vector<bool> active(bundle->observations.size());
  for (size_t i = 0; i < active.size(); ++i) {
    const LocalBundle::Observation& obs = bundle->observations[i];
    active[i] =
        InFront(bundle->cam_from_ref[size_t(obs.camera)], bundle->points_ref[size_t(obs.point)]);
  }
  if (o.solver == "mmvo") {
    SolveLocalBundleSchur(rig, o, active, bundle);
  } else {
    SolveLocalBundleCeres(rig, o, active, bundle);
  }
  std::vector<bool> inlier(bundle->observations.size());
  for (size_t i = 0; i < inlier.size(); ++i) {
    const LocalBundle::Observation& obs = bundle->observations[i];
    inlier[i] =
        ObservationChi2(rig, obs.measurement, o.pixel_sigma_px, bundle->cam_from_ref[obs.camera],
                        bundle->points_ref[obs.point]) <= Threshold(o, obs.measurement);
  }
  return inlier;
}

}  // namespace mmvo
