// Gates on the motion segmentation (label gate, in CI).
// - Synthetic: the permutation-preference method on the benchmark's synthetic cases (3 seeds of
//   every kind) must meet issue 5's acceptance at realistic stereo noise: mean
//   misclassification at most 2 %, the right number of motions in at least 95 % of the cases,
//   and no worse on average than any baseline (sequential RANSAC, J-Linkage, T-Linkage).
// - Rendered: key-frame pairs of the first 240 frames of paper sequence V (simulated here):
//   no worse than any baseline, and a regression bound of 3 % (1.99 % when it was set).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "mmvo/bench/keyframe_pairs.h"
#include "mmvo/bench/segmentation_benchmark.h"
#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"

namespace mmvo {
namespace {

// Every method scored on the cases, the table printed for the log.
std::map<std::string, MethodScore> ScoreAll(const std::vector<SegmentationCase>& cases) {
  std::map<std::string, MethodScore> score;
  std::vector<MethodScore> table;
  for (const std::string& name : SegmenterNames()) {
    score[name] = ScoreMethod(*MakeSegmenter(name), cases);
    table.push_back(score[name]);
  }
  std::printf("%s", SegmentationBenchmarkTable(table).c_str());
  return score;
}

// Every method but the permutation one is a baseline.
void ExpectNoWorseThanTheBaselines(const std::map<std::string, MethodScore>& score) {
  const MethodScore& p = score.at("permutation");
  ASSERT_GE(score.size(), 4u) << "sequential RANSAC, J-Linkage and T-Linkage expected";
  for (const auto& [baseline, baseline_score] : score) {
    if (baseline == "permutation") continue;
    EXPECT_LE(p.mean_misclassification, baseline_score.mean_misclassification)
        << "worse than " << baseline << " by "
        << p.mean_misclassification - baseline_score.mean_misclassification << " points";
  }
}

TEST(SegmentationGate, PermutationMeetsTheAcceptanceOnSyntheticCases) {
  const std::vector<SegmentationCase> cases = SyntheticSegmentationCases(3, {});
  std::map<std::string, MethodScore> score = ScoreAll(cases);
  const MethodScore& p = score["permutation"];
  EXPECT_LE(p.mean_misclassification, 2.0)
      << "mean misclassification exceeds 2 % by " << p.mean_misclassification - 2.0 << " points";
  EXPECT_GE(p.right_count_share, 0.95)
      << "right motion count in only " << 100 * p.right_count_share << " % of the cases";
  ExpectNoWorseThanTheBaselines(score);
}

TEST(SegmentationGate, PermutationOnRenderedKeyframePairsOfSequenceV) {
  const sim::Scenario scenario =
      sim::LoadScenario("scenarios/paper/seq5_forward_back_two_boxes.yaml");
  const std::filesystem::path dataset = std::filesystem::path(MMVO_TEST_OUTPUT) / "seq5_240";
  std::filesystem::create_directories(dataset.parent_path());
  sim::SimulateOptions simulate;
  simulate.max_frames = 240;
  sim::Simulate(scenario, dataset, simulate);
  KeyframePairOptions pairs;
  pairs.pairs = 20;
  const std::vector<SegmentationCase> cases = KeyframePairCases(dataset, pairs);
  std::map<std::string, MethodScore> score = ScoreAll(cases);
  const MethodScore& p = score["permutation"];
  EXPECT_LE(p.mean_misclassification, 3.0)
      << "mean misclassification exceeds 3 % by " << p.mean_misclassification - 3.0 << " points";
  ExpectNoWorseThanTheBaselines(score);
}

}  // namespace
}  // namespace mmvo
