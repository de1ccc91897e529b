#include "mmvo/pipeline/run_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

std::filesystem::path WriteFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

std::string LoadError(const std::string& text) {
  RunOptions options;
  try {
    LoadRunOptions(WriteFile("mmvo_run_options.yaml", text), &options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunOptions, PrintedYamlLoadsBackToTheSameOptions) {
  RunOptions changed;
  changed.frontend.features.fast_threshold = 33;
  changed.odometry.pnp.seed = 77;
  changed.odometry.map.max_depth_m = 12.5;
  changed.tracking.focus.max_features = 42;
  changed.objects.track.face_centre_measure.gate_m = 0.3;
  const std::string yaml = RunOptionsYaml(changed);
  RunOptions loaded;
  LoadRunOptions(WriteFile("mmvo_round_trip.yaml", yaml), &loaded);
  EXPECT_EQ(RunOptionsYaml(loaded), yaml);
  EXPECT_EQ(loaded.frontend.features.fast_threshold, 33);
  EXPECT_EQ(loaded.odometry.pnp.seed, 77u);
  EXPECT_EQ(loaded.odometry.map.max_depth_m, 12.5);
  EXPECT_EQ(loaded.tracking.focus.max_features, 42);
  EXPECT_EQ(loaded.objects.track.face_centre_measure.gate_m, 0.3);
  EXPECT_EQ(RunOptionsJson(loaded)["odometry"]["map"]["max_depth_m"], 12.5);
}

TEST(RunOptions, ListsOfNumbersReadAndPrint) {
  RunOptions options;
  LoadRunOptions(WriteFile("mmvo_weights.yaml", "tracking:\n  vote:\n    weights: [1, 0.5]\n"),
                 &options);
  EXPECT_EQ(options.tracking.vote.weights, (std::vector<double>{1, 0.5}));
  EXPECT_THAT(RunOptionsYaml(options), ::testing::HasSubstr("weights: [1, 0.5]"));
  EXPECT_EQ(RunOptionsJson(options)["tracking"]["vote"]["weights"][1], 0.5);
}

TEST(RunOptions, NamesReadAndPrint) {
  RunOptions options;
  LoadRunOptions(WriteFile("mmvo_names.yaml",
                           "objects:\n  origin: surface_centroid\n  update: online\n  track:\n"
                           "    odometry:\n      min_inliers: 9\n"),
                 &options);
  EXPECT_EQ(options.objects.origin, "surface_centroid");
  EXPECT_EQ(options.objects.update, "online");
  EXPECT_EQ(options.objects.track.odometry.min_inliers, 9);
  const RunOptions defaults;
  EXPECT_EQ(options.odometry.min_inliers, defaults.odometry.min_inliers) << "the robot's";
  EXPECT_THAT(RunOptionsYaml(options), ::testing::HasSubstr("origin: surface_centroid"));
  EXPECT_EQ(RunOptionsJson(options)["objects"]["update"], "online");
  EXPECT_THAT(LoadError("objects:\n  origin: middle\n"),
              ::testing::HasSubstr(":2:3: key 'objects.origin': invalid options: objects.origin "
                                   "must be box_centre or surface_centroid"));
  EXPECT_THAT(LoadError("objects:\n  origin: [a]\n"),
              ::testing::HasSubstr(":2:11: key 'objects.origin': expected a name"));
}

TEST(RunOptions, SwitchesReadAndPrint) {
  RunOptions options;
  LoadRunOptions(WriteFile("mmvo_switch.yaml", "objects:\n  track:\n    on_floor: false\n"),
                 &options);
  EXPECT_FALSE(options.objects.track.on_floor);
  EXPECT_THAT(RunOptionsYaml(options), ::testing::HasSubstr("on_floor: false"));
  EXPECT_EQ(RunOptionsJson(options)["objects"]["track"]["on_floor"], false);
  RunOptions loaded;
  LoadRunOptions(WriteFile("mmvo_switch_back.yaml", RunOptionsYaml(options)), &loaded);
  EXPECT_EQ(RunOptionsYaml(loaded), RunOptionsYaml(options));
  EXPECT_THAT(LoadError("objects:\n  track:\n    on_floor: maybe\n"),
              ::testing::HasSubstr(":3:15: key 'objects.track.on_floor': expected true or false, "
                                   "got 'maybe'"));
}

TEST(RunOptions, PartialFileKeepsTheDefaults) {
  RunOptions options;
  LoadRunOptions(WriteFile("mmvo_partial.yaml", "odometry:\n  keyframe_interval: 3\n"), &options);
  EXPECT_EQ(options.odometry.keyframe_interval, 3);
  const RunOptions defaults;
  EXPECT_EQ(options.odometry.keyframe_min_matches, defaults.odometry.keyframe_min_matches);
}

TEST(RunOptions, ErrorsNameFileLineAndKey) {
  EXPECT_THAT(LoadError("odometry:\n  keyframe_intervall: 3\n"),
              ::testing::HasSubstr("mmvo_run_options.yaml:2:3: key 'odometry.keyframe_intervall': "
                                   "unknown option"));
  EXPECT_THAT(LoadError("frontend:\n  features:\n    fast_threshold: high\n"),
              ::testing::HasSubstr(":3:21: key 'frontend.features.fast_threshold': expected an "
                                   "integer, got 'high'"));
  EXPECT_THAT(LoadError("odometry:\n  pnp: [1, 2]\n"),
              ::testing::HasSubstr(":2:8: key 'odometry.pnp': expected a map of options"));
  EXPECT_THAT(LoadError("odometry:\n  pnp: 3\n"),
              ::testing::HasSubstr(":2:8: key 'odometry.pnp': expected a map of options"));
  EXPECT_THAT(LoadError("odometry:\n  min_inliers: [1]\n"),
              ::testing::HasSubstr(":2:16: key 'odometry.min_inliers': expected an integer, got a "
                                   "list"));
  EXPECT_THAT(
      LoadError("tracking:\n  vote:\n    weights: 1\n"),
      ::testing::HasSubstr(":3:14: key 'tracking.vote.weights': expected a list of numbers"));
  EXPECT_THAT(
      LoadError("tracking:\n  vote:\n    weights: [1, x]\n"),
      ::testing::HasSubstr(":3:18: key 'tracking.vote.weights': expected a number, got 'x'"));
  EXPECT_THAT(LoadError("tracking:\n  vote:\n    weights: [0.5, 1]\n"),
              ::testing::HasSubstr("key 'tracking.vote.weights': invalid options: tracking.vote: "
                                   "weights must not grow with age"));
  EXPECT_THAT(LoadError("odometry:\n  keyframe_interval: 0\n"),
              ::testing::HasSubstr(":2:3: key 'odometry.keyframe_interval': invalid options: "
                                   "odometry.keyframe_interval must be >= 1"));
  EXPECT_THAT(LoadError("odometry:\n  map:\n    window_keyframes: 1\n"),
              ::testing::HasSubstr(":3:5: key 'odometry.map.window_keyframes': invalid options"));
  EXPECT_THAT(LoadError("odometry:\n  [a, b]: 1\n"),
              ::testing::HasSubstr(":2:3: expected an option name as key"));
  EXPECT_THAT(LoadError("odometry: {\n"), ::testing::HasSubstr("mmvo_run_options.yaml:"));
  EXPECT_EQ(LoadError(""), "") << "an empty file changes nothing";
  RunOptions options;
  EXPECT_THROW(LoadRunOptions("/nonexistent/run.yaml", &options), InputError);
}

}  // namespace
}  // namespace mmvo
