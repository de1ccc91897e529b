#include "mmvo/odometry/pnp.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {

std::string PnpOptions::Check() const {
  if (!(threshold_px > 0)) return "threshold_px must be > 0";
  if (!(confidence > 0 && confidence < 1)) return "confidence must be in (0, 1)";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  return "";
}

PnpResult SolvePnpUsac(const std::vector<Vec3>& points_ref, const std::vector<Vec2>& pixels,
                       const PinholeCamera& camera, const PnpOptions& o) {
  CheckOptions(o, "pnp");
  if (points_ref.size() != pixels.size()) {
    throw std::invalid_argument("SolvePnpUsac: one pixel per point expected");
  }
  PnpResult result;
  if (points_ref.size() < 6) return result;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (size_t i = 0; i < points_ref.size(); ++i) {
    object.emplace_back(points_ref[i].x(), points_ref[i].y(), points_ref[i].z());
    image.emplace_back(pixels[i].x(), pixels[i].y());
  }
  cv::Mat k = (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::UsacParams params;
  params.threshold = o.threshold_px;
  params.confidence = o.confidence;
  params.maxIterations = o.max_iterations;
  params.randomGeneratorState = int(o.seed);
  params.isParallel = false;
  params.loMethod = cv::LOCAL_OPTIM_SIGMA;
  params.score = cv::SCORE_METHOD_MAGSAC;
  params.sampler = cv::SAMPLING_UNIFORM;
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  try {
    result.ok = cv::solvePnPRansac(object, image, k, cv::noArray(), rvec, tvec, inliers, params);
  } catch (const cv::Exception&) {
    result.ok = false;  // degenerate input (all points collinear, ...): no pose
  }
  if (!result.ok) return result;
  cv::Matx33d rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d r;
  cv::cv2eigen(rotation, r);
  result.cam_from_ref.linear() = r;
  result.cam_from_ref.translation() =
      Vec3(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  result.inliers = std::move(inliers);
  return result;
}

}  // namespace mmvo
