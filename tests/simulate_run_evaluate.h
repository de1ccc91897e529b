// End-to-end helper of the pipeline gates: simulate a scenario (or its first frames) into a
// folder, run the pipeline on the written dataset in one mode, and judge the estimate with
// `mmvo eval`'s library code; prints the evaluation table.
#pragma once

#include <filesystem>
#include <string>

#include "mmvo/eval/evaluate.h"
#include "mmvo/pipeline/sequence_run.h"

namespace mmvo::testing {

struct EndToEnd {
  Evaluation evaluation;
  RunSummary run;
};

// Writes OUTPUT_ROOT/<scenario name>_dataset and _estimate; frames -1 for all.
EndToEnd SimulateRunEvaluate(const std::string& scenario_file, int frames, RunMode mode,
                             const std::filesystem::path& output_root);

// gtest expectations: robot position and rotation RMSE within the bounds, with messages that
// say by how much a bound was exceeded.
void ExpectRobotWithin(const TrajectoryMetrics& robot, double max_position_m,
                       double max_rotation_deg);

}  // namespace mmvo::testing
