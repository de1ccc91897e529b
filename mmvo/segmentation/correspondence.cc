#include "mmvo/segmentation/correspondence.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <fstream>
#include <limits>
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

// True when every point's noise is isotropic: weighted Kabsch is then the exact fit.
bool Isotropic(std::span<const Correspondence> correspondences, std::span<const int> indices) {
  return std::all_of(indices.begin(), indices.end(), [&](int i) {
    return correspondences[i].SigmaRay() == correspondences[i].sigma;
  });
}

// Most fits settle in 3-4 steps; a small, far cluster (along-ray sigma 23 times the across one)
// may take up to 10. After two steps such a fit is still 0.4-0.5 sigma from the fixed point at
// its points (sequence V, pairs 80-85 and 214-219), which moves small boxes towards the ground
// and into its merge. Points of several bodies (a mixed small cluster, outliers) may never
// settle: they stop here, with a fit that explains few of them either way.
constexpr int kMaxRefineSteps = 10;

// One Gauss-Newton step on the summed NormalisedResidual2 (left perturbation: rotation,
// shift), with the information of the rays as `motion` turns them. Its size is
// step' normal step, the chi-square by which it moves the fit; false if it is not finite.
bool GaussNewtonStep(std::span<const Correspondence> correspondences, std::span<const int> indices,
                     const Pose3& motion, Eigen::Matrix<double, 6, 1>* step, double* step_chi2) {
  // The Jacobian is [-[m]x, I] for the moved point m, so the normal matrix has the blocks
  // [[-[m]x W [m]x, [m]x W], [.., W]] for the information W, summed here block by block.
  Eigen::Matrix3d turn_turn = Eigen::Matrix3d::Zero(), turn_shift = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d shift_shift = Eigen::Matrix3d::Zero();
  Vec3 turn_gradient = Vec3::Zero(), shift_gradient = Vec3::Zero();
  for (int i : indices) {
    const Correspondence& c = correspondences[i];
    const Vec3 moved = motion * c.from;
    const Eigen::Matrix3d information = CorrespondenceInformation(c, motion.linear());
    const Eigen::Matrix3d hat = Hat(moved), hat_information = hat * information;
    const Vec3 weighted_error = information * (moved - c.to);
    turn_turn.noalias() -= hat_information * hat;
    turn_shift += hat_information;
    shift_shift += information;
    turn_gradient += moved.cross(weighted_error);
    shift_gradient += weighted_error;
  }
  Eigen::Matrix<double, 6, 6> normal;
  normal << turn_turn, turn_shift, turn_shift.transpose(), shift_shift;
  Eigen::Matrix<double, 6, 1> gradient;
  gradient << turn_gradient, shift_gradient;
  *step = -normal.ldlt().solve(gradient);
  *step_chi2 = step->dot(normal * *step);
  return step->allFinite() && std::isfinite(*step_chi2);
}

// Gauss-Newton steps until one moves the fit by less than `tolerance_chi2` or after
// `max_steps`. The fixed point is self-consistent: the least-squares fit under the
// information at its own rotation. The steps ignore how the information turns with the
// rotation, so a step can raise the summed NormalisedResidual2; such steps are kept, because
// undoing them stops early on the mixed clusters that model selection compares and made the
// segmentation worse (docs/notes/2026-12-segmentation-tuning.md). The fixed point is more than
// twice as close to the true motions as the weighted Kabsch start (docs/segmentation.md).
void RefineAnisotropic(std::span<const Correspondence> correspondences,
                       std::span<const int> indices, int max_steps, double tolerance_chi2,
                       Pose3* to_from_from) {
  for (int it = 0; it < max_steps; ++it) {
    Eigen::Matrix<double, 6, 1> step;
    double step_chi2 = 0;
    if (!GaussNewtonStep(correspondences, indices, *to_from_from, &step, &step_chi2)) return;
    const double angle = step.head<3>().norm();
    const Eigen::Matrix3d turn =
        angle > 0 ? Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    to_from_from->linear() = turn * to_from_from->linear();
    to_from_from->translation() = turn * to_from_from->translation() + step.tail<3>();
    if (step_chi2 < tolerance_chi2) return;
  }
}

}  // namespace

// By the Woodbury identity on the two rank-one terms.
Eigen::Matrix3d CorrespondenceInformation(const Correspondence& c,
                                          const Eigen::Matrix3d& rotation) {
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
  // A start that is not finite: RefineRigidMotion starts from the weighted Kabsch fit.
  Pose3 fit;
  fit.matrix().setConstant(std::numeric_limits<double>::quiet_NaN());
  if (!RefineRigidMotion(correspondences, indices, &fit)) return false;
  *to_from_from = fit;
  return true;
}

bool RefineRigidMotion(std::span<const Correspondence> correspondences,
                       std::span<const int> indices, Pose3* to_from_from, double tolerance_chi2) {
  Pose3 kabsch;  // also the check for degenerate points
  if (indices.size() < 3 || !Kabsch(correspondences, indices, &kabsch)) return false;
  const bool isotropic = Isotropic(correspondences, indices);
  Pose3 refined = isotropic || !to_from_from->matrix().allFinite() ? kabsch : *to_from_from;
  if (!isotropic) {
    RefineAnisotropic(correspondences, indices, kMaxRefineSteps, tolerance_chi2, &refined);
  }
  if (!refined.matrix().allFinite()) return false;
  *to_from_from = refined;
  return true;
}

double RefinementStepChi2(std::span<const Correspondence> correspondences,
                          std::span<const int> indices, const Pose3& to_from_from) {
  Eigen::Matrix<double, 6, 1> step;
  double step_chi2 = 0;
  const bool finite = GaussNewtonStep(correspondences, indices, to_from_from, &step, &step_chi2);
  return finite ? step_chi2 : std::numeric_limits<double>::infinity();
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
