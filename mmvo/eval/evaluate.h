// `mmvo eval DATASET ESTIMATE`: reads the ground truth of a dataset folder (DESIGN.md section 5)
// and an estimate folder (section 6) and computes the metrics of section 7. This first version
// evaluates the robot (gt/cam0.tum against cam0.tum); objects and segmentation follow (issue 3).
#pragma once

#include <filesystem>
#include <string>

#include "mmvo/eval/robot_metrics.h"

namespace mmvo {

struct EvaluationOptions {
  MatchOptions match;  // time association of estimate and ground truth
  std::string Check() const { return match.Check(); }
};

struct Evaluation {
  std::string dataset;   // folder evaluated
  std::string estimate;  // estimate folder
  std::string scenario;  // scenario name from the dataset's meta.json, if present
  TrajectoryMetrics robot;

  // Table I layout: rows position [m] / rotation [deg], one column per object ("FAILED" when
  // the run failed).
  std::string Table() const;
  // The machine summary: robot.{rmse_position_m, rmse_rotation_deg, ate_se3_m, rpe_position_m,
  // rpe_rotation_deg, drift_percent, coverage, failed, distance_m, matched}.
  std::string Json() const;
};

// Throws InputError naming the missing or malformed file (file and line).
Evaluation Evaluate(const std::filesystem::path& dataset, const std::filesystem::path& estimate,
                    const EvaluationOptions& options = {});

}  // namespace mmvo
