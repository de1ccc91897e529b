// make_synthetic_estimate DATASET OUT [ROBOT_OFFSET_M [YAW_DRIFT_DEG_S]]: an estimate folder made
// from the dataset's ground truth with known errors, for trying `mmvo eval` and its report.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "tests/synthetic_estimate.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: make_synthetic_estimate DATASET OUT [ROBOT_OFFSET_M [YAW_DRIFT_DEG_S]]\n"
                 "  robot: ground truth + ROBOT_OFFSET_M along x after frame 0 (default 0.1) and\n"
                 "  a heading drift (default 0); movers as label id + 8 with other body axes;\n"
                 "  labels from gt/instance_0 on an 8-pixel grid, every 20th one wrong.\n");
    return 2;
  }
  mmvo::testing::SyntheticEstimateOptions options;
  if (argc > 3) options.robot_offset_m = std::atof(argv[3]);
  if (argc > 4) options.robot_yaw_drift_deg_s = std::atof(argv[4]);
  try {
    mmvo::testing::WriteSyntheticEstimate(argv[1], argv[2], options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
