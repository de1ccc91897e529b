#include "tests/simulate_run_evaluate.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"

namespace mmvo::testing {

EndToEnd SimulateRunEvaluate(const std::string& scenario_file, int frames, RunMode mode,
                             const std::filesystem::path& output_root) {
  const sim::Scenario scenario = sim::LoadScenario(scenario_file);
  const std::filesystem::path root = output_root / scenario.name;
  const std::filesystem::path dataset = root.string() + "_dataset";
  const std::filesystem::path estimate = root.string() + "_estimate";
  std::filesystem::create_directories(output_root);
  sim::SimulateOptions simulate;
  simulate.max_frames = frames;
  sim::Simulate(scenario, dataset, simulate);
  EndToEnd outcome;
  RunRequest request;
  request.mode = mode;
  outcome.run = RunSequence(StereoSequence(dataset), estimate, RunOptions{}, request);
  outcome.evaluation = Evaluate(dataset, estimate);
  std::printf("%s", outcome.evaluation.Table().c_str());
  return outcome;
}

void ExpectRobotWithin(const TrajectoryMetrics& robot, double max_position_m,
                       double max_rotation_deg) {
  EXPECT_LE(robot.rmse_position_m, max_position_m)
      << "robot position RMSE " << robot.rmse_position_m << " m exceeds the bound "
      << max_position_m << " m by " << robot.rmse_position_m - max_position_m << " m";
  EXPECT_LE(robot.rmse_rotation_deg, max_rotation_deg)
      << "robot rotation RMSE " << robot.rmse_rotation_deg << " deg exceeds the bound "
      << max_rotation_deg << " deg by " << robot.rmse_rotation_deg - max_rotation_deg << " deg";
}

}  // namespace mmvo::testing
