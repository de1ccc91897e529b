#include "mmvo/io/trajectory.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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

}  // namespace
}  // namespace mmvo
