#include "mmvo/conversion/face_heading.h"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <optional>

#include "mmvo/geometry/ground_plane.h"

namespace mmvo {
double WrapQuarter(double angle) {
  const double quarter = M_PI / 2;
  return angle - quarter * std::floor((angle + quarter / 2) / quarter);
}

std::optional<FaceHeading> MeasureFaceHeading(const std::vector<Vec3>& points_world,
                                              double sigma_z_m, const Vec3& up,
                                              const OriginOptions& options, int min_points,
                                              double min_fit) {
  if (int(points_world.size()) < min_points || points_world.empty()) return std::nullopt;
  const auto [e1, e2] = FloorBasis(up);
  std::vector<Vec2> footprint;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : points_world) {
    footprint.emplace_back(e1.dot(p), e2.dot(p));
    centroid += p / double(points_world.size());
  }
  const HeadingFit fit = BoxHeading(footprint, options);
  if (fit.fit < min_fit) return std::nullopt;
  FaceHeading faces;
  faces.direction_world = std::cos(fit.heading_rad) * e1 + std::sin(fit.heading_rad) * e2;
  faces.centroid_world = centroid;
  faces.fit = fit.fit;
  faces.points = int(points_world.size());
  const Vec2 centre(e1.dot(centroid), e2.dot(centroid));
  double spread = 0;
  for (const Vec2& f : footprint) spread += (f - centre).squaredNorm() / double(footprint.size());
  faces.sigma_rad = sigma_z_m / std::sqrt(double(faces.points) * std::max(spread, 1e-6));
  return faces;
}

double NearestQuarter(double angle, double reference) {
  return reference + WrapQuarter(angle - reference);
}

double QuarterContinuation::Continue(double angle) {
  if (!recent_.empty()) {
    std::vector<double> sorted = recent_;
    const auto middle = sorted.begin() + std::ptrdiff_t(sorted.size() / 2);
    std::nth_element(sorted.begin(), middle, sorted.end());
    angle = NearestQuarter(angle, *middle);
  }
  recent_.push_back(angle);
  if (recent_.size() > kWindow) recent_.erase(recent_.begin());
  return angle;
}

double HeadingOffset(const Mat3& world_R_object, const FaceHeading& faces, const Vec3& up) {
  const Vec3 x = world_R_object.col(0);
  const Vec3 x_floor = x - up.dot(x) * up;
  const double angle =
      std::atan2(up.dot(x_floor.cross(faces.direction_world)), x_floor.dot(faces.direction_world));
  return WrapQuarter(angle);
}

namespace {

// The forward Kalman filter (online): the filtered offset per sample from the first offset on.
std::vector<std::optional<double>> FilterOffsets(const std::vector<OffsetSample>& samples,
                                                 const OffsetModel& model) {
  std::vector<std::optional<double>> filtered(samples.size());
  bool any = false;
  double x = 0, p = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (any) {
      const double dt = std::max(0.0, samples[i].time_s - samples[i - 1].time_s);
      p += model.drift_rad_per_sqrt_s * model.drift_rad_per_sqrt_s * dt;
      if (samples[i].jumped) p += model.jump_rad * model.jump_rad;
    }
    const OffsetSample& sample = samples[i];
    if (sample.offset_rad) {
      double r = sample.sigma_rad * sample.sigma_rad;
      if (!any) {
        x = *sample.offset_rad, p = r, any = true;
      } else {
        const double innovation = *sample.offset_rad - x;
        const double spread = std::sqrt(p + r);
        // Huber: beyond huber_sigmas, the measurement's variance grows so that its pull on the
        // mean stays that of one at the bound.
        if (std::abs(innovation) > model.huber_sigmas * spread) {
          r = (p + r) * std::abs(innovation) / (model.huber_sigmas * spread) - p;
        }
        const double gain = p / (p + r);
        x += gain * innovation;
        p *= 1 - gain;
      }
    }
    if (any) filtered[i] = x;
  }
  return filtered;
}

// Adds weight * (row . offsets - target)^2 to the normal equations (row: index -> coefficient).
void AddResidual(const std::vector<std::pair<size_t, double>>& row, double target, double weight,
                 std::vector<Eigen::Triplet<double>>* normal, Eigen::VectorXd* rhs) {
  for (const auto& [i, a] : row) {
    (*rhs)(long(i)) += weight * a * target;
    for (const auto& [j, b] : row) normal->emplace_back(long(i), long(j), weight * a * b);
  }
}

// The variance of the random walk's step into sample i (i >= 1) of the batch solution.
double StepVariance(const std::vector<OffsetSample>& samples, const OffsetModel& model, size_t i) {
  const double h = std::max(samples[i].time_s - samples[i - 1].time_s, 1e-6);
  return model.drift_rad_per_sqrt_s * model.drift_rad_per_sqrt_s * h +
         (samples[i].jumped ? model.jump_rad * model.jump_rad : 0);
}

// The change of the body's turn rate (odometry's turn plus offset) about sample i (0 < i < n - 1):
// (yaw[i+1] - yaw[i]) / h2 - (yaw[i] - yaw[i-1]) / h1, expected within accel (h1 + h2) / 2. As a
// residual of the offsets: row . offsets - target.
struct RateChange {
  std::vector<std::pair<size_t, double>> row;
  double target = 0;
  double sigma = 0;
  double Residual(const Eigen::VectorXd& offsets) const {
    double sum = -target;
    for (const auto& [k, a] : row) sum += a * offsets(long(k));
    return sum;
  }
};

RateChange RateChangeAt(const std::vector<OffsetSample>& samples, const OffsetModel& model,
                        size_t i) {
  const double h1 = std::max(samples[i].time_s - samples[i - 1].time_s, 1e-6);
  const double h2 = std::max(samples[i + 1].time_s - samples[i].time_s, 1e-6);
  const double odometry_change =
      (samples[i + 1].odometry_yaw_rad - samples[i].odometry_yaw_rad) / h2 -
      (samples[i].odometry_yaw_rad - samples[i - 1].odometry_yaw_rad) / h1;
  return {{{i + 1, 1 / h2}, {i, -1 / h2 - 1 / h1}, {i - 1, 1 / h1}},
          -odometry_change,
          model.turn_accel_rad_s2 * (h1 + h2) / 2};
}

// The batch solution's turn-rate terms, per sample (none at the ends or without the term).
std::vector<std::optional<RateChange>> RateChanges(const std::vector<OffsetSample>& samples,
                                                   const OffsetModel& model) {
  std::vector<std::optional<RateChange>> rates(samples.size());
  if (!(model.turn_accel_rad_s2 > 0)) return rates;
  for (size_t i = 1; i + 1 < samples.size(); ++i) rates[i] = RateChangeAt(samples, model, i);
  return rates;
}

// Huber's weight of a residual `r` against `bound` (0: none, weight 1).
double HuberWeight(double r, double bound) {
  return bound > 0 && std::abs(r) > bound ? bound / std::abs(r) : 1;
}

// The per-term weights of the batch solution's iterated reweighting.
struct OffsetWeights {
  std::vector<double> face, step, rate;
  explicit OffsetWeights(size_t n) : face(n, 1), step(n, 1), rate(n, 1) {}
};

// The normal equations of the batch solution: the faces' residuals, the random walk's steps and
// the changes of the body's turn rate, each with its robust weight.
void BuildOffsetSystem(const std::vector<OffsetSample>& samples, const OffsetModel& model,
                       const std::vector<std::optional<RateChange>>& rates,
                       const OffsetWeights& weights, Eigen::SparseMatrix<double>* system,
                       Eigen::VectorXd* rhs) {
  const size_t n = samples.size();
  std::vector<Eigen::Triplet<double>> normal;
  *rhs = Eigen::VectorXd::Zero(long(n));
  for (size_t i = 0; i < n; ++i) {
    const OffsetSample& s = samples[i];
    if (s.offset_rad) {
      AddResidual({{i, 1}}, *s.offset_rad, weights.face[i] / (s.sigma_rad * s.sigma_rad), &normal,
                  rhs);
    }
    if (i == 0) continue;
    AddResidual({{i, 1}, {i - 1, -1}}, 0, weights.step[i] / StepVariance(samples, model, i),
                &normal, rhs);
    if (!rates[i]) continue;
    const RateChange& rate = *rates[i];
    AddResidual(rate.row, rate.target, weights.rate[i] / (rate.sigma * rate.sigma), &normal, rhs);
  }
  *system = Eigen::SparseMatrix<double>(long(n), long(n));
  system->setFromTriplets(normal.begin(), normal.end());
}

// The faces' weight of a residual `r` of sigma `sigma`: Cauchy where cauchy_sigmas > 0, else
// Huber.
double FaceWeight(double r, double sigma, const OffsetModel& model) {
  if (model.cauchy_sigmas > 0) {
    const double z = r / (model.cauchy_sigmas * sigma);
    return 1 / (1 + z * z);
  }
  return HuberWeight(r, model.huber_sigmas * sigma);
}

// The robust weights of every term at the solution `offsets`.
void Reweight(const std::vector<OffsetSample>& samples, const OffsetModel& model,
              const std::vector<std::optional<RateChange>>& rates, const Eigen::VectorXd& offsets,
              OffsetWeights* weights) {
  for (size_t i = 0; i < samples.size(); ++i) {
    const OffsetSample& s = samples[i];
    if (s.offset_rad)
      weights->face[i] = FaceWeight(offsets(long(i)) - *s.offset_rad, s.sigma_rad, model);
    if (i > 0 && model.step_huber_sigmas > 0) {
      weights->step[i] =
          HuberWeight(offsets(long(i)) - offsets(long(i - 1)),
                      model.step_huber_sigmas * std::sqrt(StepVariance(samples, model, i)));
    }
    if (rates[i] && model.turn_accel_huber_sigmas > 0) {
      weights->rate[i] =
          HuberWeight(rates[i]->Residual(offsets), model.turn_accel_huber_sigmas * rates[i]->sigma);
    }
  }
}

// The batch solution (offline): least squares over BuildOffsetSystem's terms, the robust weights
// by five rounds of reweighting.
std::vector<std::optional<double>> SolveOffsets(const std::vector<OffsetSample>& samples,
                                                const OffsetModel& model) {
  OffsetWeights weights(samples.size());
  const std::vector<std::optional<RateChange>> rates = RateChanges(samples, model);
  Eigen::VectorXd offsets;
  for (int iteration = 0; iteration < 5; ++iteration) {
    Eigen::SparseMatrix<double> system;
    Eigen::VectorXd rhs;
    BuildOffsetSystem(samples, model, rates, weights, &system, &rhs);
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
    if (solver.info() != Eigen::Success) return FilterOffsets(samples, model);
    offsets = solver.solve(rhs);
    Reweight(samples, model, rates, offsets, &weights);
  }
  std::vector<std::optional<double>> solved(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) solved[i] = offsets(long(i));
  return solved;
}

}  // namespace

std::vector<std::optional<double>> SmoothOffsets(const std::vector<OffsetSample>& samples,
                                                 const OffsetModel& model, bool online) {
  const bool any = std::any_of(samples.begin(), samples.end(),
                               [](const OffsetSample& s) { return s.offset_rad.has_value(); });
  if (!any) return std::vector<std::optional<double>>(samples.size());
  return online ? FilterOffsets(samples, model) : SolveOffsets(samples, model);
}

Pose3 TurnAbout(const Pose3& pose, const Vec3& up, double angle_rad, const Vec3& pivot) {
  const Mat3 turn = AxisAngle(up, angle_rad);
  Pose3 turned = pose;
  turned.linear() = turn * pose.linear();
  turned.translation() = pivot + turn * (pose.translation() - pivot);
  return turned;
}

}  // namespace mmvo
