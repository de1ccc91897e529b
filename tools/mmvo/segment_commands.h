// `mmvo segment` and `mmvo bench segmentation`: flags and the thin code that calls
// mmvo/segmentation and the benchmark in mmvo/bench.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace mmvo_cli {

struct SegmentFlags {
  std::string file;
  std::string method = "permutation";
};

struct BenchSegmentationFlags {
  std::vector<std::string> methods{"permutation", "sequential_ransac", "j_linkage", "t_linkage"};
  int seeds = 5;
  double depth_sigma_at_1m = 0.003;
  double lateral_sigma_at_1m = 0.0005;
  int timing_repeats = 9;
  std::vector<std::string> datasets;
  int pairs = 30;
  double observable_sigmas = 2;
  std::string json;
  bool per_case = false;
};

CLI::App* AddSegmentCommand(CLI::App& app, SegmentFlags& flags);
CLI::App* AddBenchSegmentationCommand(CLI::App& bench, BenchSegmentationFlags& flags);
int RunSegment(const SegmentFlags& flags);
int RunBenchSegmentation(const BenchSegmentationFlags& flags);

}  // namespace mmvo_cli
