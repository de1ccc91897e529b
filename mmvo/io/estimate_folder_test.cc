#include "mmvo/io/estimate_folder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

TEST(EstimateFolder, LabelsRoundTripAndObjectsByLabel) {
  const fs::path root = fs::temp_directory_path() / "mmvo_estimate";
  fs::remove_all(root);
  fs::create_directories(root / "labels");
  fs::create_directories(root / "objects");
  const std::vector<LabelledFeature> features = {{10.5, 20.25, 0}, {100, 200, 3}};
  WriteLabels(LabelPath(root, 7), features);
  const auto back = ReadLabels(root / "labels" / "000007.txt");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].v, 20.25);
  EXPECT_EQ(back[1].label, 3);
  WriteTum(root / "cam0.tum", {{0.0, Pose3::Identity()}});
  WriteTum(root / "objects" / "3.tum", {{0.0, Pose3::Identity()}, {0.1, Pose3::Identity()}});
  const EstimateFolder folder = ReadEstimateFolder(root);
  EXPECT_EQ(folder.cam0.size(), 1u);
  ASSERT_EQ(folder.objects.count(3), 1u);
  EXPECT_EQ(folder.objects.at(3).size(), 2u);
}

TEST(EstimateFolder, BadLabelLinesAndObjectNamesAreErrors) {
  const fs::path root = fs::temp_directory_path() / "mmvo_estimate_bad";
  fs::remove_all(root);
  fs::create_directories(root / "objects");
  std::ofstream(root / "labels.txt") << "# comment\n1 2 0\n1 2 -1\n";
  const std::vector<LabelledFeature> read = ReadLabels(root / "labels.txt");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[1].label, LabelledFeature::kNoLabel) << "-1: a feature without a label";
  std::ofstream(root / "labels.txt") << "# comment\n1 2 0\n1 2 -2\n";
  try {
    ReadLabels(root / "labels.txt");
    FAIL() << "no error for a label below -1";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("labels.txt:3"), std::string::npos) << e.what();
  }
  std::ofstream(root / "objects" / "car.tum") << "0 0 0 0 0 0 0 1\n";
  EXPECT_THROW(ReadEstimateFolder(root), InputError);
}

}  // namespace
}  // namespace mmvo
