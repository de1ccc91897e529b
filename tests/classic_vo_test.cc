// Classic stereo VO end to end: simulate a static scenario, run `mmvo run --mode classic`'s
// library code on the written folder, and judge it with `mmvo eval`'s. Gate (label gate):
// shortened scenarios; paper (label paper): the whole of sequences I and II. The bounds are
// issue 4's acceptance: robot position RMSE <= 0.05 m, rotation RMSE <= 0.5 deg; and drift
// (final position error over distance) <= 0.5 %.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/core.hpp>

#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"
#include "tests/simulate_run_evaluate.h"

namespace mmvo {
namespace {

constexpr double kMaxPositionRmseM = 0.05;
constexpr double kMaxRotationRmseDeg = 0.5;
// Not in the issue: a regression guard that also bites on the short gate paths, where 0.05 m
// is far away (measured: 0.04 % and 0.06 % on the gates, 0.10 % and 0.26 % on I and II).
constexpr double kMaxDriftPercent = 0.5;

using Outcome = testing::EndToEnd;

Outcome SimulateRunEvaluate(const std::string& scenario_file, int frames) {
  return testing::SimulateRunEvaluate(scenario_file, frames, RunMode::kClassic, MMVO_TEST_OUTPUT);
}

void ExpectWithinBounds(const Outcome& o) {
  const TrajectoryMetrics& robot = o.evaluation.robot;
  EXPECT_FALSE(robot.failed);
  EXPECT_DOUBLE_EQ(robot.coverage, 1.0);
  EXPECT_TRUE(o.run.losses.empty())
      << o.run.losses.size() << " tracking losses, the first at frame "
      << (o.run.losses.empty() ? -1 : o.run.losses[0].frame);
  testing::ExpectRobotWithin(robot, kMaxPositionRmseM, kMaxRotationRmseDeg);
  EXPECT_LE(robot.drift_percent, kMaxDriftPercent)
      << "robot drift " << robot.drift_percent << " % of the distance exceeds the bound "
      << kMaxDriftPercent << " % by " << robot.drift_percent - kMaxDriftPercent << " %";
}

// 8.4 m with a left turn at a weakly textured (plaster) corner.
TEST(Gate, ShortenedSequenceOneWithItsTurn) {
  ExpectWithinBounds(SimulateRunEvaluate("tests/data/scenarios/gate_l_turn_static.yaml", -1));
}

// The first 15 s (6 m) of sequence II.
TEST(Gate, StartOfSequenceTwo) {
  ExpectWithinBounds(SimulateRunEvaluate("scenarios/paper/seq2_s_shaped_static.yaml", 450));
}

// Same estimate bytes whatever the number of OpenCV threads (FAST and the blur may use
// several; Ceres and USAC run on one), and run after run.
TEST(Gate, SameTrajectoryWithOneOrTwoOpenCvThreads) {
  const sim::Scenario scenario = sim::LoadScenario("tests/data/scenarios/gate_l_turn_static.yaml");
  const std::filesystem::path root = std::filesystem::path(MMVO_TEST_OUTPUT) / "threads";
  std::filesystem::create_directories(root);
  sim::SimulateOptions simulate;
  simulate.max_frames = 120;
  sim::Simulate(scenario, root / "dataset", simulate);
  const StereoSequence sequence(root / "dataset");
  auto run = [&](int threads, const char* name) {
    const int before = cv::getNumThreads();
    cv::setNumThreads(threads);
    RunRequest classic;
    classic.mode = RunMode::kClassic;
    RunSequence(sequence, root / name, RunOptions{}, classic);
    cv::setNumThreads(before);
    std::ifstream in(root / name / "cam0.tum");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string one = run(1, "one"), two = run(2, "two"), again = run(2, "again");
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one, two) << "cam0.tum differs between one and two OpenCV threads";
  EXPECT_EQ(two, again) << "cam0.tum differs between two identical runs";
}

TEST(Paper, SequenceOne) {
  ExpectWithinBounds(SimulateRunEvaluate("scenarios/paper/seq1_l_shaped_static.yaml", -1));
}

TEST(Paper, SequenceTwo) {
  ExpectWithinBounds(SimulateRunEvaluate("scenarios/paper/seq2_s_shaped_static.yaml", -1));
}

}  // namespace
}  // namespace mmvo
