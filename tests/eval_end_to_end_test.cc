// mmvo eval on a simulated dataset, with estimates made from its ground truth by known
// perturbations: the judge must return exactly those perturbations.
#include <gtest/gtest.h>

#include <cmath>

#include "mmvo/eval/evaluate.h"
#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/image.h"
#include "sim/dataset/simulate.h"
#include "sim/testing/test_scenarios.h"

namespace {

namespace fs = std::filesystem;
using mmvo::Pose3;
using mmvo::Vec2;
using mmvo::Vec3;

constexpr int kFrames = 20;

fs::path SimulatedDataset() {
  sim::Scenario s = sim::testing::StraightCorridor(12.0, 2.4, 2.7, 1.0);
  s.robot.start_delay_s = 0;
  s.robot.path = {Vec2(1, 0), Vec2(9, 0)};
  sim::testing::AddStaticBox(s, 4, Vec2(4, 0.2), Vec3(0.6, 0.5, 1.0), 0.3);
  s.movers[0].script.yaw_rate_rad_s = 0.8;
  const fs::path out = fs::temp_directory_path() / "mmvo_eval_e2e_dataset";
  sim::SimulateOptions options;
  options.max_frames = kFrames;
  sim::Simulate(s, out, options);
  return out;
}

// The estimate: robot 0.1 m off after the first frame; the box found as label 9 with its own
// body axes; labels from the true instances on an 8-pixel grid, every 20th one wrong.
fs::path MadeEstimate(const fs::path& dataset) {
  const fs::path est = fs::temp_directory_path() / "mmvo_eval_e2e_estimate";
  fs::remove_all(est);
  fs::create_directories(est / "labels");
  fs::create_directories(est / "objects");
  mmvo::Trajectory cam = mmvo::ReadTum(dataset / "gt" / "cam0.tum");
  for (size_t i = 1; i < cam.size(); ++i) cam[i].pose.translation() += Vec3(0.1, 0, 0);
  mmvo::WriteTum(est / "cam0.tum", cam);
  mmvo::Trajectory box = mmvo::ReadTum(dataset / "gt" / "objects" / "4.tum");
  const Pose3 body = mmvo::MakePose(mmvo::AxisAngle(Vec3(1, 1, 0), 0.9), Vec3::Zero());
  for (auto& p : box) p.pose = p.pose * body;
  mmvo::WriteTum(est / "objects" / "9.tum", box);
  for (int f = 0; f < kFrames; ++f) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", f);
    const mmvo::Image16 instance = mmvo::ReadPng16(dataset / "gt" / "instance_0" / name);
    std::vector<mmvo::LabelledFeature> features;
    for (int y = 4; y < instance.height; y += 8) {
      for (int x = 4; x < instance.width; x += 8) {
        const int label = instance.at(x, y) == 4 ? 9 : 0;
        const bool wrong = features.size() % 20 == 0;
        features.push_back({x + 0.5, y + 0.5, wrong ? 9 - label : label});
      }
    }
    mmvo::WriteLabels(mmvo::LabelPath(est, f), features);
  }
  return est;
}

TEST(EvalEndToEnd, KnownPerturbationsComeBack) {
  const fs::path dataset = SimulatedDataset();
  const mmvo::Evaluation e = mmvo::Evaluate(dataset, MadeEstimate(dataset));
  EXPECT_NEAR(e.robot.rmse_position_m, 0.1 * std::sqrt((kFrames - 1.0) / kFrames), 1e-6);
  EXPECT_NEAR(e.robot.rmse_rotation_deg, 0, 1e-4);
  ASSERT_EQ(e.objects.size(), 1u);
  EXPECT_EQ(e.objects[0].gt_id, 4);
  EXPECT_EQ(e.objects[0].label, 9);
  EXPECT_NEAR(e.objects[0].metrics.rmse_position_m, 0, 1e-6);
  EXPECT_NEAR(e.objects[0].metrics.rmse_rotation_deg, 0, 1e-3);
  EXPECT_NEAR(e.objects[0].metrics.motion_error_rotation_deg, 0, 1e-3);
  EXPECT_DOUBLE_EQ(e.objects[0].metrics.coverage, 1.0);
  EXPECT_NEAR(e.segmentation.misclassification, 0.05, 0.005);
  EXPECT_EQ(e.segmentation.false_objects, 0);
  EXPECT_EQ(e.segmentation.missed_objects, 0);
  EXPECT_EQ(e.segmentation.id_switches, 0);
  EXPECT_EQ(e.frames_with_labels, kFrames);
  EXPECT_NE(e.Table().find("Object_4"), std::string::npos) << e.Table();
}

}  // namespace
