#include "mmvo/segmentation/synthetic_correspondences.h"

#include <cmath>
#include <random>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

// Uniform in [0, 1) and standard normal from raw mt19937 words (bit-exact everywhere).
double Uniform(std::mt19937& g) { return (double(g()) + 0.5) / 4294967296.0; }
double Normal(std::mt19937& g) {
  return std::sqrt(-2.0 * std::log(Uniform(g))) * std::cos(2.0 * M_PI * Uniform(g));
}

void AddStereoNoise(double across, double along, std::mt19937& g, Vec3* point) {
  const Vec3 ray = point->norm() > 0 ? point->normalized() : Vec3::UnitZ();
  const Vec3 noise(Normal(g), Normal(g), Normal(g));
  const Vec3 along_part = noise.dot(ray) * ray;
  *point += (across * (noise - along_part) + along * along_part) / std::sqrt(2.0);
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

std::string SyntheticMotionSpec::Check() const {
  if (points < 1) return "points must be >= 1";
  if (!centre.allFinite()) return "centre must be finite";
  if (!(extent_m > 0) || !std::isfinite(extent_m)) return "extent_m must be positive and finite";
  if (!translation.allFinite() || !rotation_axis_angle.allFinite()) {
    return "translation and rotation_axis_angle must be finite";
  }
  return "";
}

std::string SyntheticSegmentationOptions::Check() const {
  if (motions.empty()) return "motions must not be empty";
  for (size_t m = 0; m < motions.size(); ++m) {
    if (std::string e = motions[m].Check(); !e.empty()) {
      return "motions[" + std::to_string(m) + "]: " + e;
    }
  }
  if (!(outlier_share >= 0 && outlier_share <= 1)) return "outlier_share in [0, 1] expected";
  if (!(sigma_at_1m >= 0) || !std::isfinite(sigma_at_1m)) {
    return "sigma_at_1m must be >= 0 and finite";
  }
  if (!std::isfinite(lateral_sigma_at_1m)) {
    return "lateral_sigma_at_1m must be finite (negative: isotropic)";
  }
  return "";
}

SyntheticSegmentationCase MakeSyntheticCase(const SyntheticSegmentationOptions& o) {
  CheckOptions(o, "synthetic segmentation options");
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
      const double depth = std::max(1.0, from.z());
      const double along = o.sigma_at_1m * depth * depth;
      const double across = o.lateral_sigma_at_1m < 0 ? along : o.lateral_sigma_at_1m * depth;
      // The stated sigmas have a floor so that noise-free cases still have a finite chi-square.
      Correspondence c{from, motion * from, std::max(across, 1e-6), std::max(along, 1e-6)};
      // Each key frame's point gets half the variance, along and across its own ray.
      AddStereoNoise(across, along, generator, &c.to);
      AddStereoNoise(across, along, generator, &c.from);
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

SyntheticSegmentationOptions ThreeMotionScene(double sigma_at_1m, double lateral_sigma_at_1m,
                                              double outlier_share) {
  SyntheticSegmentationOptions o;
  o.motions = {{400, Vec3(0, 0, 6), 3.0, Vec3(0.02, 0, -0.2), Vec3(0, 0.035, 0)},
               {120, Vec3(-1.5, 0.3, 3), 0.4, Vec3(0.3, 0, 0.1), Vec3(0, -0.1, 0)},
               {80, Vec3(1.2, 0.2, 4), 0.4, Vec3(-0.1, 0, 0.4), Vec3(0.05, 0.2, 0)}};
  o.sigma_at_1m = sigma_at_1m;
  o.lateral_sigma_at_1m = lateral_sigma_at_1m;
  o.outlier_share = outlier_share;
  return o;
}

}  // namespace mmvo
