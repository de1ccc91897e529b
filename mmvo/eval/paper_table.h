// The paper's Table I regenerated from `mmvo eval --json` files: for each run (a sequence in one
// mode), the robot's and every mover's position and rotation RMSE beside the paper's own
// figures, FAILED where the run failed by the judge's rule (docs/metrics.md). The paper's
// figures are those of its real robot (Zhao, Luo, Zhang, Table I), keyed by the scenario names
// of scenarios/paper/ and the mode (its "traditional" rows are our classic mode).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mmvo {

struct PaperCell {
  bool failed = false;
  double position_m = 0, rotation_deg = 0;
};

struct PaperRow {
  std::string title;               // e.g. "Sequence III (multi-motion): L-shaped, 1 moving object"
  PaperCell robot;                 // the paper's robot figures
  std::vector<PaperCell> objects;  // the paper's Object_1, Object_2 (in scenario order)
};

// The paper's row for a scenario and mode (multi, classic), if it has one.
std::optional<PaperRow> PaperFigures(const std::string& scenario, const std::string& mode);

// The table: Markdown (one block per run, in the order given) and its JSON twin. Each run is a
// `mmvo eval --json` file. Throws InputError naming a missing or malformed file.
struct PaperTable {
  std::string markdown;
  nlohmann::json json;
};
PaperTable MakePaperTable(const std::vector<std::filesystem::path>& runs);

}  // namespace mmvo
