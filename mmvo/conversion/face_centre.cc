#include "mmvo/conversion/face_centre.h"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mmvo {
namespace {

// A face of the box on the floor: outward normal, distance from the centre, half its width.
struct Face {
  Vec2 normal;
  double half = 0, half_width = 0;
};

// The faces whose outward side holds the camera (at most two of the four).
std::vector<Face> FacesSeen(const Vec2& centre, const Vec2& camera, const Vec2& x_axis,
                            const Vec2& half_extent) {
  const Vec2 y_axis(-x_axis.y(), x_axis.x());
  const double hx = half_extent.x(), hy = half_extent.y();
  std::vector<Face> seen;
  for (const Face& f :
       {Face{x_axis, hx, hy}, Face{-x_axis, hx, hy}, Face{y_axis, hy, hx}, Face{-y_axis, hy, hx}}) {
    if (f.normal.dot(camera - centre) > f.half) seen.push_back(f);
  }
  return seen;
}

// The face a point's ray meets: a stereo point is sure across its ray and unsure along it, so
// where the ray from the camera through it enters the box (centred at `centre`) tells its face,
// not its depth. A ray that misses the box goes with the face it misses by least.
const Face& FaceOnRay(const std::vector<Face>& seen, const Vec2& centre, const Vec2& camera,
                      const Vec2& ray) {
  const Face* best = &seen[0];
  double best_miss = std::numeric_limits<double>::infinity();
  for (const Face& f : seen) {
    const double towards = f.normal.dot(ray);
    if (!(towards < -1e-9)) continue;  // the ray does not run into this face
    const double s = (f.half + f.normal.dot(centre - camera)) / towards;
    const Vec2 tangent(-f.normal.y(), f.normal.x());
    const double across = std::abs(tangent.dot(camera + s * ray - centre));
    const double miss = std::max(0.0, across - f.half_width);
    if (miss < best_miss) {
      best_miss = miss;
      best = &f;
    }
  }
  return *best;
}

// How far `at` lies outside the box (centre, x axis, half extents) on the floor [m].
double OutsideBox(const Vec2& at, const Vec2& centre, const Vec2& x_axis, const Vec2& half) {
  const Vec2 d = at - centre;
  const Vec2 local(x_axis.dot(d), x_axis.x() * d.y() - x_axis.y() * d.x());
  return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
}

// Whether a point may lie on the box: somewhere along its ray within its depth's two sigmas
// plus the gate it comes within the gate of the box (sampled along the stretch).
bool OnPredictedBox(const Vec2& at, const Vec2& ray, double sigma_z, const Vec2& centre,
                    const Vec2& x_axis, const Vec2& half, double gate) {
  const double stretch = 2 * sigma_z + gate;
  constexpr int kSteps = 16;
  for (int k = 0; k <= kSteps; ++k) {
    const double slide = -stretch + 2 * stretch * k / kSteps;
    if (OutsideBox(at + slide * ray, centre, x_axis, half) <= gate) return true;
  }
  return false;
}

}  // namespace

std::optional<CentreMeasurement> MeasureBoxCentre(const std::vector<RayPoint>& points,
                                                  const Vec3& camera_world, const Vec3& up,
                                                  const Vec3& x_world, const Vec2& half_extent,
                                                  const Vec3& predicted,
                                                  const CentreMeasureOptions& options) {
  if (int(points.size()) < options.min_points || points.empty()) return std::nullopt;
  // (The basis as a pair, not bindings: a lambda may not capture bindings before clang 16.)
  const std::pair<Vec3, Vec3> basis = FloorBasis(up);
  const auto floor = [&](const Vec3& p) { return Vec2(basis.first.dot(p), basis.second.dot(p)); };
  const Vec2 camera = floor(camera_world), x_axis = floor(x_world).normalized();
  if (!x_axis.allFinite()) return std::nullopt;
  Vec2 centre = floor(predicted);
  std::vector<Vec2> at;         // the points on the floor
  std::vector<Vec2> ray;        // their rays on the floor (unit, or zero straight down)
  std::vector<double> sigma_z;  // their depth sigmas
  for (const RayPoint& p : points) {
    const Vec2 r = floor(p.point_world - camera_world);
    const Vec2 unit = r.norm() > 1e-9 ? Vec2(r.normalized()) : Vec2::Zero();
    const Vec2 on_floor = floor(p.point_world);
    if (!OnPredictedBox(on_floor, unit, p.sigma_z_m, centre, x_axis, half_extent, options.gate_m)) {
      continue;
    }
    at.push_back(on_floor);
    ray.push_back(unit);
    sigma_z.push_back(p.sigma_z_m);
  }
  if (int(at.size()) < options.min_points) return std::nullopt;
  std::vector<double> weight(at.size(), 1);
  CentreMeasurement m;
  for (int iteration = 0; iteration < 5; ++iteration) {
    const std::vector<Face> seen = FacesSeen(centre, camera, x_axis, half_extent);
    if (seen.empty()) return std::nullopt;
    Mat2 normal_matrix = Mat2::Zero();
    Vec2 rhs = Vec2::Zero();
    std::vector<double> sigma(at.size());
    std::vector<const Face*> face_of(at.size());
    for (size_t i = 0; i < at.size(); ++i) {
      const Face* best = &FaceOnRay(seen, centre, camera, ray[i]);
      face_of[i] = best;
      const double along = best->normal.dot(ray[i]) * sigma_z[i];
      sigma[i] = std::sqrt(along * along + options.surface_sigma_m * options.surface_sigma_m);
      // A point this far before or behind its face (from the centre so far: the prediction at
      // first) is not on it: the body's inliers hold strays, and no point lies inside a box.
      const double off_face = std::abs(best->normal.dot(at[i] - centre) - best->half);
      if (off_face > options.gate_m + 2 * sigma[i]) continue;
      const double w = weight[i] / (sigma[i] * sigma[i]);
      // n . c = n . p - half
      normal_matrix += w * best->normal * best->normal.transpose();
      rhs += w * best->normal * (best->normal.dot(at[i]) - best->half);
    }
    // Directions no face constrains keep the prediction (a weak prior on it).
    const double prior = 1e-6 * std::max(1.0, normal_matrix.trace());
    normal_matrix += prior * Mat2::Identity();
    rhs += prior * centre;
    centre = normal_matrix.ldlt().solve(rhs);
    m.information = normal_matrix - prior * Mat2::Identity();
    for (size_t i = 0; i < at.size(); ++i) {
      const double r = std::abs(face_of[i]->normal.dot(at[i] - centre) - face_of[i]->half);
      const double bound = options.huber_sigmas * sigma[i];
      weight[i] = r > bound ? bound / r : 1;
    }
  }
  if (!centre.allFinite()) return std::nullopt;
  m.centre = centre;
  m.points = int(at.size());
  return m;
}

std::vector<Vec2> SmoothCentreOffsets(const std::vector<CentreSample>& samples,
                                      const CentreModel& model) {
  const size_t n = samples.size();
  std::vector<Vec2> offsets(n, Vec2::Zero());
  if (std::none_of(samples.begin(), samples.end(),
                   [](const CentreSample& s) { return s.measured.has_value(); })) {
    return offsets;
  }
  std::vector<double> weight(n, 1);
  Eigen::VectorXd solved = Eigen::VectorXd::Zero(long(2 * n));
  for (int iteration = 0; iteration < 5; ++iteration) {
    std::vector<Eigen::Triplet<double>> terms;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(long(2 * n));
    const auto add_block = [&](size_t a, size_t b, const Mat2& block) {
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
          terms.emplace_back(long(2 * a) + r, long(2 * b) + c, block(r, c));
        }
      }
    };
    for (size_t i = 0; i < n; ++i) {
      const double sigma = std::max(samples[i].odometry_sigma_m, 1e-3);
      add_block(i, i, Mat2::Identity() / (sigma * sigma));
      if (const auto& m = samples[i].measured) {
        const Vec2 measured_offset = m->centre - samples[i].odometry;
        add_block(i, i, weight[i] * m->information);
        rhs.segment<2>(long(2 * i)) += weight[i] * m->information * measured_offset;
      }
      if (i == 0) continue;
      const double dt = std::max(0.0, samples[i].time_s - samples[i - 1].time_s);
      double variance = model.drift_m_per_sqrt_s * model.drift_m_per_sqrt_s * dt;
      if (samples[i].jumped) variance += model.jump_m * model.jump_m;
      const Mat2 step = Mat2::Identity() / std::max(variance, 1e-10);
      add_block(i, i, step);
      add_block(i - 1, i - 1, step);
      add_block(i, i - 1, -step);
      add_block(i - 1, i, -step);
    }
    Eigen::SparseMatrix<double> system(long(2 * n), long(2 * n));
    system.setFromTriplets(terms.begin(), terms.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
    if (solver.info() != Eigen::Success) return offsets;
    solved = solver.solve(rhs);
    for (size_t i = 0; i < n; ++i) {
      const auto& m = samples[i].measured;
      if (!m) continue;
      const Vec2 residual = solved.segment<2>(long(2 * i)) - (m->centre - samples[i].odometry);
      const double distance = std::sqrt(std::max(0.0, residual.dot(m->information * residual)));
      weight[i] = distance > model.huber_sigmas ? model.huber_sigmas / distance : 1;
    }
  }
  for (size_t i = 0; i < n; ++i) offsets[i] = solved.segment<2>(long(2 * i));
  return offsets;
}

}  // namespace mmvo
