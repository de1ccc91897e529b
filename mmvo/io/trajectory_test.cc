#include "mmvo/io/trajectory.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mmvo/io/text_file.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Tum, RoundTripAndFormat) {
  Trajectory trajectory = {{0.0, PlanarPose(1, 2, 0.5, 0.3)},
                           {0.0333333, PlanarPose(-1, 0, 0, -2)}};
  const fs::path path = fs::temp_directory_path() / "mmvo_traj.tum";
  WriteTum(path, trajectory);
  const Trajectory back = ReadTum(path);
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(back[i].time_s, trajectory[i].time_s, 1e-6);
    EXPECT_TRUE(back[i].pose.isApprox(trajectory[i].pose, 1e-8));
  }
  // Single spaces, no trailing delimiter, 8 fields.
  std::istringstream lines(Slurp(path));
  std::string line;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.find("  "), std::string::npos);
    EXPECT_NE(line.back(), ' ');
    EXPECT_EQ(std::count(line.begin(), line.end(), ' '), 7);
  }
}

TEST(Tum, MalformedLineNamesFileAndLine) {
  const fs::path path = fs::temp_directory_path() / "mmvo_bad.tum";
  std::ofstream(path) << "0 0 0 0 0 0 0 1\n0 1 2\n";
  try {
    ReadTum(path);
    FAIL() << "no error for a short line";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mmvo_bad.tum:2"), std::string::npos) << e.what();
  }
}

TEST(Kitti, CalibHasNegativeFxBaseline) {
  StereoRig rig;
  const fs::path path = fs::temp_directory_path() / "mmvo_calib.txt";
  WriteKittiCalib(path, rig);
  std::istringstream in(Slurp(path));
  std::string name;
  double p[12];
  in >> name;
  for (double& v : p) in >> v;
  EXPECT_EQ(name, "P0:");
  EXPECT_DOUBLE_EQ(p[3], 0.0);
  in >> name;
  for (double& v : p) in >> v;
  EXPECT_EQ(name, "P1:");
  EXPECT_NEAR(p[3], -rig.left.fx * rig.baseline_m, 1e-9);
}

// calib.txt speaks the OpenCV/KITTI pixel convention (pixel centres at integers): the
// default rig's continuous principal point (336, 188), the centre of a 672 x 376 image, is
// written as (335.5, 187.5), and a KITTI file's (335.5, 187.5) is read back as (336, 188).
TEST(Kitti, CalibPrincipalPointIsInTheOpenCvConvention) {
  StereoRig rig;
  const fs::path path = fs::temp_directory_path() / "mmvo_calib_convention.txt";
  WriteKittiCalib(path, rig);
  const std::string text = Slurp(path);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "P0: 3.500000000000e+02 0.000000000000e+00 3.355000000000e+02 0.000000000000e+00 "
            "0.000000000000e+00 3.500000000000e+02 1.875000000000e+02 0.000000000000e+00 "
            "0.000000000000e+00 0.000000000000e+00 1.000000000000e+00 0.000000000000e+00");
  std::ofstream(path) << "P0: 350 0 335.5 0 0 350 187.5 0 0 0 1 0\n"
                      << "P1: 350 0 335.5 -42 0 350 187.5 0 0 0 1 0\n";
  const StereoRig read = ReadKittiCalib(path, 672, 376);
  EXPECT_EQ(read.left.cx, 336.0);
  EXPECT_EQ(read.left.cy, 188.0);
}

TEST(Kitti, PosesTimesAndCalibRoundTrip) {
  const fs::path dir = fs::temp_directory_path();
  const std::vector<Pose3> poses = {PlanarPose(0, 0, 0, 0), PlanarPose(1, 2, 0.3, 0.5)};
  WriteKittiPoses(dir / "mmvo_poses.txt", poses);
  const std::vector<Pose3> back = ReadKittiPoses(dir / "mmvo_poses.txt");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[1].isApprox(poses[1], 1e-8));
  WriteTimes(dir / "mmvo_times.txt", {0.0, 1.0 / 30, 2.0 / 30});
  EXPECT_NEAR(ReadTimes(dir / "mmvo_times.txt")[2], 2.0 / 30, 1e-6);
  StereoRig rig;
  rig.baseline_m = 0.12;
  WriteKittiCalib(dir / "mmvo_calib.txt", rig);
  const StereoRig read = ReadKittiCalib(dir / "mmvo_calib.txt", 672, 376);
  EXPECT_NEAR(read.baseline_m, 0.12, 1e-9);
  EXPECT_NEAR(read.left.fx, rig.left.fx, 1e-9);
  EXPECT_EQ(read.left.cx, rig.left.cx) << "exact: the half-pixel shift is exact in binary";
  EXPECT_EQ(read.left.cy, rig.left.cy);
}

TEST(Kitti, MalformedFilesNameFileAndLine) {
  const fs::path dir = fs::temp_directory_path();
  std::ofstream(dir / "mmvo_bad_poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n1 2 3\n";
  std::ofstream(dir / "mmvo_bad_times.txt") << "0.0\n0.5\n0.2\n";
  std::ofstream(dir / "mmvo_repeated_times.txt") << "0.0\n0.5\n0.5\n";
  std::ofstream(dir / "mmvo_bad_calib.txt") << "P0: 1 2 3\n";
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message([&] { ReadKittiPoses(dir / "mmvo_bad_poses.txt"); }).find("mmvo_bad_poses.txt:2"),
      std::string::npos);
  EXPECT_NE(message([&] { ReadTimes(dir / "mmvo_bad_times.txt"); }).find("mmvo_bad_times.txt:3"),
            std::string::npos);
  const std::string repeated = message([&] { ReadTimes(dir / "mmvo_repeated_times.txt"); });
  EXPECT_NE(repeated.find("mmvo_repeated_times.txt:3"), std::string::npos) << repeated;
  EXPECT_NE(repeated.find("repeats"), std::string::npos) << repeated;
  EXPECT_NE(message([&] {
              ReadKittiCalib(dir / "mmvo_bad_calib.txt", 1, 1);
            }).find("mmvo_bad_calib.txt:1"),
            std::string::npos);
}

TEST(FormatShortest, ReadsBackExactlyWithTheFewestDigits) {
  EXPECT_EQ(FormatShortest(0.1), "0.1");
  EXPECT_EQ(FormatShortest(30.0), "30");
  EXPECT_EQ(FormatShortest(-2.356194490192345), "-2.356194490192345");
  EXPECT_EQ(std::stod(FormatShortest(1.0 / 3.0)), 1.0 / 3.0);
}

}  // namespace
}  // namespace mmvo
