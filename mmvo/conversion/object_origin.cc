#include "mmvo/conversion/object_origin.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

namespace mmvo {

double QuantileInPlace(std::vector<double>& values, double q) {
  const size_t k = std::min(values.size() - 1, size_t(q * double(values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + long(k), values.end());
  return values[k];
}

namespace {

double Quantile(std::vector<double> values, double q) { return QuantileInPlace(values, q); }

struct Span {
  double lo = 0, hi = 0;
  double Extent() const { return hi - lo; }
  double Centre() const { return 0.5 * (lo + hi); }
};

// Both ends from one copy: the heading search asks for them 90 times per fit.
Span Trimmed(std::vector<double> values, double trim) {
  const double lo = QuantileInPlace(values, trim);
  return {lo, QuantileInPlace(values, 1 - trim)};
}

// The heading (about up) at which the points lie closest to the sides of their footprint box
// (a Gaussian form of the closeness criterion of L-shape fitting, Zhang et al. 2017): a box
// shows its faces, so its points line the box's sides. Returns the angle in [0, 90) deg from e1
// [rad].
double BestHeading(const std::vector<Vec2>& footprint, const OriginOptions& options) {
  double best_score = -1, best = 0;
  std::vector<double> along(footprint.size()), across(footprint.size());
  for (double deg = 0; deg < 90; deg += options.yaw_step_deg) {
    const double yaw = deg * M_PI / 180, c = std::cos(yaw), s = std::sin(yaw);
    for (size_t i = 0; i < footprint.size(); ++i) {
      along[i] = c * footprint[i].x() + s * footprint[i].y();
      across[i] = -s * footprint[i].x() + c * footprint[i].y();
    }
    const Span a = Trimmed(along, options.trim_share), b = Trimmed(across, options.trim_share);
    double score = 0;
    for (size_t i = 0; i < footprint.size(); ++i) {
      const double to_side =
          std::min(std::min(std::abs(along[i] - a.lo), std::abs(a.hi - along[i])),
                   std::min(std::abs(across[i] - b.lo), std::abs(b.hi - across[i])));
      const double z = to_side / options.side_tolerance_m;
      score += std::exp(-0.5 * z * z);
    }
    if (score > best_score) best_score = score, best = yaw;
  }
  return best;
}

// Along one horizontal axis: the centre, and the extent, where it was seen; where it was not
// (one face seen from the front), the face is the near side of a box `assumed_extent` deep.
double AxisCentre(const std::vector<double>& values, double viewpoint, double assumed_extent,
                  bool side_seen, const OriginOptions& options, double* extent, bool* seen) {
  const Span span = Trimmed(values, options.trim_share);
  *seen = side_seen && span.Extent() >= options.min_seen_extent_m;
  if (*seen || assumed_extent <= span.Extent()) {
    *extent = span.Extent();
    return span.Centre();
  }
  *extent = assumed_extent;
  const double face = Quantile(values, 0.5);
  return face + (face >= viewpoint ? 0.5 : -0.5) * assumed_extent;
}

// Whether a face spanning one axis was in view: a face at the end of `span` along the other
// axis faces the cameras that stood beyond it, so count the viewpoints outside `span`.
bool SideInView(const Span& span, const std::vector<double>& viewpoints, int min_views) {
  int views = 0;
  for (double v : viewpoints) views += v < span.lo || v > span.hi;
  return views >= min_views;
}

// Without a floor, the reference camera's up (optical y points down).
Vec3 UpOf(const std::optional<GroundPlane>& floor) {
  return floor ? Vec3(floor->up.normalized()) : Vec3(0, -1, 0);
}

}  // namespace

std::vector<Vec3> CorePoints(const std::vector<Vec3>& points_ref, const Vec3& up,
                             const OriginOptions& options) {
  if (points_ref.empty()) return {};
  std::vector<double> coordinate[3];
  for (const Vec3& p : points_ref) {
    for (int k = 0; k < 3; ++k) coordinate[k].push_back(p[k]);
  }
  const Vec3 median(Quantile(coordinate[0], 0.5), Quantile(coordinate[1], 0.5),
                    Quantile(coordinate[2], 0.5));
  std::vector<double> distance;
  for (const Vec3& p : points_ref) {
    const Vec3 d = p - median;
    distance.push_back((d - up.dot(d) * up).norm());
  }
  const double radius =
      std::max(options.core_factor * Quantile(distance, 0.5), options.core_min_radius_m);
  std::vector<Vec3> core;
  for (size_t i = 0; i < points_ref.size(); ++i) {
    if (distance[i] <= radius) core.push_back(points_ref[i]);
  }
  return core;
}

const std::string& OriginMethodName(OriginMethod method) {
  static const std::string box = "box_centre", centroid = "surface_centroid";
  return method == OriginMethod::kBoxCentre ? box : centroid;
}

OriginMethod ParseOriginMethod(const std::string& name) {
  if (name == "box_centre") return OriginMethod::kBoxCentre;
  if (name == "surface_centroid") return OriginMethod::kSurfaceCentroid;
  throw std::invalid_argument("unknown origin method '" + name +
                              "': expected box_centre or surface_centroid");
}

std::string OriginOptions::Check() const {
  if (!(voxel_m > 0)) return "voxel_m must be > 0";
  if (!(trim_share >= 0 && trim_share < 0.5)) return "trim_share must be in [0, 0.5)";
  if (!(min_seen_extent_m >= 0)) return "min_seen_extent_m must be >= 0";
  if (!(yaw_step_deg > 0 && yaw_step_deg <= 45)) return "yaw_step_deg must be in (0, 45]";
  if (!(floor_clearance_m >= 0)) return "floor_clearance_m must be >= 0";
  if (!(core_factor >= 1)) return "core_factor must be >= 1";
  if (min_side_views < 0) return "min_side_views must be >= 0";
  if (!(core_min_radius_m >= 0)) return "core_min_radius_m must be >= 0";
  if (!(side_tolerance_m > 0)) return "side_tolerance_m must be > 0";
  return "";
}

ObjectShape SurfaceCentroid(const std::vector<Vec3>& points_ref,
                            const std::optional<GroundPlane>& floor, const OriginOptions& options) {
  if (points_ref.empty()) throw std::invalid_argument("SurfaceCentroid: no points");
  const std::vector<Vec3> core = CorePoints(points_ref, UpOf(floor), options);
  std::set<std::tuple<long, long, long>> occupied;
  for (const Vec3& p : core) {
    const Vec3 cell = (p / options.voxel_m).array().floor();
    occupied.emplace(long(cell.x()), long(cell.y()), long(cell.z()));
  }
  Vec3 sum = Vec3::Zero();
  for (const auto& [x, y, z] : occupied) sum += Vec3(double(x), double(y), double(z));
  ObjectShape shape;
  shape.ref_from_object.translation() =
      (sum / double(occupied.size()) + Vec3::Constant(0.5)) * options.voxel_m;
  shape.points = int(core.size());
  return shape;
}

ObjectShape BoxCentre(const std::vector<Vec3>& points_ref, const std::vector<Vec3>& viewpoints_ref,
                      const std::optional<GroundPlane>& floor, const OriginOptions& options) {
  if (points_ref.empty()) throw std::invalid_argument("BoxCentre: no points");
  const Vec3 up = UpOf(floor);
  const std::vector<Vec3> core = CorePoints(points_ref, up, options);
  std::vector<Vec3> body;
  for (const Vec3& p : core) {
    if (!floor || floor->Height(p) >= options.floor_clearance_m) body.push_back(p);
  }
  if (body.empty()) body = core;
  const Vec3 e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  std::vector<Vec2> footprint;
  std::vector<double> heights;  // along up, from the reference frame's origin
  for (const Vec3& p : body) {
    footprint.emplace_back(e1.dot(p), e2.dot(p));
    heights.push_back(up.dot(p));
  }
  const double yaw = BestHeading(footprint, options);
  const Vec3 x_axis = std::cos(yaw) * e1 + std::sin(yaw) * e2, y_axis = up.cross(x_axis);
  std::vector<double> along, across;
  for (const Vec3& p : body) along.push_back(x_axis.dot(p)), across.push_back(y_axis.dot(p));
  // The cameras the points were seen from (the reference camera, when no other is given).
  const std::vector<Vec3> cameras =
      viewpoints_ref.empty() ? std::vector<Vec3>{Vec3::Zero()} : viewpoints_ref;
  Vec3 viewpoint = Vec3::Zero();
  std::vector<double> cameras_along, cameras_across;
  for (const Vec3& v : cameras) {
    viewpoint += v / double(cameras.size());
    cameras_along.push_back(x_axis.dot(v)), cameras_across.push_back(y_axis.dot(v));
  }
  const Span along_span = Trimmed(along, options.trim_share);
  const Span across_span = Trimmed(across, options.trim_share);
  ObjectShape shape;
  shape.points = int(body.size());
  // The extent along x shows on the faces at the ends of y, seen from beyond them; and so on.
  const double cx = AxisCentre(along, x_axis.dot(viewpoint), across_span.Extent(),
                               SideInView(across_span, cameras_across, options.min_side_views),
                               options, &shape.extent_m.x(), &shape.seen_x);
  const double cy = AxisCentre(across, y_axis.dot(viewpoint), along_span.Extent(),
                               SideInView(along_span, cameras_along, options.min_side_views),
                               options, &shape.extent_m.y(), &shape.seen_y);
  double cz = 0;
  if (floor) {
    // Standing on the floor: from height 0 (up.p = -offset) to the top of the points.
    const double top = Quantile(heights, 1 - options.trim_share) + floor->offset;
    shape.extent_m.z() = top;
    cz = 0.5 * top - floor->offset;
  } else {
    const Span span = Trimmed(heights, options.trim_share);
    shape.extent_m.z() = span.Extent();
    cz = span.Centre();
  }
  Mat3 axes;
  axes << x_axis, y_axis, up;
  shape.ref_from_object = MakePose(axes, cx * x_axis + cy * y_axis + cz * up);
  return shape;
}

ObjectShape EstimateOrigin(OriginMethod method, const std::vector<Vec3>& points_ref,
                           const std::vector<Vec3>& viewpoints_ref,
                           const std::optional<GroundPlane>& floor, const OriginOptions& options) {
  return method == OriginMethod::kBoxCentre ? BoxCentre(points_ref, viewpoints_ref, floor, options)
                                            : SurfaceCentroid(points_ref, floor, options);
}

}  // namespace mmvo
