#include "mmvo/eval/paper_table.h"

#include <cstdio>
#include <fstream>
#include <map>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

const PaperCell kFailed{true, 0, 0};

// Table I of the paper, by (scenario, mode).
const std::map<std::pair<std::string, std::string>, PaperRow>& Rows() {
  static const std::map<std::pair<std::string, std::string>, PaperRow> rows = {
      {{"seq1_l_shaped_static", "classic"},
       {"Sequence I (traditional): L-shaped, static background", {false, 0.1084, 1.1534}, {}}},
      {{"seq2_s_shaped_static", "classic"},
       {"Sequence II (traditional): S-shaped, static background", {false, 0.1021, 2.1034}, {}}},
      {{"seq3_l_shaped_one_box", "classic"},
       {"Sequence III (traditional): L-shaped, 1 moving object", kFailed, {kFailed}}},
      {{"seq3_l_shaped_one_box", "multi"},
       {"Sequence III (multi-motion): L-shaped, 1 moving object",
        {false, 0.1005, 1.5233},
        {{false, 0.0572, 2.8211}}}},
      {{"seq4_s_shaped_one_box", "classic"},
       {"Sequence IV (traditional): S-shaped, 1 moving object", kFailed, {kFailed}}},
      {{"seq4_s_shaped_one_box", "multi"},
       {"Sequence IV (multi-motion): S-shaped, 1 moving object",
        {false, 0.0585, 1.3554},
        {{false, 0.1123, 2.1547}}}},
      {{"seq5_forward_back_two_boxes", "multi"},
       {"Sequence V (multi-motion): 2 moving objects",
        {false, 0.0661, 1.1288},
        {{false, 0.0985, 2.3575}, {false, 0.0512, 1.7623}}}},
  };
  return rows;
}

nlohmann::json ReadEval(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open (a mmvo eval --json file)");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("robot") || !j["robot"].is_object()) {
    throw InputError(path.string() + ": not an mmvo eval JSON (no 'robot' object)");
  }
  return j;
}

std::string Number(double value, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

// "ours (paper)" for one figure.
std::string Cell(bool failed, double value, const std::optional<PaperCell>& paper, bool rotation) {
  const int decimals = rotation ? 2 : 4;
  std::string cell = failed ? "FAILED" : Number(value, decimals);
  if (paper) {
    const double theirs = rotation ? paper->rotation_deg : paper->position_m;
    cell += " (" + (paper->failed ? std::string("FAILED") : Number(theirs, decimals)) + ")";
  }
  return cell;
}

std::string Row(const std::string& name, const std::vector<std::string>& cells) {
  std::string row = "| " + name;
  for (const std::string& c : cells) row += " | " + c;
  return row + " |\n";
}

}  // namespace

std::optional<PaperRow> PaperFigures(const std::string& scenario, const std::string& mode) {
  const auto it = Rows().find({scenario, mode});
  if (it == Rows().end()) return std::nullopt;
  return it->second;
}

PaperTable MakePaperTable(const std::vector<std::filesystem::path>& runs) {
  PaperTable table;
  table.json = nlohmann::json::array();
  for (const auto& path : runs) {
    const nlohmann::json j = ReadEval(path);
    const std::string scenario = j.value("scenario", ""), mode = j.value("mode", "");
    const std::optional<PaperRow> paper = PaperFigures(scenario, mode);
    const nlohmann::json& robot = j["robot"];
    const nlohmann::json objects = j.value("objects", nlohmann::json::array());
    nlohmann::json entry = {{"scenario", scenario},
                            {"mode", mode},
                            {"eval", path.string()},
                            {"distance_m", robot.value("distance_m", 0.0)}};
    entry["robot"] = {{"rmse_position_m", robot.value("rmse_position_m", 0.0)},
                      {"rmse_rotation_deg", robot.value("rmse_rotation_deg", 0.0)},
                      {"failed", robot.value("failed", false)}};
    if (paper) {
      entry["paper"]["title"] = paper->title;
      entry["paper"]["robot"] = {{"rmse_position_m", paper->robot.position_m},
                                 {"rmse_rotation_deg", paper->robot.rotation_deg},
                                 {"failed", paper->robot.failed}};
    }
    std::vector<std::string> names = {"Robot"};
    std::vector<std::string> position = {
        Cell(robot.value("failed", false), robot.value("rmse_position_m", 0.0),
             paper ? std::optional(paper->robot) : std::nullopt, false)};
    std::vector<std::string> offset = {"-"};
    std::vector<std::string> rotation = {
        Cell(robot.value("failed", false), robot.value("rmse_rotation_deg", 0.0),
             paper ? std::optional(paper->robot) : std::nullopt, true)};
    entry["objects"] = nlohmann::json::array();
    for (size_t k = 0; k < objects.size(); ++k) {
      const nlohmann::json& o = objects[k];
      const bool missed = o.value("label", -1) < 0;
      const bool failed = missed || o.value("failed", false);
      std::optional<PaperCell> theirs;
      if (paper && k < paper->objects.size()) theirs = paper->objects[k];
      names.push_back("Object_" + std::to_string(k + 1) + " (mover " +
                      std::to_string(o.value("gt_id", 0)) + ")");
      position.push_back(missed ? "MISSED"
                                : Cell(failed, o.value("rmse_position_m", 0.0), theirs, false));
      offset.push_back(missed ? "MISSED" : Number(o.value("rmse_position_offset_m", 0.0), 4));
      rotation.push_back(missed ? "MISSED"
                                : Cell(failed, o.value("rmse_rotation_deg", 0.0), theirs, true));
      nlohmann::json object = {{"gt_id", o.value("gt_id", 0)},
                               {"label", o.value("label", -1)},
                               {"rmse_position_m", o.value("rmse_position_m", 0.0)},
                               {"rmse_position_offset_m", o.value("rmse_position_offset_m", 0.0)},
                               {"rmse_rotation_deg", o.value("rmse_rotation_deg", 0.0)},
                               {"coverage", o.value("coverage", 0.0)},
                               {"failed", failed}};
      if (theirs) {
        object["paper"] = {{"rmse_position_m", theirs->position_m},
                           {"rmse_rotation_deg", theirs->rotation_deg},
                           {"failed", theirs->failed}};
      }
      entry["objects"].push_back(object);
    }
    const std::string title = (paper ? paper->title : scenario + " (" + mode + ")") + ", " +
                              Number(robot.value("distance_m", 0.0), 1) + " m";
    table.markdown += "**" + title + "**\n\n";
    std::vector<std::string> separator(names.size(), "---");
    table.markdown += Row("", names) + Row("---", separator) + Row("Position [m]", position) +
                      Row("Offset position [m]", offset) + Row("Rotation [deg]", rotation) + "\n";
    table.json.push_back(entry);
  }
  return table;
}

}  // namespace mmvo
