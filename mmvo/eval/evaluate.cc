#include "mmvo/eval/evaluate.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

Trajectory ReadRequired(const fs::path& path, const char* what) {
  if (!fs::exists(path)) {
    throw InputError(path.string() + ": missing (" + what + ")");
  }
  return ReadTum(path);
}

std::string ScenarioName(const fs::path& dataset) {
  std::ifstream in(dataset / "meta.json");
  if (!in) return "";
  const nlohmann::json meta = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return meta.is_object() && meta.contains("scenario") && meta["scenario"].is_string()
             ? meta["scenario"].get<std::string>()
             : "";
}

std::string Cell(bool failed, double value, const char* format) {
  if (failed) return "FAILED";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

Evaluation Evaluate(const fs::path& dataset, const fs::path& estimate,
                    const EvaluationOptions& options) {
  if (const std::string error = options.Check(); !error.empty()) {
    throw std::invalid_argument("eval options: " + error);
  }
  Evaluation e;
  e.dataset = dataset.string();
  e.estimate = estimate.string();
  e.scenario = ScenarioName(dataset);
  const Trajectory truth = ReadRequired(dataset / "gt" / "cam0.tum", "ground truth of the robot");
  const Trajectory robot = ReadRequired(estimate / "cam0.tum", "the robot's estimate");
  e.robot = EvaluateTrajectory(truth, robot, options.match);
  return e;
}

std::string Evaluation::Table() const {
  char header[512];
  std::snprintf(header, sizeof(header), "%s: robot path %.2f m, coverage %.1f %%\n",
                scenario.empty() ? dataset.c_str() : scenario.c_str(), robot.distance_m,
                100 * robot.coverage);
  std::string table = header;
  table += "  Objects          Robot\n";
  table += "  Position [m]     " + Cell(robot.failed, robot.rmse_position_m, "%.4f") + "\n";
  table += "  Rotation [deg]   " + Cell(robot.failed, robot.rmse_rotation_deg, "%.4f") + "\n";
  char extra[256];
  std::snprintf(extra, sizeof(extra),
                "  (robot: ATE SE(3) %.4f m, RPE %.4f m / %.4f deg per frame, drift %.2f %%)\n",
                robot.ate_se3_m, robot.rpe_position_m, robot.rpe_rotation_deg, robot.drift_percent);
  return table + extra;
}

std::string Evaluation::Json() const {
  nlohmann::json j;
  j["dataset"] = dataset;
  j["estimate"] = estimate;
  j["scenario"] = scenario;
  nlohmann::json& r = j["robot"];
  r["rmse_position_m"] = robot.rmse_position_m;
  r["rmse_rotation_deg"] = robot.rmse_rotation_deg;
  r["ate_se3_m"] = robot.ate_se3_m;
  r["rpe_position_m"] = robot.rpe_position_m;
  r["rpe_rotation_deg"] = robot.rpe_rotation_deg;
  r["drift_percent"] = robot.drift_percent;
  r["coverage"] = robot.coverage;
  r["failed"] = robot.failed;
  r["distance_m"] = robot.distance_m;
  r["matched"] = robot.matched;
  return j.dump(2) + "\n";
}

}  // namespace mmvo
