#include "mmvo/segmentation/correspondence.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mmvo/io/input_error.h"

namespace mmvo {

namespace {

// The difference to - motion * from is noisy in both key frames: half of each stated variance
// comes from each, along that frame's own viewing ray (the first frame's turned by the
// motion's rotation). Its covariance is sigma^2 I + h (a a' + b b') with the two rays a, b and
// h = (sigma_ray^2 - sigma^2) / 2. Returns h / sigma^2.
double AlongRayShare(const Correspondence& c) {
  return 0.5 * (c.SigmaRay() * c.SigmaRay() - c.sigma * c.sigma) / (c.sigma * c.sigma);
}

Vec3 UnitOr(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 0 ? Vec3(v / n) : fallback;
}

// Information matrix (inverse covariance) of the difference under a motion's rotation, by the
// Woodbury identity on the two rank-one terms.
Eigen::Matrix3d Information(const Correspondence& c, const Eigen::Matrix3d& rotation) {
  const double inverse_sigma2 = 1.0 / (c.sigma * c.sigma), q = AlongRayShare(c);
  if (!(q > 0)) return inverse_sigma2 * Eigen::Matrix3d::Identity();
  const Vec3 a = UnitOr(c.to, Vec3::UnitZ()), b = rotation * UnitOr(c.from, Vec3::UnitZ());
  // inner = I / q + [a b]'[a b] = [[d, ab], [ab, d]], inverted in closed form.
  const double d = 1 / q + 1, ab = a.dot(b), det = d * d - ab * ab;
  const Eigen::Matrix3d removed =
      (d * (a * a.transpose() + b * b.transpose()) - ab * (a * b.transpose() + b * a.transpose())) /
      det;
  return inverse_sigma2 * (Eigen::Matrix3d::Identity() - removed);
}

Eigen::Matrix3d Hat(const Vec3& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Weighted Kabsch with one weight per point (1 / sigma_ray^2, the conservative one). False
// for collinear or coincident points.
bool Kabsch(std::span<const Correspondence> correspondences, std::span<const int> indices,
            Pose3* to_from_from) {
  double weight_sum = 0;
  Vec3 from_mean = Vec3::Zero(), to_mean = Vec3::Zero();
  for (int i : indices) {
    const Correspondence& c = correspondences[i];
    const double w = 1.0 / (c.SigmaRay() * c.SigmaRay());
    weight_sum += w, from_mean += w * c.from, to_mean += w * c.to;
  }
  from_mean /= weight_sum, to_mean /= weight_sum;
  Eigen::Matrix3d from_spread = Eigen::Matrix3d::Zero(), cross = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Correspondence& c = correspondences[i];
    const double w = 1.0 / (c.SigmaRay() * c.SigmaRay()) / weight_sum;
    const Vec3 f = c.from - from_mean;
    from_spread += w * f * f.transpose();
    cross += w * (c.to - to_mean) * f.transpose();
  }
  // Collinear (or coincident) points leave the rotation about their line free.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(from_spread);
  const Vec3 extent = spread.eigenvalues();  // ascending
  if (!(extent(1) > 1e-12 * extent(2))) return false;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) flip(2, 2) = -1;
  *to_from_from = Pose3::Identity();
  to_from_from->linear() = svd.matrixU() * flip * svd.matrixV().transpose();
  to_from_from->translation() = to_mean - to_from_from->linear() * from_mean;
  return to_from_from->matrix().allFinite();
}

// Gauss-Newton steps on the summed NormalisedResidual2, left perturbation (rotation, shift).
void RefineAnisotropic(std::span<const Correspondence> correspondences,
                       std::span<const int> indices, int iterations, Pose3* to_from_from) {
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> gradient = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i : indices) {
      const Correspondence& c = correspondences[i];
      const Vec3 moved = *to_from_from * c.from;
      Eigen::Matrix<double, 3, 6> jacobian;
      jacobian << -Hat(moved), Eigen::Matrix3d::Identity();
      const Eigen::Matrix3d information = Information(c, to_from_from->linear());
      normal += jacobian.transpose() * information * jacobian;
      gradient += jacobian.transpose() * information * (moved - c.to);
    }
    const Eigen::Matrix<double, 6, 1> step = -normal.ldlt().solve(gradient);
    if (!step.allFinite()) return;
    const double angle = step.head<3>().norm();
    const Eigen::Matrix3d turn =
        angle > 0 ? Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    to_from_from->linear() = turn * to_from_from->linear();
    to_from_from->translation() = turn * to_from_from->translation() + step.tail<3>();
  }
}

}  // namespace

void CheckCorrespondences(std::span<const Correspondence> correspondences) {
  for (size_t i = 0; i < correspondences.size(); ++i) {
    const Correspondence& c = correspondences[i];
    const bool finite = c.from.allFinite() && c.to.allFinite() && std::isfinite(c.sigma_ray);
    if (!finite || !(c.sigma > 0 && std::isfinite(c.sigma)) || !(c.sigma_ray >= 0)) {
      throw std::invalid_argument("correspondence " + std::to_string(i) +
                                  ": finite coordinates, sigma > 0 and sigma_ray >= 0 expected");
    }
  }
}

Correspondence StereoCorrespondence(const Vec3& from, double from_sigma_z, const Vec3& to,
                                    double to_sigma_z, double fx, double pixel_sigma) {
  if (!(from.z() > 0 && to.z() > 0 && fx > 0 && pixel_sigma > 0)) {
    throw std::invalid_argument(
        "stereo correspondence: points in front of the camera, fx > 0 and pixel_sigma > 0 "
        "expected");
  }
  const double from_across = from.z() * pixel_sigma / fx, to_across = to.z() * pixel_sigma / fx;
  Correspondence c{from, to};
  c.sigma = std::sqrt(from_across * from_across + to_across * to_across);
  c.sigma_ray = std::sqrt(from_sigma_z * from_sigma_z + to_sigma_z * to_sigma_z);
  return c;
}

bool FitRigidMotion(std::span<const Correspondence> correspondences, std::span<const int> indices,
                    Pose3* to_from_from) {
  if (indices.size() < 3) return false;
  if (!Kabsch(correspondences, indices, to_from_from)) return false;
  const bool isotropic = std::all_of(indices.begin(), indices.end(), [&](int i) {
    return correspondences[i].SigmaRay() == correspondences[i].sigma;
  });
  if (!isotropic) RefineAnisotropic(correspondences, indices, 2, to_from_from);
  return to_from_from->matrix().allFinite();
}

double NormalisedResidual2(const Correspondence& c, const Pose3& to_from_from) {
  const Vec3 e = to_from_from * c.from - c.to;
  const double inverse_sigma2 = 1.0 / (c.sigma * c.sigma), q = AlongRayShare(c);
  if (!(q > 0)) return e.squaredNorm() * inverse_sigma2;
  // e' Information e in closed form: the covariance is diagonal in the directions of a + b
  // and a - b, with variances sigma^2 (1 + q (1 +- a.b)), and sigma^2 normal to both. Each
  // term below is the part of |e|^2 along one of them that its larger variance forgives.
  const Vec3 a = UnitOr(c.to, Vec3::UnitZ());
  const Vec3 b = to_from_from.linear() * UnitOr(c.from, Vec3::UnitZ());
  const double pa = a.dot(e), pb = b.dot(e), ab = a.dot(b);
  const double forgiven = q * ((pa + pb) * (pa + pb) / (2 * (1 + q * (1 + ab))) +
                               (pa - pb) * (pa - pb) / (2 * (1 + q * (1 - ab))));
  return std::max(0.0, e.squaredNorm() - forgiven) * inverse_sigma2;
}

std::vector<Correspondence> ReadCorrespondences(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::vector<Correspondence> correspondences;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    double v[8];
    int count = 0;
    while (count < 8 && fields >> v[count]) ++count;
    std::string rest;
    const bool trailing = !fields.eof() && (fields.clear(), fields >> rest);
    if (count == 0 && !trailing) continue;  // blank or comment
    auto bad = [&](const std::string& what) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": " + what +
                       " (expected `x y z x' y' z' [sigma [sigma_ray]]`)");
    };
    if (trailing) bad("unexpected '" + rest + "'");
    if (count < 6) bad("only " + std::to_string(count) + " numbers");
    Correspondence c{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
    if (count >= 7) {
      if (!(v[6] > 0)) bad("sigma must be > 0");
      c.sigma = v[6];
    }
    if (count == 8) {
      if (!(v[7] > 0)) bad("sigma_ray must be > 0");
      c.sigma_ray = v[7];
    }
    correspondences.push_back(c);
  }
  return correspondences;
}

}  // namespace mmvo
