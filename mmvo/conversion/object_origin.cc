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

// The closeness score of the footprint to the sides of its box at heading `yaw` [rad].
double SideScore(const std::vector<Vec2>& footprint, double yaw, const OriginOptions& options,
                 std::vector<double>* along, std::vector<double>* across) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (size_t i = 0; i < footprint.size(); ++i) {
    (*along)[i] = c * footprint[i].x() + s * footprint[i].y();
    (*across)[i] = -s * footprint[i].x() + c * footprint[i].y();
  }
  const Span a = Trimmed(*along, options.trim_share), b = Trimmed(*across, options.trim_share);
  double score = 0;
  for (size_t i = 0; i < footprint.size(); ++i) {
    const double to_side =
        std::min(std::min(std::abs((*along)[i] - a.lo), std::abs(a.hi - (*along)[i])),
                 std::min(std::abs((*across)[i] - b.lo), std::abs(b.hi - (*across)[i])));
    const double z = to_side / options.side_tolerance_m;
    score += std::exp(-0.5 * z * z);
  }
  return score;
}

// The heading search of BoxHeading (declared in the header): the best step, then the vertex of
// the parabola through it and its neighbours (the score is smooth in the heading), so the
// heading is finer than the step.
HeadingFit SearchHeading(const std::vector<Vec2>& footprint, const OriginOptions& options) {
  std::vector<double> along(footprint.size()), across(footprint.size()), scores;
  const double step = options.yaw_step_deg * M_PI / 180;
  for (double deg = 0; deg < 90; deg += options.yaw_step_deg) {
    scores.push_back(SideScore(footprint, deg * M_PI / 180, options, &along, &across));
  }
  const size_t n = scores.size();
  const size_t best = size_t(std::max_element(scores.begin(), scores.end()) - scores.begin());
  // A quarter turn is the score's period: the neighbours wrap around.
  const double before =
      best > 0 ? scores[best - 1] : SideScore(footprint, -step, options, &along, &across);
  const double after = best + 1 < n
                           ? scores[best + 1]
                           : SideScore(footprint, double(n) * step, options, &along, &across);
  const double curvature = before - 2 * scores[best] + after;
  const double shift =
      curvature < 0 ? std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5) : 0;
  double heading = (double(best) + shift) * step;
  heading -= M_PI / 2 * std::floor(heading / (M_PI / 2));
  return {heading, scores[best] / double(footprint.size())};
}

// The densest window of width `band` over sorted `values`: [first, last] indices.
std::pair<size_t, size_t> DensestWindow(const std::vector<double>& sorted, double band) {
  std::pair<size_t, size_t> best{0, 0};
  for (size_t first = 0, last = 0; last < sorted.size(); ++last) {
    while (sorted[last] - sorted[first] > band) ++first;
    if (last - first > best.second - best.first) best = {first, last};
  }
  return best;
}

double MedianOf(const std::vector<double>& sorted, size_t first, size_t last) {
  return 0.5 * (sorted[first + (last - first) / 2] + sorted[last - (last - first) / 2]);
}

// The points beyond a face's pile (which ends at `edge`), in order outward from it, up to the
// first gap wider than `gap` beyond which lie at most `stray_share` of them (strays; a sparse
// body's surface also has gaps, with most of its points beyond them).
std::vector<double> ContiguousFrom(double edge, std::vector<double> beyond, double gap,
                                   double stray_share) {
  std::sort(beyond.begin(), beyond.end(),
            [edge](double a, double b) { return std::abs(a - edge) < std::abs(b - edge); });
  double reached = edge;
  for (size_t kept = 0; kept < beyond.size(); reached = beyond[kept++]) {
    const bool strays_beyond = double(beyond.size() - kept) <= stray_share * double(beyond.size());
    if (std::abs(beyond[kept] - reached) > gap && strays_beyond) {
      beyond.resize(kept);
      break;
    }
  }
  return beyond;
}

// The ends of the body along one axis. Where a face was seen from the front, its points pile up
// about it by their depth noise, and the trimmed ends of all points would lie a noise's width
// outside it: the face is the pile's median instead. The body then spans from the face to
// the far end of the points on the other side of it (the side faces seen, up to their first
// gap), which is the pile's median again where the far face was seen from the front too.
Span FaceAwareSpan(const std::vector<double>& values, const OriginOptions& options) {
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const auto [first, last] = DensestWindow(sorted, options.face_band_m);
  if (double(last - first + 1) < options.face_share * double(sorted.size())) {
    // No face seen from the front: the points contiguous with the median's, less the trim.
    const size_t middle = sorted.size() / 2;
    std::vector<double> body =
        ContiguousFrom(sorted[middle], {sorted.begin(), sorted.begin() + long(middle)},
                       options.surface_gap_m, options.stray_share);
    const std::vector<double> above =
        ContiguousFrom(sorted[middle], {sorted.begin() + long(middle), sorted.end()},
                       options.surface_gap_m, options.stray_share);
    body.insert(body.end(), above.begin(), above.end());
    return Trimmed(body, options.trim_share);
  }
  const double face = MedianOf(sorted, first, last);
  const std::vector<double> below =
      ContiguousFrom(sorted[first], {sorted.begin(), sorted.begin() + long(first)},
                     options.surface_gap_m, options.stray_share);
  const std::vector<double> above =
      ContiguousFrom(sorted[last], {sorted.begin() + long(last) + 1, sorted.end()},
                     options.surface_gap_m, options.stray_share);
  // The body lies on the side with more points; the other holds the face's noise (and strays,
  // which can reach as far as the body does).
  const bool body_above = above.size() >= below.size();
  std::vector<double> side = body_above ? above : below;
  if (side.empty()) return {face, face};
  std::sort(side.begin(), side.end());
  const auto [far_first, far_last] = DensestWindow(side, options.face_band_m);
  const Span trimmed = Trimmed(side, options.trim_share);
  double far = body_above ? trimmed.hi : trimmed.lo;
  // A second pile is the far face when it lies in the outer half of the span beyond the near
  // one (the side faces spread evenly between the two).
  const double far_median = MedianOf(side, far_first, far_last);
  const bool far_face =
      double(far_last - far_first + 1) >= options.face_share * double(side.size()) &&
      (body_above ? far_median >= trimmed.Centre() : far_median <= trimmed.Centre());
  if (far_face) far = far_median;
  return body_above ? Span{face, far} : Span{far, face};
}

// The top of a body standing on the floor (heights along up). Its points rise from the floor,
// so a pile along up is its top face, seen from above, only where no more than its noise
// (`stray_share` of the points) lies above it; else it is a densely textured band, and the
// top is the end of the points above it.
double TopOfBody(const std::vector<double>& heights, const OriginOptions& options) {
  std::vector<double> sorted = heights;
  std::sort(sorted.begin(), sorted.end());
  const auto [first, last] = DensestWindow(sorted, options.face_band_m);
  if (double(last - first + 1) < options.face_share * double(sorted.size())) {
    return FaceAwareSpan(heights, options).hi;
  }
  const std::vector<double> above =
      ContiguousFrom(sorted[last], {sorted.begin() + long(last) + 1, sorted.end()},
                     options.surface_gap_m, options.stray_share);
  if (double(above.size()) <= options.stray_share * double(sorted.size())) {
    return MedianOf(sorted, first, last);
  }
  return Trimmed(above, options.trim_share).hi;
}

// Along one horizontal axis (its FaceAwareSpan `span`): the centre, and the extent, where it was
// seen; where it was not (one face seen from the front), the face is the near side of a box
// `assumed_extent` deep.
double AxisCentre(const std::vector<double>& values, const Span& span, double viewpoint,
                  double assumed_extent, bool side_seen, const OriginOptions& options,
                  double* extent, bool* seen) {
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

HeadingFit BoxHeading(const std::vector<Vec2>& footprint, const OriginOptions& options) {
  if (footprint.empty()) throw std::invalid_argument("BoxHeading: no points");
  return SearchHeading(footprint, options);
}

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
  if (!(face_band_m > 0)) return "face_band_m must be > 0";
  if (!(face_share > 0 && face_share <= 1)) return "face_share must be in (0, 1]";
  if (!(surface_gap_m > 0)) return "surface_gap_m must be > 0";
  if (!(stray_share >= 0 && stray_share <= 1)) return "stray_share must be in [0, 1]";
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
  const auto [e1, e2] = FloorBasis(up);
  std::vector<Vec2> footprint;
  std::vector<double> heights;  // along up, from the reference frame's origin
  for (const Vec3& p : body) {
    footprint.emplace_back(e1.dot(p), e2.dot(p));
    heights.push_back(up.dot(p));
  }
  const double yaw = BoxHeading(footprint, options).heading_rad;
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
  const Span along_span = FaceAwareSpan(along, options);
  const Span across_span = FaceAwareSpan(across, options);
  ObjectShape shape;
  shape.points = int(body.size());
  // The extent along x shows on the faces at the ends of y, seen from beyond them; and so on.
  const double cx = AxisCentre(along, along_span, x_axis.dot(viewpoint), across_span.Extent(),
                               SideInView(across_span, cameras_across, options.min_side_views),
                               options, &shape.extent_m.x(), &shape.seen_x);
  const double cy = AxisCentre(across, across_span, y_axis.dot(viewpoint), along_span.Extent(),
                               SideInView(along_span, cameras_along, options.min_side_views),
                               options, &shape.extent_m.y(), &shape.seen_y);
  double cz = 0;
  if (floor) {
    // Standing on the floor: from height 0 (up.p = -offset) to the top of the points.
    const double top = TopOfBody(heights, options) + floor->offset;
    shape.extent_m.z() = top;
    cz = 0.5 * top - floor->offset;
  } else {
    const Span height_span = FaceAwareSpan(heights, options);
    shape.extent_m.z() = height_span.Extent();
    cz = height_span.Centre();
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
