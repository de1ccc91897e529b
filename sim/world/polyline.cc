#include "sim/world/polyline.h"

#include <algorithm>
#include <limits>

namespace sim {

Polyline::Polyline(std::vector<Vec2> points) : points_(std::move(points)) {
  cumulative_.push_back(0.0);
  for (size_t i = 1; i < points_.size(); ++i) {
    cumulative_.push_back(cumulative_.back() + (points_[i] - points_[i - 1]).norm());
  }
}

int Polyline::SegmentAt(double s) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const int i = static_cast<int>(it - cumulative_.begin()) - 1;
  return std::clamp(i, 0, SegmentCount() - 1);
}

Vec2 Polyline::PointAt(double s) const {
  const int i = SegmentAt(s);
  const double local = std::clamp(s - cumulative_[i], 0.0, SegmentLength(i));
  return points_[i] + TangentAt(s) * local;
}

Vec2 Polyline::TangentAt(double s) const {
  const int i = SegmentAt(s);
  return (points_[i + 1] - points_[i]).normalized();
}

double Polyline::Distance(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < SegmentCount(); ++i) {
    const Vec2 a = points_[i];
    const Vec2 ab = points_[i + 1] - a;
    const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + s * ab - p).norm());
  }
  return best;
}

}  // namespace sim
