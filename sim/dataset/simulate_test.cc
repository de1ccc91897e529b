// Dataset writing: byte-identical output for any thread count, nothing left behind on failure,
// the files of docs/formats.md, section 'Dataset folder', present and consistent.
#include "sim/dataset/simulate.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "mmvo/io/trajectory.h"
#include "sim/dataset/occupancy_map.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under a folder, relative path -> bytes.
std::map<std::string, std::string> Tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = Slurp(entry);
  }
  return files;
}

Scenario MovingScene() {
  Scenario s = testing::StraightCorridor(12.0, 2.4, 2.7, 1.0);
  s.robot.start_delay_s = 0;
  s.robot.path = {Vec2(1, 0), Vec2(9, 0)};
  testing::AddStaticBox(s, 4, Vec2(5, 0.4), Vec3(0.6, 0.5, 1.0), 0.3);
  s.movers[0].script.yaw_rate_rad_s = 0.8;
  s.camera.noise = true;
  s.camera.vignetting = 0.15;
  return s;
}

TEST(Simulate, SameBytesWithOneAndTwoThreads) {
  const fs::path a = fs::temp_directory_path() / "mmvo_det_1";
  const fs::path b = fs::temp_directory_path() / "mmvo_det_2";
  SimulateOptions options;
  options.max_frames = 4;
  options.threads = 1;
  Simulate(MovingScene(), a, options);
  options.threads = 2;
  Simulate(MovingScene(), b, options);
  const auto tree_a = Tree(a), tree_b = Tree(b);
  ASSERT_EQ(tree_a.size(), tree_b.size());
  EXPECT_GE(tree_a.size(), 4u * 4u + 10u);
  for (const auto& [name, bytes] : tree_a) {
    ASSERT_TRUE(tree_b.count(name)) << name << " missing with 2 threads";
    EXPECT_TRUE(bytes == tree_b.at(name)) << name << " differs between 1 and 2 threads";
  }
}

TEST(Simulate, WritesTheDatasetLayout) {
  const fs::path out = fs::temp_directory_path() / "mmvo_layout";
  SimulateOptions options;
  options.max_frames = 3;
  options.overview = true;
  const SimulateSummary summary = Simulate(MovingScene(), out, options);
  EXPECT_EQ(summary.frames, 3);
  EXPECT_TRUE(fs::exists(out / "overview.png"));
  for (const char* file : {"calib.txt", "times.txt", "poses.txt", "start_pose.tum", "scenario.yaml",
                           "orbslam2.yaml", "meta.json", "image_0/000002.png", "image_1/000002.png",
                           "gt/cam0.tum", "gt/base.tum", "gt/objects.yaml", "gt/objects/4.tum",
                           "gt/instance_0/000002.png", "gt/depth_0/000002.png"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  const mmvo::Trajectory cam = mmvo::ReadTum(out / "gt" / "cam0.tum");
  ASSERT_EQ(cam.size(), 3u);
  EXPECT_NEAR(cam[1].time_s, 1.0 / 30, 1e-6);
  // The resolved scenario reads back.
  EXPECT_NO_THROW(LoadScenario(out / "scenario.yaml"));
}

TEST(Simulate, WritesLidarScansOverTheFramesTimeSpan) {
  const fs::path out = fs::temp_directory_path() / "mmvo_lidar_layout";
  SimulateOptions options;
  options.max_frames = 3;  // 0.1 s at 30 frames/s: scans at 0, 25, 50 and 75 ms
  const SimulateSummary summary = Simulate(MovingScene(), out, options);
  EXPECT_EQ(summary.lidar_scans, 4);
  const YAML::Node header = YAML::LoadFile((out / "lidar" / "scan.yaml").string());
  EXPECT_NEAR(header["angle_min"].as<double>(), -135 * M_PI / 180, 1e-12);
  EXPECT_NEAR(header["angle_increment"].as<double>(), 0.25 * M_PI / 180, 1e-12);
  EXPECT_NEAR(header["time_increment"].as<double>(), 0.025 / 1440, 1e-15);
  EXPECT_EQ(header["beams"].as<int>(), 1081);
  auto lines = [](const fs::path& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      rows.emplace_back(std::istream_iterator<std::string>(fields),
                        std::istream_iterator<std::string>());
    }
    return rows;
  };
  const auto ranges = lines(out / "lidar" / "ranges.txt");
  const auto ids = lines(out / "gt" / "lidar" / "instance.txt");
  ASSERT_EQ(ranges.size(), 4u);
  ASSERT_EQ(ids.size(), 4u);
  ASSERT_EQ(lines(out / "lidar" / "times.txt").size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    ASSERT_EQ(ranges[k].size(), 1081u);
    ASSERT_EQ(ids[k].size(), 1081u);
    for (const std::string& r : ranges[k]) EXPECT_NO_THROW((void)std::stod(r)) << r;
  }
  EXPECT_EQ(mmvo::ReadTum(out / "gt" / "lidar" / "world_from_lidar.tum").size(), 4u);
}

TEST(Simulate, FailureLeavesNothingUnderTheOutputName) {
  Scenario s = MovingScene();
  s.movers[0].script.centre = Vec2(5, 1.1);  // inside the wall
  const fs::path out = fs::temp_directory_path() / "mmvo_failed";
  fs::remove_all(out);
  EXPECT_THROW(Simulate(s, out, SimulateOptions{}), ScenarioError);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".mmvo_failed.partial"), std::string::npos);
  }
}

TEST(OccupancyMap, FreeInsideOccupiedAtTheWallsUnknownBeyond) {
  // The 12 m x 2.4 m corridor of MovingScene: walls at y = +-1.2, ends at x = 0 and 12.
  Scenario s = MovingScene();
  const OccupancyMap map = RasteriseFloor(FrameSource(s, false).world().outline);
  EXPECT_NEAR(map.origin_x, -1.0, 1e-9);
  EXPECT_NEAR(map.origin_y, -2.2, 1e-9);
  EXPECT_EQ(map.cells.width, 280);  // (12 + 2) / 0.05
  EXPECT_EQ(map.cells.height, 88);  // (2.4 + 2) / 0.05
  auto cell = [&](double x, double y) {
    const int col = int((x - map.origin_x) / map.resolution_m);
    const int row = map.cells.height - 1 - int((y - map.origin_y) / map.resolution_m);
    return map.cells.at(col, row);
  };
  EXPECT_EQ(cell(6.0, 0.0), 254);  // free
  EXPECT_EQ(cell(6.0, 1.27), 0);   // just outside the wall at y = 1.2
  EXPECT_EQ(cell(6.0, 2.0), 205);  // unknown
}

TEST(Simulate, GtOnlyWritesPosesWithoutImages) {
  const fs::path out = fs::temp_directory_path() / "mmvo_gt_only";
  SimulateOptions options;
  options.gt_only = true;
  const SimulateSummary summary = Simulate(MovingScene(), out, options);
  EXPECT_EQ(summary.frames, FrameCount(MovingScene()));
  EXPECT_TRUE(fs::exists(out / "gt" / "cam0.tum"));
  EXPECT_FALSE(fs::exists(out / "image_0"));
}

TEST(Simulate, BadOptionsAreRejectedBeforeAnythingIsWritten) {
  SimulateOptions options;
  options.threads = -1;
  EXPECT_NE(options.Check(), "");
  const fs::path out = fs::temp_directory_path() / "mmvo_bad_options";
  fs::remove_all(out);
  EXPECT_THROW(Simulate(MovingScene(), out, options), std::invalid_argument);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sim
