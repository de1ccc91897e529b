// The paper's Table I from eval JSON files: the paper's figures beside ours, FAILED and MISSED.
#include "mmvo/eval/paper_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

std::filesystem::path WriteEval(const std::string& name, const nlohmann::json& j) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << j.dump();
  return path;
}

nlohmann::json Sequence5(bool runner_missed) {
  return {{"scenario", "seq5_forward_back_two_boxes"},
          {"mode", "multi"},
          {"robot",
           {{"rmse_position_m", 0.0019},
            {"rmse_rotation_deg", 0.044},
            {"failed", false},
            {"distance_m", 9.0}}},
          {"objects",
           {{{"gt_id", 1},
             {"label", runner_missed ? -1 : 5},
             {"rmse_position_m", 0.5},
             {"rmse_position_offset_m", 0.12},
             {"rmse_rotation_deg", 30.0},
             {"failed", true}},
            {{"gt_id", 2},
             {"label", 1},
             {"rmse_position_m", 0.0432},
             {"rmse_position_offset_m", 0.0333},
             {"rmse_rotation_deg", 1.234},
             {"failed", false}}}}};
}

TEST(PaperTable, OursBesideThePapersFigures) {
  const PaperTable table = MakePaperTable({WriteEval("mmvo_paper_v.json", Sequence5(false))});
  EXPECT_THAT(table.markdown, ::testing::HasSubstr("Sequence V (multi-motion): 2 moving objects"));
  EXPECT_THAT(table.markdown, ::testing::HasSubstr("| Position [m] | 0.0019 (0.0661) | FAILED "
                                                   "(0.0985) | 0.0432 (0.0512) |"));
  EXPECT_THAT(table.markdown,
              ::testing::HasSubstr("| Offset position [m] | - | 0.1200 | 0.0333 |"));
  EXPECT_THAT(
      table.markdown,
      ::testing::HasSubstr("| Rotation [deg] | 0.04 (1.13) | FAILED (2.36) | 1.23 (1.76) |"));
  ASSERT_EQ(table.json.size(), 1u);
  EXPECT_EQ(table.json[0]["objects"][1]["paper"]["rmse_rotation_deg"], 1.7623);
  EXPECT_TRUE(table.json[0]["objects"][0]["failed"].get<bool>());
}

TEST(PaperTable, MissedMoversAndRowsThePaperDoesNotHave) {
  nlohmann::json v = Sequence5(true);
  EXPECT_THAT(
      MakePaperTable({WriteEval("mmvo_paper_missed.json", v)}).markdown,
      ::testing::HasSubstr("| Position [m] | 0.0019 (0.0661) | MISSED | 0.0432 (0.0512) |"));
  v["mode"] = "classic";  // the paper has no classic row for sequence V
  const PaperTable table = MakePaperTable({WriteEval("mmvo_paper_classic_v.json", v)});
  EXPECT_THAT(table.markdown, ::testing::HasSubstr("seq5_forward_back_two_boxes (classic), 9.0 m"));
  EXPECT_THAT(table.markdown, ::testing::HasSubstr("| 0.0019 | MISSED | 0.0432 |"));
  EXPECT_FALSE(table.json[0].contains("paper"));
  EXPECT_TRUE(PaperFigures("seq3_l_shaped_one_box", "classic")->robot.failed);
  EXPECT_FALSE(PaperFigures("seq1_l_shaped_static", "multi"));
}

TEST(PaperTable, BadFilesAreNamed) {
  EXPECT_THROW(MakePaperTable({"/nonexistent/eval.json"}), InputError);
  EXPECT_THAT(
      [] {
        try {
          MakePaperTable({WriteEval("mmvo_paper_bad.json", {{"frames", 3}})});
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      ::testing::HasSubstr("mmvo_paper_bad.json: not an mmvo eval JSON"));
}

}  // namespace
}  // namespace mmvo
