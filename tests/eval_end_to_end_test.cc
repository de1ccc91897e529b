// mmvo eval on a simulated dataset, with estimates made from its ground truth by known
// perturbations: the judge must return exactly those perturbations.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mmvo/eval/evaluate.h"
#include "mmvo/eval/report.h"
#include "sim/dataset/simulate.h"
#include "sim/testing/test_scenarios.h"
#include "tests/synthetic_estimate.h"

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

// The estimate: robot 0.1 m off after the first frame; the box (mover 4) as label 12 with its
// own body axes; labels from the true instances on an 8-pixel grid, every 20th one wrong.
fs::path MadeEstimate(const fs::path& dataset) {
  const fs::path est = fs::temp_directory_path() / "mmvo_eval_e2e_estimate";
  mmvo::testing::WriteSyntheticEstimate(dataset, est);
  return est;
}

TEST(EvalEndToEnd, KnownPerturbationsComeBack) {
  const fs::path dataset = SimulatedDataset();
  const mmvo::Evaluation e = mmvo::Evaluate(dataset, MadeEstimate(dataset));
  EXPECT_NEAR(e.robot.rmse_position_m, 0.1 * std::sqrt((kFrames - 1.0) / kFrames), 1e-6);
  EXPECT_NEAR(e.robot.rmse_rotation_deg, 0, 1e-4);
  ASSERT_EQ(e.objects.size(), 1u);
  EXPECT_EQ(e.objects[0].gt_id, 4);
  EXPECT_EQ(e.objects[0].label, 12);
  EXPECT_NEAR(e.objects[0].metrics.rmse_position_m, 0, 1e-6);
  EXPECT_NEAR(e.objects[0].metrics.rmse_rotation_deg, 0, 1e-3);
  EXPECT_NEAR(e.objects[0].metrics.motion_error_rotation_deg, 0, 1e-3);
  EXPECT_DOUBLE_EQ(e.objects[0].metrics.coverage, 1.0);
  ASSERT_TRUE(e.segmentation);
  EXPECT_NEAR(e.segmentation->misclassification, 0.05, 0.005);
  EXPECT_EQ(e.segmentation->false_objects, 0);
  EXPECT_EQ(e.segmentation->missed_objects, 0);
  EXPECT_EQ(e.segmentation->id_switches, 0);
  EXPECT_EQ(e.frames_with_labels, kFrames);
  EXPECT_NE(e.Table().find("Object_4"), std::string::npos) << e.Table();

  const fs::path report = fs::temp_directory_path() / "mmvo_eval_e2e_report";
  fs::remove_all(report);
  mmvo::WriteReport(e, dataset, MadeEstimate(dataset), report);
  std::ifstream in(report / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  const std::string page = html.str();
  EXPECT_NE(page.find("<h2>Top-down view</h2><svg"), std::string::npos);
  EXPECT_NE(page.find("object 4, ground truth"), std::string::npos);
  EXPECT_NE(page.find("label 12, estimate"), std::string::npos);
  EXPECT_NE(page.find("data:image/png;base64,iVBORw0KGgo"), std::string::npos)  // PNG magic
      << "left images are embedded";
  EXPECT_NE(page.find("Object_4"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos) << "self-contained, no scripts";
  EXPECT_EQ(page.find("not evaluated"), std::string::npos);
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The same estimate without labels/: the robot's figures stay, the mover is missed, and the
// segmentation is "not evaluated" everywhere (table, JSON, report), never a perfect score.
TEST(EvalEndToEnd, WithoutLabelsTheSegmentationIsNotEvaluated) {
  const fs::path dataset = SimulatedDataset();
  const fs::path estimate = MadeEstimate(dataset);
  const mmvo::Evaluation with_labels = mmvo::Evaluate(dataset, estimate);
  fs::remove_all(estimate / "labels");
  const mmvo::Evaluation e = mmvo::Evaluate(dataset, estimate);
  EXPECT_EQ(e.robot.rmse_position_m, with_labels.robot.rmse_position_m);
  EXPECT_EQ(e.robot.rpe_rotation_deg, with_labels.robot.rpe_rotation_deg);
  EXPECT_FALSE(e.segmentation);
  ASSERT_EQ(e.objects.size(), 1u);
  EXPECT_EQ(e.objects[0].label, -1);
  EXPECT_NE(e.Table().find("segmentation: not evaluated (no labels/)"), std::string::npos)
      << e.Table();
  EXPECT_EQ(e.Table().find("misclassified"), std::string::npos) << e.Table();

  const fs::path report = fs::temp_directory_path() / "mmvo_eval_e2e_report_no_labels";
  fs::remove_all(report);
  mmvo::WriteReport(e, dataset, estimate, report);
  const std::string page = Slurp(report / "index.html");
  EXPECT_NE(page.find("segmentation: not evaluated (no labels/)"), std::string::npos);
  EXPECT_NE(page.find("<h2>Segmentation</h2><p>not evaluated (no labels/)</p>"), std::string::npos);
  EXPECT_EQ(page.find("<figure>"), std::string::npos) << "no labelled images without labels";
  const nlohmann::json j = nlohmann::json::parse(Slurp(report / "eval.json"));
  for (const char* key : {"misclassification", "id_switches", "false_objects", "missed_objects",
                          "features", "frames_to_detect", "frames_to_detect_from_visible"}) {
    EXPECT_TRUE(j["segmentation"][key].is_null()) << key;
  }
  EXPECT_EQ(j["segmentation"]["not_evaluated"], "no labels/");
  EXPECT_EQ(j["frames_with_labels"], 0);
}

TEST(SyntheticEstimate, InvalidOptionsAreRejectedBeforeWriting) {
  EXPECT_EQ(mmvo::testing::SyntheticEstimateOptions{}.Check(), "");
  const fs::path out = fs::temp_directory_path() / "mmvo_synthetic_estimate_bad";
  fs::remove_all(out);
  auto rejected = [&](const mmvo::testing::SyntheticEstimateOptions& o, const std::string& field) {
    EXPECT_NE(o.Check().find(field), std::string::npos) << o.Check();
    try {
      mmvo::testing::WriteSyntheticEstimate("no_dataset", out, o);
      ADD_FAILURE() << "no error for bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "synthetic estimate options: " + o.Check());
    }
    EXPECT_FALSE(fs::exists(out));
  };
  mmvo::testing::SyntheticEstimateOptions o;
  o.robot_offset_m = NAN;
  rejected(o, "finite");
  o = {}, o.body_rotation_rad = INFINITY;
  rejected(o, "finite");
  o = {}, o.label_offset = -1;
  rejected(o, "label_offset");
  o = {}, o.grid_px = 0;
  rejected(o, "grid_px");
  o = {}, o.corrupt_every = -2;
  rejected(o, "corrupt_every");
  o = {}, o.max_frames = -2;
  rejected(o, "max_frames");
}

}  // namespace
