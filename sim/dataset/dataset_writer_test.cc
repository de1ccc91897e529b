// The dataset's text files, written for a tiny hand-made dataset and compared line by line with
// what docs/formats.md says they hold. calib.txt and the principal point of orbslam2.yaml are
// left to mmvo/io's tests (their convention is being changed separately).
#include "sim/dataset/dataset_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/dataset/lidar_writer.h"
#include "sim/dataset/occupancy_map.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

namespace fs = std::filesystem;
using mmvo::MakePose;
using mmvo::Mat3;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path FreshFolder(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / name;
  fs::remove_all(root);
  fs::create_directories(root / "gt" / "objects");
  return root;
}

// A quarter turn about z, exact in binary (no cos(pi/2) = 6e-17).
Mat3 QuarterTurn() {
  Mat3 r;
  r << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return r;
}

// Three frames at 30 fps: the camera 0.5 m along x, then back and 1 m along y with a quarter
// turn; the base 0.45 m below it; one box (id 4) standing still.
struct TinyDataset {
  Scenario scenario;
  mmvo::StereoRig rig;
  Pose3 base_from_cam0 = Pose3::Identity();
  DatasetTrajectories trajectories;
};

TinyDataset MakeTiny() {
  TinyDataset d;
  d.scenario = testing::StraightCorridor();
  d.scenario.name = "tiny";
  d.scenario.seed = 7;
  testing::AddStaticBox(d.scenario, 4, Vec2(3, 0.5), Vec3(0.6, 0.5, 1.0), 0.0);
  d.rig.left.fx = d.rig.left.fy = 350;
  d.rig.left.width = 672, d.rig.left.height = 376;
  d.rig.baseline_m = 0.12;
  d.base_from_cam0 = MakePose(Mat3::Identity(), Vec3(0, 0, 0.45));
  const Pose3 cam[3] = {MakePose(Mat3::Identity(), Vec3(1, 2, 0.45)),
                        MakePose(Mat3::Identity(), Vec3(1.5, 2, 0.45)),
                        MakePose(QuarterTurn(), Vec3(1, 3, 0.45))};
  for (int i = 0; i < 3; ++i) {
    const double t = i / 30.0;
    d.trajectories.times_s.push_back(t);
    d.trajectories.world_from_cam0.push_back({t, cam[i]});
    d.trajectories.world_from_base.push_back({t, cam[i] * d.base_from_cam0.inverse()});
  }
  d.trajectories.world_from_objects = {{{0.0, MakePose(Mat3::Identity(), Vec3(3, 0.5, 0.5))},
                                        {2 / 30.0, MakePose(Mat3::Identity(), Vec3(3, 0.5, 0.5))}}};
  d.trajectories.path_length_m = 1.25;
  return d;
}

TEST(DatasetWriter, TimesPosesAndTumFilesHoldTheHandComputedLines) {
  const TinyDataset d = MakeTiny();
  const fs::path root = FreshFolder("mmvo_dataset_writer_test");
  WriteDatasetFiles(root, d.scenario, d.rig, d.base_from_cam0, d.trajectories, false);

  // times.txt: KITTI's scientific notation, 6 decimals.
  EXPECT_EQ(Slurp(root / "times.txt"), "0.000000e+00\n3.333333e-02\n6.666667e-02\n");
  // poses.txt: cam0_0_from_cam0_i, 3x4 row-major.
  EXPECT_EQ(Slurp(root / "poses.txt"),
            "1 0 0 0 0 1 0 0 0 0 1 0\n"
            "1 0 0 0.5 0 1 0 0 0 0 1 0\n"
            "0 -1 0 0 1 0 0 1 0 0 1 0\n");
  // TUM: t (6 decimals) tx ty tz qx qy qz qw, the quarter turn as (0, 0, sqrt(1/2), sqrt(1/2)).
  const std::string cam0 =
      "0.000000 1 2 0.45 0 0 0 1\n"
      "0.033333 1.5 2 0.45 0 0 0 1\n"
      "0.066667 1 3 0.45 0 0 0.707106781 0.707106781\n";
  EXPECT_EQ(Slurp(root / "gt" / "cam0.tum"), cam0);
  EXPECT_EQ(Slurp(root / "start_pose.tum"), "0.000000 1 2 0.45 0 0 0 1\n");
  EXPECT_EQ(Slurp(root / "gt" / "base.tum"),
            "0.000000 1 2 0 0 0 0 1\n"
            "0.033333 1.5 2 0 0 0 0 1\n"
            "0.066667 1 3 0 0 0 0.707106781 0.707106781\n");
  EXPECT_EQ(Slurp(root / "gt" / "objects" / "4.tum"),
            "0.000000 3 0.5 0.5 0 0 0 1\n"
            "0.066667 3 0.5 0.5 0 0 0 1\n");
}

TEST(DatasetWriter, ObjectListSettingsAndMetadata) {
  const TinyDataset d = MakeTiny();
  const fs::path root = FreshFolder("mmvo_dataset_writer_meta_test");
  WriteDatasetFiles(root, d.scenario, d.rig, d.base_from_cam0, d.trajectories, true);

  // end_s is cut to the scenario's duration (1 s of StraightCorridor).
  EXPECT_EQ(Slurp(root / "gt" / "objects.yaml"),
            "objects:\n"
            "  - id: 4\n"
            "    name: box4\n"
            "    size: [0.6, 0.5, 1]\n"
            "    motion: rotate\n"
            "    start_s: 0\n"
            "    end_s: 1\n"
            "    trajectory: objects/4.tum\n");

  // orbslam2.yaml, the principal point in OpenCV's convention (the continuous 336, 188 less
  // half a pixel).
  std::istringstream settings(Slurp(root / "orbslam2.yaml"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(settings, line);) lines.push_back(line);
  const std::vector<std::string> expected = {"%YAML:1.0",
                                             "Camera.fx: 350",
                                             "Camera.fy: 350",
                                             "Camera.cx: 335.5",
                                             "Camera.cy: 187.5",
                                             "Camera.k1: 0.0",
                                             "Camera.k2: 0.0",
                                             "Camera.p1: 0.0",
                                             "Camera.p2: 0.0",
                                             "Camera.width: 672",
                                             "Camera.height: 376",
                                             "Camera.fps: 30",
                                             "Camera.bf: 42",  // fx * baseline [px m]
                                             "Camera.RGB: 1",
                                             "ThDepth: 35.0",
                                             "ORBextractor.nFeatures: 1200",
                                             "ORBextractor.scaleFactor: 1.2",
                                             "ORBextractor.nLevels: 8",
                                             "ORBextractor.iniThFAST: 20",
                                             "ORBextractor.minThFAST: 7"};
  EXPECT_EQ(lines, expected);

  const nlohmann::json meta = nlohmann::json::parse(Slurp(root / "meta.json"));
  EXPECT_EQ(meta["format"], "mmvo-dataset");
  EXPECT_EQ(meta["format_version"], 2);
  EXPECT_EQ(meta["scenario"], "tiny");
  EXPECT_EQ(meta["seed"], 7);
  EXPECT_EQ(meta["frames"], 3);
  EXPECT_EQ(meta["images"], false) << "written with gt_only";
  EXPECT_EQ(meta["robot_path_length_m"], 1.25);
  EXPECT_EQ(meta["movers"], 1);
  // Column-major 4x4: the translation (0, 0, 0.45) in elements 12..14.
  const std::vector<double> m = meta["base_from_cam0"];
  const std::vector<double> identity_up = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.45, 1};
  EXPECT_EQ(m, identity_up);

  // scenario.yaml: the scenario as the loader reads it back.
  EXPECT_EQ(Slurp(root / "scenario.yaml"), ScenarioToYaml(d.scenario));
}

// A 3-beam half turn (beams at -90, 0 and +90 deg) sweeping in 0.04 s.
LidarModel ThreeBeams() {
  LidarModel m;
  m.beams = 3;
  m.fov_rad = M_PI;
  m.rate_hz = 40;
  m.sweep_s = 0.04;
  m.range_min_m = 0.1;
  m.range_max_m = 30;
  return m;
}

TEST(LidarWriter, HeaderScansInstancesAndPoses) {
  const fs::path root = FreshFolder("mmvo_lidar_writer_test");
  const LidarModel model = ThreeBeams();
  {
    LidarWriter writer(root, model, MakePose(Mat3::Identity(), Vec3(0.15, 0, 0.3)));
    const float inf = std::numeric_limits<float>::infinity();
    writer.Add({0, 0.0, {2.5f, 1.23456f, inf}, {0, 7, LidarScan::kNoReturn}},
               MakePose(Mat3::Identity(), Vec3(1, 2, 0.3)));
    writer.Add({1, 0.025, {-inf, 0.1f, 29.99996f}, {LidarScan::kNoReturn, 0, 12}},
               MakePose(QuarterTurn(), Vec3(1, 2.5, 0.3)));
    EXPECT_EQ(writer.scans(), 2);
    writer.Finish();
  }
  // The header: angles of the half turn, the time between beams is sweep_s / 4 (a quarter
  // turn of the mirror), checked apart as it is not exact in binary.
  const std::string header = Slurp(root / "lidar" / "scan.yaml");
  const std::string time_line = "time_increment: ";
  const size_t at = header.find(time_line);
  ASSERT_NE(at, std::string::npos) << header;
  const size_t end = header.find('\n', at);
  EXPECT_NEAR(std::stod(header.substr(at + time_line.size())), 0.01, 1e-17);
  EXPECT_EQ(header.substr(0, at) + header.substr(end + 1),
            "# ROS sensor_msgs/LaserScan fields of every scan (docs/formats.md)\n"
            "frame_id: laser\n"
            "angle_min: -1.5707963267948966\n"
            "angle_max: 1.5707963267948966\n"
            "angle_increment: 1.5707963267948966\n"
            "scan_time: 0.025\n"
            "range_min: 0.1\n"
            "range_max: 30\n"
            "beams: 3\n"
            "base_from_lidar_xyz: [0.15, 0, 0.3]\n");
  EXPECT_EQ(Slurp(root / "lidar" / "times.txt"), "0.000000000\n0.025000000\n");
  // Ranges to 0.1 mm, REP 117 infinities spelled as std::stod reads them.
  EXPECT_EQ(Slurp(root / "lidar" / "ranges.txt"),
            "2.5000 1.2346 inf\n"
            "-inf 0.1000 30.0000\n");
  EXPECT_EQ(Slurp(root / "gt" / "lidar" / "instance.txt"), "0 7 -1\n-1 0 12\n");
  EXPECT_EQ(Slurp(root / "gt" / "lidar" / "world_from_lidar.tum"),
            "0.000000 1 2 0.3 0 0 0 1\n"
            "0.025000 1 2.5 0.3 0 0 0.707106781 0.707106781\n");
}

// The floor of a 2 m x 1 m room at cells of 0.5 m with a 0.5 m margin: 6 x 4 cells, the two
// middle rows free in the middle four columns, the margin cells (centres 0.25 m from the
// outline) occupied by a wall band of 0.3 m.
TEST(OccupancyMap, SmallRoomCellByCellAndItsFiles) {
  FloorOutline room;
  room.loops = {{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)}};
  OccupancyMapOptions options;
  options.resolution_m = 0.5;
  options.margin_m = 0.5;
  options.wall_thickness_m = 0.3;
  const OccupancyMap map = RasteriseFloor(room, options);
  ASSERT_EQ(map.cells.width, 6);
  ASSERT_EQ(map.cells.height, 4);
  EXPECT_EQ(map.origin_x, -0.5);
  EXPECT_EQ(map.origin_y, -0.5);
  // Corner cells are 0.25 * sqrt(2) = 0.354 m from the outline: beyond the band, unknown.
  const std::vector<uint8_t> expected = {
      205, 0,   0,   0,   0,   205,  // row 0: the top, y in [1, 1.5]
      0,   254, 254, 254, 254, 0,    //
      0,   254, 254, 254, 254, 0,    //
      205, 0,   0,   0,   0,   205,  // row 3: y in [-0.5, 0]
  };
  EXPECT_EQ(map.cells.pixels, expected);

  const fs::path folder = FreshFolder("mmvo_occupancy_map_test") / "map";
  WriteOccupancyMap(folder, map);
  EXPECT_EQ(Slurp(folder / "map.yaml"),
            "image: map.pgm\nresolution: 0.5\norigin: [-0.5, -0.5, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(Slurp(folder / "map.pgm"),
            "P5\n6 4\n255\n" + std::string(expected.begin(), expected.end()));
}

TEST(OccupancyMap, InvalidOptionsAreRejectedWithTheField) {
  FloorOutline room;
  room.loops = {{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)}};
  EXPECT_EQ(OccupancyMapOptions{}.Check(), "");
  auto rejected = [&](const OccupancyMapOptions& o, const std::string& field) {
    EXPECT_NE(o.Check().find(field), std::string::npos) << o.Check();
    try {
      RasteriseFloor(room, o);
      ADD_FAILURE() << "no error for bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "occupancy map options: " + o.Check());
    }
  };
  for (double bad : {0.0, -0.05, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    OccupancyMapOptions o;
    o.resolution_m = bad;
    rejected(o, "resolution_m");
  }
  for (double bad : {-0.1, std::numeric_limits<double>::quiet_NaN()}) {
    OccupancyMapOptions o;
    o.margin_m = bad;
    rejected(o, "margin_m");
    o = OccupancyMapOptions{};
    o.wall_thickness_m = bad;
    rejected(o, "wall_thickness_m");
  }
}

}  // namespace
}  // namespace sim
