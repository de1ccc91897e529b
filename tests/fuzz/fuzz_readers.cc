// One fuzz target per reader of outside input, chosen at compile time by MMVO_FUZZ_TARGET (the
// target's name; tests/fuzz/CMakeLists.txt builds one executable each).
#include <algorithm>
#include <iterator>
#include <string_view>

#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/image.h"
#include "mmvo/io/trajectory.h"
#include "mmvo/pipeline/run_options.h"
#include "mmvo/segmentation/correspondence.h"
#include "sim/scenario/scenario_yaml.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using Path = std::filesystem::path;
constexpr std::string_view kTarget = MMVO_FUZZ_TARGET;
constexpr std::string_view kTargets[] = {
    "tum",   "kitti_poses", "times",      "calib",           "png8",
    "png16", "labels",      "run_config", "correspondences", "scenario"};
static_assert(std::find(std::begin(kTargets), std::end(kTargets), kTarget) != std::end(kTargets),
              "unknown MMVO_FUZZ_TARGET");

void Read(const Path& path) {
  if constexpr (kTarget == "tum") {
    mmvo::ReadTum(path);
  } else if constexpr (kTarget == "kitti_poses") {
    mmvo::ReadKittiPoses(path);
  } else if constexpr (kTarget == "times") {
    mmvo::ReadTimes(path);
  } else if constexpr (kTarget == "calib") {
    mmvo::ReadKittiCalib(path, 672, 376);
  } else if constexpr (kTarget == "png8") {
    mmvo::ReadPng8(path);
  } else if constexpr (kTarget == "png16") {
    mmvo::ReadPng16(path);
  } else if constexpr (kTarget == "labels") {
    mmvo::ReadLabels(path);
  } else if constexpr (kTarget == "run_config") {
    mmvo::RunOptions options;
    mmvo::LoadRunOptions(path, &options);
  } else if constexpr (kTarget == "correspondences") {
    mmvo::ReadCorrespondences(path);
  } else if constexpr (kTarget == "scenario") {
    sim::LoadScenario(path);  // refuses with sim::ScenarioError (file:line:column)
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if constexpr (kTarget == "scenario") {
    return mmvo::fuzz::ReadInput<sim::ScenarioError>(data, size, "input.yaml", Read);
  } else {
    return mmvo::fuzz::ReadInput(data, size, "input", Read);
  }
}
