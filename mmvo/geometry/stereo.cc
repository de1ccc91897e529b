#include "mmvo/geometry/stereo.h"

#include <stdexcept>

namespace mmvo {

StereoPoint Triangulate(const StereoRig& rig, const Vec2& left_pixel, double disparity_px,
                        double sigma_disparity_px) {
  if (!(disparity_px > 0)) throw std::invalid_argument("Triangulate: disparity must be > 0");
  const double fb = rig.left.fx * rig.baseline_m;
  const double z = fb / disparity_px;
  return {rig.left.Unproject(left_pixel, z), z * z / fb * sigma_disparity_px};
}

}  // namespace mmvo
