// Evaluation::Table and Evaluation::Json: the human and machine summaries.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mmvo/eval/evaluate.h"
#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

std::string Cell(bool failed, double value) {
  if (failed) return "FAILED";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", value);
  return buffer;
}

std::string Row(const char* name, const std::vector<std::string>& cells) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "  %-16s", name);
  std::string row = buffer;
  for (const std::string& c : cells) {
    std::snprintf(buffer, sizeof(buffer), "%-12s", c.c_str());
    row += buffer;
  }
  return row + "\n";
}

nlohmann::json ReadRun(const std::filesystem::path& run) {
  const std::filesystem::path file = std::filesystem::is_directory(run) ? run / "eval.json" : run;
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open (a --json file or a --report folder)");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("robot")) {
    throw InputError(file.string() + ": not an mmvo eval JSON (no 'robot' key)");
  }
  return j;
}

std::string JsonCell(const nlohmann::json& m, const char* key) {
  return Cell(m.value("failed", false), m.value(key, 0.0));
}

std::string NotEvaluated(const std::string& because) {
  return "  segmentation: not evaluated" + (because.empty() ? "" : " (" + because + ")") + "\n";
}

// The segmentation line of a run's JSON: its figures, "not evaluated" when they are null, and
// nothing for a JSON without a segmentation object.
std::string JsonSegmentationLine(const nlohmann::json& j) {
  if (!j.contains("segmentation") || !j["segmentation"].is_object()) return "";
  const nlohmann::json& s = j["segmentation"];
  if (!s.contains("misclassification") || !s["misclassification"].is_number()) {
    return NotEvaluated(s.contains("not_evaluated") && s["not_evaluated"].is_string()
                            ? s["not_evaluated"].get<std::string>()
                            : "");
  }
  auto count = [&](const char* key) {
    return s.contains(key) && s[key].is_number() ? std::to_string(s[key].get<int>()) : "?";
  };
  char line[256];
  std::snprintf(line, sizeof(line),
                "  segmentation: %.2f %% misclassified, %s ID switches, %s false, %s missed "
                "objects\n",
                100 * s["misclassification"].get<double>(), count("id_switches").c_str(),
                count("false_objects").c_str(), count("missed_objects").c_str());
  return line;
}

}  // namespace

std::string CombinedTable(const std::vector<std::filesystem::path>& runs) {
  std::string table;
  for (const auto& run : runs) {
    const nlohmann::json j = ReadRun(run);
    const nlohmann::json& robot = j["robot"];
    char line[512];
    std::snprintf(line, sizeof(line), "%s (%.0f m)\n", j.value("scenario", run.string()).c_str(),
                  robot.value("distance_m", 0.0));
    table += line;
    std::vector<std::string> names = {"Robot"};
    std::vector<std::string> position = {JsonCell(robot, "rmse_position_m")};
    std::vector<std::string> rotation = {JsonCell(robot, "rmse_rotation_deg")};
    for (const auto& o : j.value("objects", nlohmann::json::array())) {
      names.push_back("Object_" + std::to_string(o.value("gt_id", 0)));
      const bool missed = o.value("label", -1) < 0;
      position.push_back(missed ? "MISSED" : JsonCell(o, "rmse_position_m"));
      rotation.push_back(missed ? "MISSED" : JsonCell(o, "rmse_rotation_deg"));
    }
    table += Row("Objects", names) + Row("Position [m]", position) +
             Row("Rotation [deg]", rotation) + JsonSegmentationLine(j);
  }
  return table;
}

std::string Evaluation::Table() const {
  char line[512];
  std::snprintf(line, sizeof(line), "%s: robot path %.2f m, robot coverage %.1f %%\n",
                scenario.empty() ? dataset.c_str() : scenario.c_str(), robot.distance_m,
                100 * robot.coverage);
  std::string table = line;
  std::vector<std::string> names = {"Robot"},
                           position = {Cell(robot.failed, robot.rmse_position_m)},
                           rotation = {Cell(robot.failed, robot.rmse_rotation_deg)};
  for (const ObjectEvaluation& o : objects) {
    names.push_back("Object_" + std::to_string(o.gt_id));
    const bool failed = o.metrics.failed;
    position.push_back(o.label < 0 ? "MISSED" : Cell(failed, o.metrics.rmse_position_m));
    rotation.push_back(o.label < 0 ? "MISSED" : Cell(failed, o.metrics.rmse_rotation_deg));
  }
  table += Row("Objects", names) + Row("Position [m]", position) + Row("Rotation [deg]", rotation);
  std::snprintf(line, sizeof(line),
                "  robot: ATE SE(3) %.4f m, RPE %.4f m / %.4f deg per frame, drift %.2f %%\n",
                robot.ate_se3_m, robot.rpe_position_m, robot.rpe_rotation_deg, robot.drift_percent);
  table += line;
  for (const ObjectEvaluation& o : objects) {
    if (o.label < 0) continue;
    const ObjectMetrics& m = o.metrics;
    std::snprintf(line, sizeof(line),
                  "  Object_%d (label %d): offset position %.4f m, motion error %.4f m / %.4f "
                  "deg, coverage %.1f %% (%.1f %% after detection)\n",
                  o.gt_id, o.label, m.rmse_position_offset_m, m.motion_error_position_m,
                  m.motion_error_rotation_deg, 100 * m.coverage, 100 * m.coverage_after_detection);
    table += line;
  }
  if (!segmentation) return table + NotEvaluated(segmentation_not_evaluated);
  const SegmentationMetrics& s = *segmentation;
  std::snprintf(line, sizeof(line),
                "  segmentation: %.2f %% misclassified of %d features in %d labelled frames "
                "(%.2f %% of features without a label), %d ID switches, %d false, %d missed "
                "objects\n",
                100 * s.misclassification, s.features, frames_with_labels,
                100 * s.UnlabelledShare(), s.id_switches, s.false_objects, s.missed_objects);
  return table + line;
}

std::string Evaluation::Json() const {
  nlohmann::json j;
  j["dataset"] = dataset;
  j["estimate"] = estimate;
  j["scenario"] = scenario;
  j["mode"] = mode;
  j["frames"] = frames;
  j["frames_with_labels"] = frames_with_labels;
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
  j["objects"] = nlohmann::json::array();
  for (const ObjectEvaluation& o : objects) {
    nlohmann::json object;
    object["gt_id"] = o.gt_id;
    object["label"] = o.label;
    object["rmse_position_m"] = o.metrics.rmse_position_m;
    object["rmse_position_offset_m"] = o.metrics.rmse_position_offset_m;
    object["best_offset_m"] = {o.metrics.best_offset_m.x(), o.metrics.best_offset_m.y(),
                               o.metrics.best_offset_m.z()};
    object["rmse_rotation_deg"] = o.metrics.rmse_rotation_deg;
    object["motion_error_position_m"] = o.metrics.motion_error_position_m;
    object["motion_error_rotation_deg"] = o.metrics.motion_error_rotation_deg;
    object["coverage"] = o.metrics.coverage;
    object["coverage_after_detection"] = o.metrics.coverage_after_detection;
    object["failed"] = o.metrics.failed;
    j["objects"].push_back(object);
  }
  j["movers_in_view"] = nlohmann::json::array();
  for (const int count : movers_in_view) {
    j["movers_in_view"].push_back(count < 0 ? nlohmann::json(nullptr) : nlohmann::json(count));
  }
  nlohmann::json& s = j["segmentation"];
  if (!segmentation) {
    // The same keys, null: no figure rather than a perfect one.
    for (const char* key :
         {"misclassification", "id_switches", "false_objects", "missed_objects", "features",
          "unlabelled_share", "frames_to_detect", "frames_to_detect_from_visible"}) {
      s[key] = nullptr;
    }
    s["not_evaluated"] = segmentation_not_evaluated;
    return j.dump(2) + "\n";
  }
  s["misclassification"] = segmentation->misclassification;
  s["id_switches"] = segmentation->id_switches;
  s["false_objects"] = segmentation->false_objects;
  s["missed_objects"] = segmentation->missed_objects;
  s["features"] = segmentation->features;
  s["unlabelled_share"] = segmentation->UnlabelledShare();
  for (const auto& [key, counts] :
       {std::pair{"frames_to_detect", &segmentation->frames_to_detect},
        std::pair{"frames_to_detect_from_visible", &segmentation->frames_to_detect_from_visible}}) {
    nlohmann::json& detect = s[key];
    detect = nlohmann::json::object();
    for (const auto& [id, frames_to] : *counts) detect[std::to_string(id)] = frames_to;
  }
  s["not_evaluated"] = nullptr;
  return j.dump(2) + "\n";
}

}  // namespace mmvo
