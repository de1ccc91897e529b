// `mmvo eval DATASET ESTIMATE`: reads the ground truth of a dataset folder and an estimate folder
// (docs/formats.md) and computes the metrics of docs/metrics.md:
// the robot (gt/cam0.tum against cam0.tum), the segmentation (labels/ against gt/instance_0/,
// when both are there), and every object whose label the segmentation matched to a ground-truth
// mover (objects/<label>.tum against gt/objects/<id>.tum).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mmvo/eval/apparent_motion.h"
#include "mmvo/eval/object_metrics.h"
#include "mmvo/eval/robot_metrics.h"
#include "mmvo/eval/segmentation_metrics.h"

namespace mmvo {

struct EvaluationOptions {
  MatchOptions match;               // time association of estimate and ground truth
  std::string objects = "objects";  // the estimate's folder of object trajectories
  ApparentMotionOptions detect;     // when a mover's motion shows: frames_to_detect counts
                                    // from then
  std::string Check() const {
    const std::string m = match.Check();
    return m.empty() ? detect.Check() : m;
  }
};

struct ObjectEvaluation {
  int gt_id = 0;
  int label = -1;  // -1 = no label matched (a missed mover)
  ObjectMetrics metrics;
};

struct Evaluation {
  std::string dataset;   // folder evaluated
  std::string estimate;  // estimate folder
  std::string scenario;  // scenario name from the dataset's meta.json, if present
  std::string mode;      // the estimate's run.json mode (multi, classic), if present
  TrajectoryMetrics robot;
  std::vector<ObjectEvaluation> objects;  // one per ground-truth mover, by id
  // Empty when the segmentation was not evaluated: no labelled feature fell on a frame with
  // ground-truth instances (e.g. an estimate without labels/); never a perfect score then.
  std::optional<SegmentationMetrics> segmentation;
  std::string segmentation_not_evaluated;  // why segmentation is empty, e.g. "no labels/"
  int frames = 0;                          // frames of the dataset
  int frames_with_labels = 0;  // frames with a labels/%06d.txt and a gt/instance_0 image
  // Per dataset frame: the movers with an instance pixel in its left image; -1 where the dataset
  // has no instance image for it (written --gt-only). For cost against movers in view.
  std::vector<int> movers_in_view;

  // Table I layout: rows position [m] / rotation [deg], a column for the robot and one per
  // mover ("FAILED" where the run failed), then the segmentation line ("not evaluated (why)"
  // without segmentation figures).
  std::string Table() const;
  // The machine summary (keys in docs/metrics.md); the segmentation's figures are null when it
  // was not evaluated.
  std::string Json() const;
};

// One Table-I style table for several runs: each path is a JSON file written by --json or a
// report folder (its eval.json). Throws InputError naming a missing or malformed file.
std::string CombinedTable(const std::vector<std::filesystem::path>& runs);

// Throws InputError naming the missing or malformed file (file and line).
Evaluation Evaluate(const std::filesystem::path& dataset, const std::filesystem::path& estimate,
                    const EvaluationOptions& options = {});

}  // namespace mmvo
