// calib.txt is in the OpenCV/KITTI pixel convention: a point projected with its P0 matrix, as
// an outside tool would project it, lands where the renderer put it, with pixel (i, j) centred
// at integer (i, j). Checked on the rendered instance mask along a box's top silhouette edges,
// where a half-pixel slip of the principal point flips whole rows of pixels.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "mmvo/io/image.h"
#include "sim/dataset/simulate.h"
#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

using Projection = Eigen::Matrix<double, 3, 4>;

// The P0 line of calib.txt, parsed as a KITTI tool parses it.
Projection ReadP0(const fs::path& calib) {
  std::ifstream in(calib);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    fields >> name;
    if (name != "P0:") continue;
    Projection p;
    for (int k = 0; k < 12; ++k) fields >> p(k / 4, k % 4);
    return p;
  }
  ADD_FAILURE() << calib << " has no P0";
  return Projection::Zero();
}

Vec2 Project(const Projection& p, const Vec3& point_cam) {
  const Eigen::Vector3d x = p * point_cam.homogeneous();
  return x.head<2>() / x.z();
}

struct EdgeScore {
  int checked = 0;     // columns where the edge passes clear of a pixel centre
  int mismatches = 0;  // of those, columns where the mask does not switch at the edge
};

// Along the top edges of the box's visible side faces (the camera is below the box top, so
// these edges are its upper silhouette), the pixel whose centre is just above the projected
// edge must be background and the one just below it the box.
EdgeScore ScoreTopEdges(const Projection& p0, const mmvo::Image16& instance, int id,
                        const Pose3& cam_from_object, const Vec3& size) {
  const Vec3 half = size / 2;
  const Vec3 corners[4] = {{half.x(), half.y(), half.z()},
                           {-half.x(), half.y(), half.z()},
                           {-half.x(), -half.y(), half.z()},
                           {half.x(), -half.y(), half.z()}};
  EdgeScore score;
  for (int k = 0; k < 4; ++k) {
    const Vec3& a = corners[k];
    const Vec3& b = corners[(k + 1) % 4];
    const Vec3 outward(((a + b) / 2).x(), ((a + b) / 2).y(), 0);  // the side face's normal
    const Vec3 face_centre = cam_from_object * Vec3(outward.x(), outward.y(), 0);
    const Vec3 normal_cam = cam_from_object.linear() * outward.normalized();
    if (normal_cam.dot(-face_centre) <= 0) continue;  // faces away from the camera
    const Vec2 ua = Project(p0, cam_from_object * a), ub = Project(p0, cam_from_object * b);
    const double lo = std::min(ua.x(), ub.x()) + 1, hi = std::max(ua.x(), ub.x()) - 1;
    for (int i = int(std::ceil(lo)); i <= int(std::floor(hi)); ++i) {
      // The image of a line is a line: v of the edge at the centre column u = i.
      const double v = ua.y() + (i - ua.x()) * (ub.y() - ua.y()) / (ub.x() - ua.x());
      const int above = int(std::floor(v));
      const double fraction = v - above;
      if (fraction < 0.02 || fraction > 0.98 || above < 0 || above + 1 >= instance.height) {
        continue;
      }
      ++score.checked;
      const bool switches = instance.at(i, above) != id && instance.at(i, above + 1) == id;
      score.mismatches += !switches;
    }
  }
  return score;
}

TEST(CalibTxt, ProjectsOntoRenderedPixelCentresInTheOpenCvConvention) {
  Scenario s = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  const Vec3 size(0.6, 0.5, 0.9);
  testing::AddStaticBox(s, 7, Vec2(6.6, 0.2), size, 0.4);
  s.camera.mount_pitch_rad = -0.05;  // looking up a little: the edges slant across rows
  const fs::path dataset = fs::temp_directory_path() / "mmvo_calib_convention";
  SimulateOptions options;
  options.max_frames = 1;
  Simulate(s, dataset, options);
  const Projection p0 = ReadP0(dataset / "calib.txt");
  const mmvo::Image16 instance = mmvo::ReadPng16(dataset / "gt" / "instance_0" / "000000.png");
  const FrameTruth truth = FrameSource(s, false).Truth(0);
  const Pose3 cam_from_object = truth.world_from_cam0.inverse() * truth.world_from_objects[0];

  const EdgeScore score = ScoreTopEdges(p0, instance, 7, cam_from_object, size);
  EXPECT_GT(score.checked, 100) << "the box's top edges must cross many columns";
  EXPECT_EQ(score.mismatches, 0) << "of " << score.checked << " columns";

  // The check sees half a pixel: the principal point of the continuous convention (what
  // calib.txt held before it spoke OpenCV's) misplaces the edge in many columns.
  Projection continuous = p0;
  continuous(0, 2) += 0.5;
  continuous(1, 2) += 0.5;
  const EdgeScore slipped = ScoreTopEdges(continuous, instance, 7, cam_from_object, size);
  EXPECT_GT(slipped.mismatches, slipped.checked / 5)
      << slipped.mismatches << " of " << slipped.checked << " columns";
  std::printf("box top edges: %d columns, %d misplaced; with cx, cy + 0.5: %d of %d\n",
              score.checked, score.mismatches, slipped.mismatches, slipped.checked);
  fs::remove_all(dataset);
}

}  // namespace
}  // namespace sim
