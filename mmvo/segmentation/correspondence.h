// The input and output of motion segmentation: 3D-3D correspondences of points triangulated
// in two key frames (from = earlier, to = later, each in its camera frame), with a position
// uncertainty per point, and the segmentation found: rigid motions and a label per point.
#pragma once

#include <algorithm>
#include <filesystem>
#include <span>
#include <vector>

#include "mmvo/geometry/pose.h"

namespace mmvo {

// Stereo points are much less certain along the viewing ray than across it, so the noise of
// the position difference (to - motion * from) has two parts: `sigma` across the viewing ray
// and `sigma_ray` along it (the camera is at the origin of each key frame). Half of each
// variance is taken to come from each key frame, along that frame's own ray.
struct Correspondence {
  Vec3 from;             // point in the first key frame [m]
  Vec3 to;               // the same point in the second key frame [m]
  double sigma = 0.01;   // std of the position difference across the ray, per axis [m]
  double sigma_ray = 0;  // std along the ray [m]; 0 (or below sigma): sigma, isotropic
  double SigmaRay() const { return std::max(sigma, sigma_ray); }
};

struct Segmentation {
  static constexpr int kOutlier = -1;
  std::vector<int> labels;     // per correspondence: index into motions, or kOutlier
  std::vector<Pose3> motions;  // to_from_from of each motion: to = motion * from
};

// Throws std::invalid_argument naming the first correspondence with a non-finite coordinate
// or a sigma that is not finite and positive (sigma_ray may be 0: isotropic).
void CheckCorrespondences(std::span<const Correspondence> correspondences);

// A correspondence of two stereo-triangulated points (each in its key frame's left camera):
// across the ray each point is uncertain by its depth times pixel_sigma / fx, along the ray by
// its depth sigma; the two key frames' variances add. Throws std::invalid_argument for a point
// not in front of the camera, fx <= 0 or pixel_sigma <= 0.
Correspondence StereoCorrespondence(const Vec3& from, double from_sigma_z, const Vec3& to,
                                    double to_sigma_z, double fx, double pixel_sigma);

// FitRigidMotion stops refining after a step that moved the fit by less than this: the drop
// of the summed NormalisedResidual2 that the step predicts (step' normal step), in units of
// the stated sigmas [chi-square].
constexpr double kFitToleranceChi2 = 1e-6;

// Rigid motion (no scale) that best maps from onto to under the two-part noise: weighted
// Kabsch, then Gauss-Newton on the summed NormalisedResidual2, each step with the information
// of the rays as the motion before it turns them, until the last step moved the fit by less
// than kFitToleranceChi2 or after 10 steps (points of several bodies may never settle).
// Needs at least 3 non-collinear points; returns false otherwise.
bool FitRigidMotion(std::span<const Correspondence> correspondences, std::span<const int> indices,
                    Pose3* to_from_from);

// FitRigidMotion's refinement from the rigid motion `to_from_from` instead of the weighted
// Kabsch start (which it uses when `to_from_from` is not finite), normally to the same fixed
// point (the benchmark scores no differently), until the last step moved the fit by less
// than `tolerance_chi2` or after 10 steps. A refit of points a motion already nearly explains
// (a few members changed, one motion tried for two parts) takes fewer steps; a test that
// needs less precision than a fit can stop sooner. Isotropic noise is fitted exactly, as by
// FitRigidMotion, and the start is ignored. False, with `to_from_from` unchanged, for fewer
// than 3 or collinear points.
bool RefineRigidMotion(std::span<const Correspondence> correspondences,
                       std::span<const int> indices, Pose3* to_from_from,
                       double tolerance_chi2 = kFitToleranceChi2);

// How far one more Gauss-Newton step of FitRigidMotion would move `to_from_from`, as the
// chi-square step' normal step (infinite when the step is not finite). A converged fit is
// below kFitToleranceChi2.
double RefinementStepChi2(std::span<const Correspondence> correspondences,
                          std::span<const int> indices, const Pose3& to_from_from);

// Squared Mahalanobis residual of a correspondence under a motion: the difference against its
// covariance, sigma^2 across the rays and half of sigma_ray^2 along each key frame's ray (the
// first one's turned by the motion). Chi-square with 3 degrees of freedom for an inlier.
double NormalisedResidual2(const Correspondence& c, const Pose3& to_from_from);

// The information matrix (inverse covariance) of the difference to - motion * from under a
// motion with this rotation; NormalisedResidual2 is the difference's squared norm under it.
Eigen::Matrix3d CorrespondenceInformation(const Correspondence& c, const Eigen::Matrix3d& rotation);

// `x y z x' y' z' [sigma [sigma_ray]]` per line, `#` comments and blank lines allowed. Throws
// InputError naming the file and line for anything else (or for sigma <= 0).
std::vector<Correspondence> ReadCorrespondences(const std::filesystem::path& path);

}  // namespace mmvo
