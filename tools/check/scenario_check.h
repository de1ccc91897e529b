// `mmvo check`: a scenario with an `expect:` block as a test. The scenario is simulated, the
// pipeline runs on it and the judge evaluates it; each bound of the block is then compared with
// the figure it names in the evaluation's JSON. Sits above the simulator and the pipeline (the
// pipeline itself never sees the simulator: it takes the frames through StereoImages, and the
// judge reads the ground truth from the dataset folder).
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace mmvo_check {

// One figure a bound names (objects[*] gives one per mover) and how it fared.
struct BoundResult {
  std::string where;       // the bound's "file:line:column"
  std::string metric;      // the figure's path, objects[*] resolved ("objects[2].coverage")
  bool has_value = false;  // false: the evaluation has no figure (a missed mover, null)
  double value = 0;
  double max = 0, min = 0;  // the bound's limits (infinite when not given)
  bool passed = false;
  // How far inside its limits the figure lies (negative: by how much it misses them).
  double Margin() const;
  std::string Line() const;  // "PASS robot.rmse_position_m = 0.0019 (max 0.05, margin 0.048)"
};

// The figures of `evaluation` (eval --json) that `bound` names, judged. Throws
// std::invalid_argument naming the bound's line for a path eval does not write.
std::vector<BoundResult> JudgeBound(const nlohmann::json& evaluation,
                                    const sim::MetricBound& bound);

struct CheckResult {
  std::string scenario;  // its file
  std::vector<BoundResult> bounds;
  bool Passed() const;
  nlohmann::json Json() const;
};

struct CheckOptions {
  // Write the whole dataset (images too) and the estimate under keep/NAME/ and run the pipeline
  // on the folder, as mmvo run does; "": stream the rendered frames into the pipeline, with the
  // ground truth the judge reads in a temporary folder, removed after. Both give the same
  // figures.
  std::filesystem::path keep;
  int threads = 0;  // renderer threads (0: all cores)
  std::function<void(const std::string& stage, int done, int total)> progress;  // may be empty
};

// Simulates, runs and judges one scenario. Throws sim::ScenarioError or std::invalid_argument
// for bad input (no expect: block, a config file that does not read, an unknown metric).
CheckResult CheckScenario(const std::filesystem::path& scenario_file, const CheckOptions& options);

}  // namespace mmvo_check
