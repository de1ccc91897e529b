// `mmvo bench segmentation`: every segmentation method scored on the synthetic cases and on
// key-frame pairs of rendered datasets, with the time of one call on 1000 points; the tables
// the command prints and the JSON it writes.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mmvo/bench/keyframe_pairs.h"
#include "mmvo/bench/segmentation_benchmark.h"

namespace mmvo {

struct SegmentationSuiteOptions {
  // Methods to score, by their SegmenterNames() spelling.
  std::vector<std::string> methods{"permutation", "sequential_ransac", "j_linkage", "t_linkage"};
  int seeds = 5;                                // variants of every kind of synthetic case
  BenchmarkNoise noise;                         // noise of the synthetic cases [m at 1 m]
  int timing_repeats = 9;                       // calls timed on 1000 points (median)
  std::vector<std::filesystem::path> datasets;  // rendered datasets to take key-frame pairs of
  KeyframePairOptions pairs;                    // how those pairs are taken and labelled
  bool per_case = false;                        // also list every case's score in the text
  std::string Check() const;                    // empty when valid
};

struct SegmentationSuiteCallbacks {
  // Progress of one step: its name ("bench segmentation synthetic permutation"), its unit
  // ("cases", "pairs") and done of total. Optional.
  std::function<void(const std::string& task, const std::string& unit, int done, int total)>
      progress;
  // Receives the printable text as each part is ready (a set's table, the overall table).
  // Optional.
  std::function<void(const std::string& text)> text;
};

// The figures as JSON: sets.<set>.methods.<name>.{...} for "synthetic" and
// "rendered:<dataset folder name>", and methods.<name>.{...} and units over all cases (see
// SegmentationBenchmarkJson). Throws std::invalid_argument for invalid options and InputError
// for a bad dataset.
nlohmann::json RunSegmentationSuite(const SegmentationSuiteOptions& options,
                                    const SegmentationSuiteCallbacks& callbacks = {});

}  // namespace mmvo
