// Renderer tests with analytic answers: depth of known walls, the instance mask against the
// box's projected silhouette, stereo disparity against fx * b / z.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

// Analytic z-depth of the ray through pixel (u, v) inside the box-shaped corridor
// [0, length] x [-w/2, w/2] x [0, h], and which wall it hits (0 = end or side wall, 1 = floor
// or ceiling); the camera is level, facing +x.
struct AnalyticHit {
  double z;
  bool wall;
  double margin;  // distance of the hit to the nearest other plane (corner proximity) [m]
};

AnalyticHit Trace(const Vec3& origin, const Vec3& dir, double length, double w, double h) {
  double best = 1e30;
  int plane = -1;
  const double bounds[6] = {0, length, -w / 2, w / 2, 0, h};
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      if (std::abs(dir[axis]) < 1e-12) continue;
      const double t = (bounds[2 * axis + side] - origin[axis]) / dir[axis];
      if (t > 1e-9 && t < best) best = t, plane = axis;
    }
  }
  const Vec3 p = origin + dir * best;
  double margin = 1e30;
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == plane) continue;
    margin = std::min(
        {margin, std::abs(p[axis] - bounds[2 * axis]), std::abs(p[axis] - bounds[2 * axis + 1])});
  }
  return {best, plane != 2, margin};
}

TEST(Render, DepthOfWallsAtKnownDistanceWithin1mm) {
  const Scenario scenario = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  FrameSource source(scenario, true);
  const StereoFrame frame = source.Render(0);
  const FrameTruth truth = source.Truth(0);
  const mmvo::PinholeCamera camera = source.rig().left;
  int checked = 0;
  double worst = 0;
  for (int y = 0; y < camera.height; y += 3) {
    for (int x = 0; x < camera.width; x += 3) {
      const Vec3 d_cam = camera.Ray(Vec2(x + 0.5, y + 0.5));
      const Vec3 d = truth.world_from_cam0.linear() * d_cam;  // z-depth = ray parameter
      const AnalyticHit hit = Trace(truth.world_from_cam0.translation(), d, 10.0, 2.0, 2.7);
      if (!hit.wall || hit.margin < 0.01) continue;
      const double error_mm = std::abs(frame.depth_mm.at(x, y) - hit.z * 1000.0);
      worst = std::max(worst, error_mm);
      ++checked;
    }
  }
  EXPECT_GT(checked, 5000);
  EXPECT_LE(worst, 1.0) << "worst wall depth error " << worst << " mm exceeds 1 mm";
}

// Mismatches between the instance mask and the projected convex silhouette of box `id` whose
// half size is `half`; pixels within 0.01 px of the outline are skipped (round-off decides).
struct SilhouetteCheck {
  int inside = 0;
  int mismatches = 0;
};

SilhouetteCheck CompareSilhouette(const StereoFrame& frame, const FrameTruth& truth,
                                  const mmvo::PinholeCamera& camera, int id, const Vec3& half) {
  const Pose3 cam_from_object = truth.world_from_cam0.inverse() * truth.world_from_objects[0];
  std::vector<cv::Point2f> corners;
  for (int i = 0; i < 8; ++i) {
    const Vec3 c((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                 (i & 4 ? 1 : -1) * half.z());
    const Vec2 p = camera.Project(cam_from_object * c);
    corners.emplace_back(float(p.x()), float(p.y()));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(corners, hull);
  SilhouetteCheck check;
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const double signed_px = cv::pointPolygonTest(hull, cv::Point2f(x + 0.5f, y + 0.5f), true);
      if (std::abs(signed_px) < 0.01) continue;
      const bool expect_box = signed_px > 0;
      check.inside += expect_box;
      check.mismatches += expect_box != (frame.instance.at(x, y) == id);
    }
  }
  return check;
}

TEST(Render, InstanceMaskEqualsProjectedSilhouette) {
  Scenario scenario = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  testing::AddStaticBox(scenario, 7, Vec2(7.0, 0.1), Vec3(0.6, 0.5, 0.9), 0.4);
  FrameSource source(scenario, true);
  const SilhouetteCheck check = CompareSilhouette(source.Render(0), source.Truth(0),
                                                  source.rig().left, 7, Vec3(0.3, 0.25, 0.45));
  EXPECT_GT(check.inside, 2000);
  EXPECT_EQ(check.mismatches, 0) << check.mismatches << " pixels disagree with the silhouette";
}

// With motion blur the images integrate over the shutter, but ground truth must still be the
// scene at the frame time: a spinning box's mask equals its silhouette at that instant.
TEST(Render, MotionBlurKeepsGroundTruthAtTheFrameTime) {
  for (int supersampling : {1, 2}) {
    Scenario scenario = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
    testing::AddStaticBox(scenario, 7, Vec2(7.0, 0.1), Vec3(0.6, 0.5, 0.9), 0.4);
    scenario.movers[0].script.yaw_rate_rad_s = 3.0;  // fast: 1.7 degrees per 10 ms exposure
    scenario.camera.motion_blur = true;
    scenario.camera.exposure_s = 0.02;
    scenario.camera.supersampling = supersampling;
    FrameSource source(scenario, true);
    const int frame = 45;  // spun up
    const StereoFrame blurred = source.Render(frame);
    const SilhouetteCheck check = CompareSilhouette(blurred, source.Truth(frame), source.rig().left,
                                                    7, Vec3(0.3, 0.25, 0.45));
    EXPECT_GT(check.inside, 2000);
    EXPECT_EQ(check.mismatches, 0) << "supersampling " << supersampling;
    // And the blur is there: the box's pixels differ from a render with a closed shutter.
    scenario.camera.motion_blur = false;
    FrameSource sharp_source(scenario, true);
    const StereoFrame sharp = sharp_source.Render(frame);
    double difference = 0;
    int pixels = 0;
    for (size_t i = 0; i < sharp.instance.pixels.size(); ++i) {
      if (sharp.instance.pixels[i] != 7) continue;
      difference += std::abs(int(sharp.left.pixels[i]) - int(blurred.left.pixels[i]));
      ++pixels;
    }
    EXPECT_GT(difference / pixels, 1.0) << "motion blur changes the moving box's pixels";
  }
}

// Sub-pixel horizontal shift d of the right image against the left (right(x - d) = left(x))
// over a square patch: integer search by SSD, then Gauss-Newton on the shift with linear
// interpolation of the right image. The integer search spans [d_min, d_max]: printed text and
// stripes repeat, so a wide search finds wrong minima that say nothing about the renderer's
// sub-pixel geometry, which is what this measures. Returns NaN for a patch without texture.
double MeasureDisparity(const mmvo::Image8& left, const mmvo::Image8& right, int x, int y,
                        int radius, int d_min, int d_max) {
  auto sample = [&](double u, int v) {
    const int u0 = int(std::floor(u));
    const double f = u - u0;
    return (1 - f) * right.at(u0, v) + f * right.at(u0 + 1, v);
  };
  double mean = 0, var = 0;
  int n = 0;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) mean += left.at(x + dx, y + dy), ++n;
  }
  mean /= n;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) var += std::pow(left.at(x + dx, y + dy) - mean, 2);
  }
  if (var / n < 100.0) return std::nan("");
  auto ssd = [&](double d) {
    double e = 0;
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        e += std::pow(left.at(x + dx, y + dy) - sample(x + dx - d, y + dy), 2);
      }
    }
    return e;
  };
  double d = d_min;
  for (int k = d_min + 1; k <= d_max; ++k) {
    if (ssd(k) < ssd(d)) d = k;
  }
  double jtj = 0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    double jtr = 0;
    jtj = 0;
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const double u = x + dx - d;
        const double gradient = -(sample(u + 0.5, y + dy) - sample(u - 0.5, y + dy));
        const double residual = left.at(x + dx, y + dy) - sample(u, y + dy);
        jtj += gradient * gradient, jtr += gradient * residual;
      }
    }
    d += jtr / jtj;
  }
  // Only well-posed patches: strong horizontal gradients (not horizontal stripes).
  if (jtj / n < 50.0) return std::nan("");
  return d;
}

// Disparity errors of textured patches of the end wall 2.15 m ahead (fronto-parallel, disparity
// 19.53 px), for one wall texture.
std::vector<double> DisparityErrors(const TextureSpec& wall) {
  Scenario scenario = testing::StraightCorridor(10.0, 4.0, 2.7, 7.75);
  scenario.floor_plan.corridors[0].wall = wall;
  scenario.camera.supersampling = 2;  // the default camera: stochastic 2x2 samples
  FrameSource source(scenario, true);
  const StereoFrame frame = source.Render(0);
  const mmvo::StereoRig rig = source.rig();
  std::vector<double> errors;
  for (int y = 120; y < 260; y += 10) {
    for (int x = 260; x < 420; x += 10) {
      const double expected = rig.Disparity(frame.depth_mm.at(x, y) / 1000.0);
      const int near = int(std::lround(expected));
      const double measured =
          MeasureDisparity(frame.left, frame.right, x, y, 10, near - 2, near + 2);
      if (!std::isnan(measured)) errors.push_back(measured - expected);
    }
  }
  return errors;
}

TEST(Render, DisparityEqualsFxBaselineOverDepth) {
  // Per-patch errors mix the renderer's geometry with the matcher's own bias and scatter (its
  // linear interpolation favours whole pixels on sharp edges, and the jittered samples differ
  // between the two images), and that bias changes sign from texture to texture; over three
  // kinds of wall the mean signed error is the renderer's geometric bias.
  std::vector<double> errors;
  for (const TextureSpec& wall :
       {TextureSpec{"poster", 21}, TextureSpec{"brick", 5, 1.0, 2.0}, TextureSpec{"crate", 5}}) {
    const std::vector<double> e = DisparityErrors(wall);
    EXPECT_GT(e.size(), 100u) << "too few textured patches on a " << wall.name << " wall";
    errors.insert(errors.end(), e.begin(), e.end());
  }
  double mean = 0;
  for (double e : errors) mean += e / errors.size();
  std::vector<double> absolute;
  for (double e : errors) absolute.push_back(std::abs(e));
  std::nth_element(absolute.begin(), absolute.begin() + absolute.size() / 2, absolute.end());
  const double median_abs = absolute[absolute.size() / 2];
  EXPECT_LT(std::abs(mean), 0.05) << "mean disparity error " << mean << " px";
  EXPECT_LT(median_abs, 0.1) << "median absolute disparity error " << median_abs << " px";
  std::printf("disparity: %zu patches, mean error %+.4f px, median |error| %.4f px\n",
              errors.size(), mean, median_abs);
}

}  // namespace
}  // namespace sim
