#include "mmvo/bench/segmentation_suite.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mmvo {
namespace {

SegmentationSuiteOptions Small() {
  SegmentationSuiteOptions o;
  o.methods = {"sequential_ransac"};
  o.seeds = 1;
  o.timing_repeats = 1;
  return o;
}

TEST(SegmentationSuite, ScoresEveryMethodOnEverySetAndReportsProgressAndTables) {
  SegmentationSuiteOptions o = Small();
  o.methods = {"sequential_ransac", "permutation"};
  o.per_case = true;
  std::string text;
  int progress_calls = 0, finished_tasks = 0;
  SegmentationSuiteCallbacks callbacks;
  callbacks.text = [&](const std::string& part) { text += part; };
  callbacks.progress = [&](const std::string& task, const std::string& unit, int done, int total) {
    EXPECT_EQ(unit, "cases");
    EXPECT_NE(task.find("synthetic"), std::string::npos) << task;
    ++progress_calls;
    finished_tasks += done == total;
  };
  const nlohmann::json json = RunSegmentationSuite(o, callbacks);
  EXPECT_EQ(finished_tasks, 2) << "one scoring task per method";
  EXPECT_EQ(progress_calls, 2 * 13) << "one call per synthetic case and method";
  for (const char* method : {"sequential_ransac", "permutation"}) {
    ASSERT_TRUE(json["methods"].contains(method)) << json.dump(1);
    ASSERT_TRUE(json["sets"]["synthetic"]["methods"].contains(method)) << json.dump(1);
    EXPECT_EQ(json["methods"][method]["cases"], 13);
    EXPECT_GT(json["methods"][method]["ms_1000_points"].get<double>(), 0);
    // One set: the overall figures are the set's.
    EXPECT_EQ(json["methods"][method]["mean_misclassification"],
              json["sets"]["synthetic"]["methods"][method]["mean_misclassification"]);
  }
  EXPECT_NE(text.find("synthetic: 13 cases"), std::string::npos) << text;
  EXPECT_NE(text.find("all 13 cases"), std::string::npos) << text;
  EXPECT_NE(text.find("motions_1/seed_1"), std::string::npos) << "per-case lines:\n" << text;
}

TEST(SegmentationSuite, RefusesInvalidOptions) {
  SegmentationSuiteOptions unknown = Small();
  unknown.methods = {"k_means"};
  EXPECT_THROW(RunSegmentationSuite(unknown), std::invalid_argument);
  SegmentationSuiteOptions none = Small();
  none.methods.clear();
  EXPECT_THROW(RunSegmentationSuite(none), std::invalid_argument);
  SegmentationSuiteOptions no_seeds = Small();
  no_seeds.seeds = 0;
  EXPECT_NE(no_seeds.Check(), "");
  SegmentationSuiteOptions bad_pairs = Small();
  bad_pairs.pairs.match.ratio = 2;
  EXPECT_NE(bad_pairs.Check().find("pairs: match: ratio"), std::string::npos) << bad_pairs.Check();
}

}  // namespace
}  // namespace mmvo
