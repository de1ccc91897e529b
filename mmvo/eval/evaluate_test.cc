#include "mmvo/eval/evaluate.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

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
