#include "mmvo/geometry/camera.h"

namespace mmvo {

Vec2 PinholeCamera::Project(const Vec3& p) const {
  return Vec2(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
}

Vec3 PinholeCamera::Unproject(const Vec2& pixel, double z) const { return Ray(pixel) * z; }

Vec3 PinholeCamera::Ray(const Vec2& pixel) const {
  return Vec3((pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0);
}

bool PinholeCamera::Contains(const Vec2& pixel) const {
  return pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < width && pixel.y() < height;
}

std::string PinholeCamera::Check() const {
  if (width <= 0 || height <= 0) return "image size must be positive";
  if (!(fx > 0) || !(fy > 0)) return "focal lengths must be positive";
  if (cx < 0 || cx > width || cy < 0 || cy > height) return "principal point outside the image";
  return "";
}

Pose3 StereoRig::LeftFromRight() const {
  Pose3 pose = Pose3::Identity();
  pose.translation() = Vec3(baseline_m, 0, 0);
  return pose;
}

double StereoRig::Disparity(double z) const { return left.fx * baseline_m / z; }

}  // namespace mmvo
