#include "mmvo/segmentation/synthetic_correspondences.h"

#include <cmath>
#include <random>

namespace mmvo {
namespace {

// Uniform in [0, 1) and standard normal from raw mt19937 words (bit-exact everywhere).
double Uniform(std::mt19937& g) { return (double(g()) + 0.5) / 4294967296.0; }
double Normal(std::mt19937& g) {
  return std::sqrt(-2.0 * std::log(Uniform(g))) * std::cos(2.0 * M_PI * Uniform(g));
}

Pose3 MotionOf(const SyntheticMotionSpec& spec) {
  Pose3 motion = Pose3::Identity();
  const double angle = spec.rotation_axis_angle.norm();
  if (angle > 0) {
    motion.linear() = Eigen::AngleAxisd(angle, spec.rotation_axis_angle / angle).toRotationMatrix();
  }
  motion.translation() = spec.translation;
  return motion;
}

}  // namespace

SyntheticSegmentationCase MakeSyntheticCase(const SyntheticSegmentationOptions& o) {
  std::mt19937 generator(o.seed);
  SyntheticSegmentationCase result;
  int inliers = 0;
  for (int m = 0; m < int(o.motions.size()); ++m) {
    const SyntheticMotionSpec& spec = o.motions[m];
    const Pose3 motion = MotionOf(spec);
    result.motions.push_back(motion);
    for (int k = 0; k < spec.points; ++k) {
      Vec3 from = spec.centre;
      for (int a = 0; a < 3; ++a) from[a] += spec.extent_m * (2 * Uniform(generator) - 1);
      const double sigma = o.sigma_at_1m * std::max(1.0, from.z() * from.z());
      // The stated sigma has a floor so that noise-free cases still have a finite chi-square.
      Correspondence c{from, motion * from, std::max(sigma, 1e-6)};
      for (int a = 0; a < 3; ++a) c.to[a] += sigma / std::sqrt(2.0) * Normal(generator);
      for (int a = 0; a < 3; ++a) c.from[a] += sigma / std::sqrt(2.0) * Normal(generator);
      result.correspondences.push_back(c);
      result.labels.push_back(m);
      ++inliers;
    }
  }
  const int outliers = int(std::lround(o.outlier_share * inliers));
  for (int k = 0; k < outliers && inliers > 0; ++k) {
    // A point of the scene paired with a random point 0.5-3 m away: a wrong match.
    Correspondence c = result.correspondences[generator() % inliers];
    const Vec3 direction(Normal(generator), Normal(generator), Normal(generator));
    c.to += direction.normalized() * (0.5 + 2.5 * Uniform(generator));
    result.correspondences.push_back(c);
    result.labels.push_back(Segmentation::kOutlier);
  }
  return result;
}

}  // namespace mmvo
