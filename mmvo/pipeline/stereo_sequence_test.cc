#include "mmvo/pipeline/stereo_sequence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mmvo/io/frame_files.h"
#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

// A two-frame KITTI-style folder with blank 64 x 48 images.
std::filesystem::path MakeFolder(const std::string& name, bool with_start_pose,
                                 double baseline_m = 0.12) {
  const auto root = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(root);
  for (const char* camera : {"image_0", "image_1"}) {
    std::filesystem::create_directories(root / camera);
    for (int i = 0; i < 2; ++i) WritePng(root / camera / FrameFileName(i, ".png"), Image8(64, 48));
  }
  StereoRig rig;
  rig.left.width = 64, rig.left.height = 48, rig.left.cx = 32, rig.left.cy = 24;
  rig.baseline_m = baseline_m;
  WriteKittiCalib(root / "calib.txt", rig);
  WriteTimes(root / "times.txt", {0.0, 0.1});
  Pose3 start = Pose3::Identity();
  start.translation() = Vec3(1, 2, 0.5);
  if (with_start_pose) WriteTum(root / "start_pose.tum", {{0.0, start}});
  return root;
}

TEST(StereoSequence, ReadsCalibTimesImagesAndStartPose) {
  const StereoSequence sequence(MakeFolder("mmvo_sequence_ok", true));
  EXPECT_EQ(sequence.size(), 2);
  EXPECT_EQ(sequence.rig().left.width, 64);
  EXPECT_DOUBLE_EQ(sequence.rig().baseline_m, 0.12);
  EXPECT_DOUBLE_EQ(sequence.time_s(1), 0.1);
  ASSERT_TRUE(sequence.start_pose().has_value());
  EXPECT_TRUE(sequence.start_pose()->translation().isApprox(Vec3(1, 2, 0.5)));
  Image8 left, right;
  sequence.Load(1, &left, &right);
  EXPECT_EQ(right.height, 48);
  EXPECT_FALSE(StereoSequence(MakeFolder("mmvo_sequence_no_start", false)).start_pose());
}

TEST(StereoSequence, MissingOrWrongPartsAreInputErrors) {
  auto root = MakeFolder("mmvo_sequence_bad", false);
  std::filesystem::remove(root / "image_1" / "000001.png");
  EXPECT_THAT([&] { StereoSequence s(root); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("image_1/000001.png")));
  root = MakeFolder("mmvo_sequence_bad", false);
  WritePng(root / "image_0" / "000001.png", Image8(32, 48));
  Image8 left, right;
  EXPECT_THAT([&] { StereoSequence(root).Load(1, &left, &right); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("expected 64x48")));
  std::filesystem::remove(root / "calib.txt");
  EXPECT_THROW(StereoSequence{root}, InputError);
  EXPECT_THAT([] { StereoSequence s(MakeFolder("mmvo_sequence_bad", false, -0.12)); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("baseline > 0")));
  EXPECT_THROW(StereoSequence{"/nonexistent/folder"}, InputError);
}

// Images from elsewhere (mmvo check streams the renderer's): the folder gives the metadata only.
TEST(StereoSequence, ReadsTheMetadataOnlyForImagesOfAGivenSize) {
  const auto root = MakeFolder("mmvo_sequence_metadata", true);
  std::filesystem::remove_all(root / "image_0");
  std::filesystem::remove_all(root / "image_1");
  EXPECT_THROW(StereoSequence{root}, InputError);
  const StereoSequence sequence(root, ImageSize{64, 48});
  EXPECT_EQ(sequence.size(), 2);
  EXPECT_EQ(sequence.rig().left.height, 48);
  EXPECT_DOUBLE_EQ(sequence.rig().baseline_m, 0.12);
  EXPECT_TRUE(sequence.start_pose().has_value());
  EXPECT_THROW(StereoSequence(root, ImageSize{0, 48}), std::invalid_argument);
  std::filesystem::remove(root / "times.txt");
  EXPECT_THAT(
      [&] {
        StereoSequence s(root, ImageSize{64, 48});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("times.txt")));
}

// mmvo datasets of format_version 1 held the principal point half a pixel off the convention
// calib.txt is read in: they are refused; version 2 and folders of other tools are read.
TEST(StereoSequence, RefusesMmvoDatasetsWithTheOldCalibrationConvention) {
  const auto root = MakeFolder("mmvo_sequence_meta", false);
  std::ofstream(root / "meta.json") << R"({"format": "mmvo-dataset", "format_version": 1})";
  EXPECT_THAT([&] { StereoSequence s(root); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::AllOf(::testing::HasSubstr("meta.json: format_version 1"),
                                   ::testing::HasSubstr("simulate the dataset again"))));
  std::ofstream(root / "meta.json") << R"({"format": "mmvo-dataset", "format_version": 2})";
  EXPECT_EQ(StereoSequence(root).rig().left.cx, 32.0);
  std::ofstream(root / "meta.json") << R"({"format": "other-tool", "format_version": 1})";
  EXPECT_NO_THROW(StereoSequence{root});
}

}  // namespace
}  // namespace mmvo
