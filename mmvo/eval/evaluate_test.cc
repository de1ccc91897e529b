#include "mmvo/eval/evaluate.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/frame_files.h"
#include "mmvo/io/image.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

// A dataset and an estimate folder made by hand: the estimate is the truth with 0.1 m added
// to every pose after the first.
struct Folders {
  fs::path dataset, estimate;
};

Folders MakeFolders(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / name;
  fs::remove_all(root);
  Folders f{root / "dataset", root / "estimate"};
  fs::create_directories(f.dataset / "gt");
  fs::create_directories(f.estimate);
  Trajectory truth, estimate;
  for (int i = 0; i < 100; ++i) {
    const double t = i / 30.0;
    truth.push_back({t, PlanarPose(0.5 * t, 0, 0.45, 0)});
    estimate.push_back({t, PlanarPose(0.5 * t + (i > 0 ? 0.1 : 0.0), 0, 0.45, 0)});
  }
  WriteTum(f.dataset / "gt" / "cam0.tum", truth);
  WriteTum(f.estimate / "cam0.tum", estimate);
  std::ofstream(f.dataset / "meta.json") << R"({"scenario": "hand_made"})";
  return f;
}

TEST(Evaluate, RobotFiguresTableAndJson) {
  const Folders f = MakeFolders("mmvo_eval_ok");
  const Evaluation e = Evaluate(f.dataset, f.estimate);
  EXPECT_EQ(e.scenario, "hand_made");
  EXPECT_NEAR(e.robot.rmse_position_m, 0.1 * std::sqrt(99.0 / 100), 1e-9);
  const nlohmann::json j = nlohmann::json::parse(e.Json());
  for (const char* key : {"rmse_position_m", "rmse_rotation_deg", "ate_se3_m", "rpe_position_m",
                          "rpe_rotation_deg", "drift_percent", "coverage", "failed"}) {
    EXPECT_TRUE(j["robot"].contains(key)) << key;
  }
  EXPECT_NE(e.Table().find("Position [m]"), std::string::npos);
  EXPECT_NE(e.Table().find("FAILED"), std::string::npos) << "0.1 m over 1.65 m is above 5 %";
  // No gt/instance_0: nothing to judge the segmentation by.
  EXPECT_FALSE(e.segmentation);
  EXPECT_NE(e.Table().find("segmentation: not evaluated (no gt/instance_0/ in the dataset)"),
            std::string::npos)
      << e.Table();
  EXPECT_TRUE(j["segmentation"]["misclassification"].is_null());
  ASSERT_EQ(e.movers_in_view.size(), size_t(e.frames));
  for (int count : e.movers_in_view) EXPECT_EQ(count, -1) << "no instance image: not counted";
  EXPECT_TRUE(j["movers_in_view"][0].is_null());
}

// The hand-made dataset with instance images: 40 x 30 px, the right half mover 5 (standing at
// x = 3 m), and the mover's trajectory; the estimate gets the same object as label 3.
void AddInstances(const Folders& f) {
  fs::create_directories(f.dataset / "gt" / "instance_0");
  fs::create_directories(f.dataset / "gt" / "objects");
  fs::create_directories(f.estimate / "objects");
  Image16 instance(40, 30, 0);
  for (int y = 0; y < 30; ++y) {
    for (int x = 20; x < 40; ++x) instance.at(x, y) = 5;
  }
  Trajectory object;
  for (int i = 0; i < 100; ++i) {
    WritePng(f.dataset / "gt" / "instance_0" / FrameFileName(i, ".png"), instance);
    object.push_back({i / 30.0, PlanarPose(3, 0, 0.5, 0)});
  }
  WriteTum(f.dataset / "gt" / "objects" / "5.tum", object);
  WriteTum(f.estimate / "objects" / "3.tum", object);
}

// Two features per frame, one on the static half (label 0) and one on the mover (label 3);
// `wrong_every` > 0 labels the mover's feature static in every such frame.
void WriteLabelFiles(const Folders& f, int wrong_every) {
  fs::create_directories(f.estimate / "labels");
  for (int i = 0; i < 100; ++i) {
    const int mover_label = wrong_every > 0 && i % wrong_every == 0 ? 0 : 3;
    WriteLabels(LabelPath(f.estimate, i), {{10.5, 15.5, 0}, {30.5, 15.5, mover_label}});
  }
}

TEST(Evaluate, EstimateWithoutLabelsIsNotEvaluatedNeverPerfect) {
  const Folders f = MakeFolders("mmvo_eval_no_labels");
  AddInstances(f);
  const Evaluation e = Evaluate(f.dataset, f.estimate);
  EXPECT_FALSE(e.segmentation);
  EXPECT_EQ(e.segmentation_not_evaluated, "no labels/");
  EXPECT_EQ(e.frames_with_labels, 0);
  ASSERT_EQ(e.objects.size(), 1u);
  EXPECT_EQ(e.objects[0].label, -1) << "no labels: no label matched to the mover";
  const std::string table = e.Table();
  EXPECT_NE(table.find("MISSED"), std::string::npos) << table;
  EXPECT_NE(table.find("  segmentation: not evaluated (no labels/)\n"), std::string::npos) << table;
  EXPECT_EQ(table.find("misclassified"), std::string::npos) << table;
  // JSON: every segmentation key is there, with null figures.
  const nlohmann::json j = nlohmann::json::parse(e.Json());
  for (const char* key : {"misclassification", "id_switches", "false_objects", "missed_objects",
                          "features", "frames_to_detect", "frames_to_detect_from_visible"}) {
    ASSERT_TRUE(j["segmentation"].contains(key)) << key;
    EXPECT_TRUE(j["segmentation"][key].is_null()) << key << ": " << j["segmentation"][key];
  }
  EXPECT_EQ(j["segmentation"]["not_evaluated"], "no labels/");

  // The movers in view come from the instance images alone: mover 5 in every frame.
  ASSERT_EQ(e.movers_in_view.size(), size_t(e.frames));
  for (int count : e.movers_in_view) EXPECT_EQ(count, 1);
  // An empty labels/ is no better.
  fs::create_directories(f.estimate / "labels");
  EXPECT_EQ(Evaluate(f.dataset, f.estimate).segmentation_not_evaluated,
            "no labels/ file for a frame of gt/instance_0/");
  // Nor are label files whose features all fall outside the image or on the boundary.
  for (int i = 0; i < 100; ++i) {
    WriteLabels(LabelPath(f.estimate, i), {{0.5, 0.5, 0}, {20.5, 10.5, 3}, {55.5, 10.5, 3}});
  }
  const Evaluation boundary = Evaluate(f.dataset, f.estimate);
  EXPECT_FALSE(boundary.segmentation);
  EXPECT_EQ(boundary.frames_with_labels, 100);
  EXPECT_NE(boundary.segmentation_not_evaluated.find("no labelled feature"), std::string::npos);
}

TEST(Evaluate, EstimateWithLabelsHasItsFigures) {
  const Folders f = MakeFolders("mmvo_eval_labels");
  AddInstances(f);
  WriteLabelFiles(f, 10);  // the mover's feature labelled static in frames 0, 10, ..., 90
  const Evaluation e = Evaluate(f.dataset, f.estimate);
  ASSERT_TRUE(e.segmentation);
  EXPECT_EQ(e.segmentation_not_evaluated, "");
  EXPECT_EQ(e.frames_with_labels, 100);
  EXPECT_EQ(e.segmentation->features, 200);
  // Frames 0, 10, ...: both features labelled 0, one of them on the mover: 10 of 200 wrong.
  EXPECT_DOUBLE_EQ(e.segmentation->misclassification, 10.0 / 200);
  EXPECT_EQ(e.segmentation->false_objects, 0);
  EXPECT_EQ(e.segmentation->missed_objects, 0);
  // Frame 0 misses the mover; frame 1 finds it as label 3: one frame to detect, no switch.
  EXPECT_EQ(e.segmentation->frames_to_detect.at(5), 1);
  EXPECT_EQ(e.segmentation->id_switches, 0);
  ASSERT_EQ(e.objects.size(), 1u);
  EXPECT_EQ(e.objects[0].label, 3);
  EXPECT_EQ(e.objects[0].metrics.rmse_position_m, 0);
  EXPECT_NE(e.Table().find("  segmentation: 5.00 % misclassified of 200 features in 100 labelled "
                           "frames (0.00 % of features without a label), 0 ID switches, 0 false, 0 "
                           "missed objects\n"),
            std::string::npos)
      << e.Table();
  const nlohmann::json j = nlohmann::json::parse(e.Json());
  EXPECT_DOUBLE_EQ(j["segmentation"]["misclassification"].get<double>(), 0.05);
  EXPECT_EQ(j["segmentation"]["features"], 200);
  EXPECT_EQ(j["segmentation"]["frames_to_detect"]["5"], 1);
  EXPECT_TRUE(j["segmentation"]["not_evaluated"].is_null());
  // Mover 5 fills the right half of every frame's instance image.
  ASSERT_EQ(e.movers_in_view.size(), 100u);
  for (int count : e.movers_in_view) EXPECT_EQ(count, 1);
  ASSERT_EQ(j["movers_in_view"].size(), 100u);
  EXPECT_EQ(j["movers_in_view"][99], 1);
}

// A camera at rest (its optical frame the world's) and mover 5 in view 7 m ahead: still until
// frame 50, then across at 0.9 m/s (1.5 px a frame); its features labelled from frame 60.
Folders MakeStartingMover(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / name;
  fs::remove_all(root);
  Folders f{root / "dataset", root / "estimate"};
  for (const fs::path& p :
       {f.dataset / "gt" / "instance_0", f.dataset / "gt" / "objects", f.estimate / "labels"}) {
    fs::create_directories(p);
  }
  Image16 instance(40, 30, 0);
  for (int y = 0; y < 30; ++y) {
    for (int x = 20; x < 40; ++x) instance.at(x, y) = 5;
  }
  Trajectory camera, mover;
  for (int i = 0; i < 100; ++i) {
    const double t = i / 30.0;
    camera.push_back({t, Pose3::Identity()});
    mover.push_back(
        {t, MakePose(Mat3::Identity(), Vec3(0.9 * std::max(0.0, t - 50 / 30.0), 0, 7))});
    WritePng(f.dataset / "gt" / "instance_0" / FrameFileName(i, ".png"), instance);
    WriteLabels(LabelPath(f.estimate, i), {{10.5, 15.5, 0}, {30.5, 15.5, i >= 60 ? 3 : 0}});
  }
  WriteTum(f.dataset / "gt" / "cam0.tum", camera);
  WriteTum(f.estimate / "cam0.tum", camera);
  WriteTum(f.dataset / "gt" / "objects" / "5.tum", mover);
  std::ofstream(f.dataset / "gt" / "objects.yaml")
      << "objects:\n  - id: 5\n    name: box\n    size: [0.6, 0.6, 1]\n";
  return f;
}

void WriteCalib(const fs::path& dataset) {
  std::ofstream(dataset / "calib.txt") << "P0: 350 0 335.5 0 0 350 187.5 0 0 0 1 0\n"
                                          "P1: 350 0 335.5 -42 0 350 187.5 0 0 0 1 0\n";
}

TEST(Evaluate, DetectionCountsFromWhenTheMoversMotionShows) {
  const Folders f = MakeStartingMover("mmvo_eval_starting_mover");
  // Without calib.txt the judge cannot tell when the motion shows: from first visibility.
  EXPECT_EQ(Evaluate(f.dataset, f.estimate).segmentation->frames_to_detect.at(5), 60);
  WriteCalib(f.dataset);
  const Evaluation e = Evaluate(f.dataset, f.estimate);
  EXPECT_EQ(e.segmentation->frames_to_detect.at(5), 9) << "its motion shows at frame 51";
  EXPECT_EQ(e.segmentation->frames_to_detect_from_visible.at(5), 60);
  const nlohmann::json j = nlohmann::json::parse(e.Json());
  EXPECT_EQ(j["segmentation"]["frames_to_detect"]["5"], 9);
  EXPECT_EQ(j["segmentation"]["frames_to_detect_from_visible"]["5"], 60);
  // A looser judge: 10 px in 0.5 s shows at frame 57.
  EvaluationOptions loose;
  loose.detect.min_px = 10;
  EXPECT_EQ(Evaluate(f.dataset, f.estimate, loose).segmentation->frames_to_detect.at(5), 3);
}

TEST(Evaluate, AMalformedObjectsYamlIsNamed) {
  const Folders f = MakeStartingMover("mmvo_eval_bad_objects_yaml");
  WriteCalib(f.dataset);
  const auto expect_error = [&](const std::string& text, const std::string& message) {
    std::ofstream(f.dataset / "gt" / "objects.yaml") << text;
    try {
      Evaluate(f.dataset, f.estimate);
      ADD_FAILURE() << "no error for " << text;
    } catch (const std::exception& error) {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
    }
  };
  expect_error("objects:\n  - id: 5\n    size: [0.6]\n",
               "objects.yaml:2: a mover's size must be 3 numbers");
  expect_error("movers: []\n", "objects.yaml: expected a list under objects:");
  expect_error("objects:\n  - id: five\n    size: [0.6, 0.6, 1]\n", "objects.yaml:2:");
}

TEST(Evaluate, CombinedTableSaysWhichRunsHaveNoSegmentation) {
  const Folders with = MakeFolders("mmvo_eval_table_with");
  AddInstances(with);
  WriteLabelFiles(with, 0);
  const Folders without = MakeFolders("mmvo_eval_table_without");
  AddInstances(without);
  const fs::path a = with.estimate.parent_path() / "a.json";
  const fs::path b = without.estimate.parent_path() / "b.json";
  std::ofstream(a) << Evaluate(with.dataset, with.estimate).Json();
  std::ofstream(b) << Evaluate(without.dataset, without.estimate).Json();
  const std::string table = CombinedTable({a, b});
  const size_t second = table.find("hand_made", 1);
  ASSERT_NE(second, std::string::npos) << table;
  EXPECT_NE(table.substr(0, second).find(
                "  segmentation: 0.00 % misclassified, 0 ID switches, 0 false, 0 missed objects\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.substr(second).find("  segmentation: not evaluated (no labels/)\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.substr(second).find("MISSED"), std::string::npos) << table;
}

TEST(Evaluate, MissingAndMalformedFilesNameTheFile) {
  const Folders f = MakeFolders("mmvo_eval_bad");
  fs::remove(f.estimate / "cam0.tum");
  try {
    Evaluate(f.dataset, f.estimate);
    FAIL() << "no error for a missing estimate";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cam0.tum: missing"), std::string::npos) << e.what();
  }
  std::ofstream(f.estimate / "cam0.tum") << "0 0 0 0 0 0 0 1\n0.1 1 2 3\n";
  try {
    Evaluate(f.dataset, f.estimate);
    FAIL() << "no error for a malformed estimate";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cam0.tum:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mmvo
