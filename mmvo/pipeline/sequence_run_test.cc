// run.json from a run's summary: the keys of docs/objects.md for the objects.
#include "mmvo/pipeline/sequence_run.h"

#include <gtest/gtest.h>

namespace mmvo {
namespace {

TEST(RunSummary, RunJsonSaysWhichObjectsGotNoTrajectoryAndWhy) {
  RunSummary summary;
  summary.mode = RunMode::kMulti;
  summary.objects[3].stats.tracked = 40;
  summary.objects_dropped[5] = {"max_live_objects", 120};
  summary.objects_dropped[7] = {"too_few_points", 300};
  const nlohmann::json json = summary.Json(RunOptions{}, "dataset");
  EXPECT_EQ(json["objects"]["3"]["tracked_frames"], 40);
  EXPECT_EQ(json["objects_dropped"]["5"]["reason"], "max_live_objects");
  EXPECT_EQ(json["objects_dropped"]["5"]["first_frame"], 120);
  EXPECT_EQ(json["objects_dropped"]["7"]["reason"], "too_few_points");
  EXPECT_EQ(json["objects_dropped"].size(), 2u);
  summary.objects_dropped.clear();
  EXPECT_TRUE(summary.Json(RunOptions{}, "dataset")["objects_dropped"].empty());
}

}  // namespace
}  // namespace mmvo
