#include "sim/dataset/dataset_writer.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mmvo/io/text_file.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

std::string ObjectsYaml(const Scenario& scenario) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);  // 0.6, not 0.59999999999999998
  out << YAML::BeginMap << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const Mover& m : scenario.movers) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << m.id;
    out << YAML::Key << "name" << YAML::Value << m.name;
    out << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << m.size.x()
        << m.size.y() << m.size.z() << YAML::EndSeq;
    out << YAML::Key << "motion" << YAML::Value << NameOf(ScriptTypeNames(), m.script.type);
    out << YAML::Key << "start_s" << YAML::Value << m.script.start_s;
    out << YAML::Key << "end_s" << YAML::Value << std::min(m.script.end_s, scenario.duration_s);
    out << YAML::Key << "trajectory" << YAML::Value << ("objects/" + std::to_string(m.id) + ".tum");
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

// Settings in the layout of ORB-SLAM2's stereo examples (OpenCV FileStorage YAML), the
// principal point in OpenCV's pixel convention.
std::string OrbSlamSettings(const Scenario& scenario, const mmvo::StereoRig& rig) {
  const mmvo::PinholeCamera& c = rig.left;
  std::ostringstream s;
  s << std::setprecision(10) << "%YAML:1.0\n"
    << "Camera.fx: " << c.fx << "\nCamera.fy: " << c.fy
    << "\nCamera.cx: " << c.cx - mmvo::kContinuousFromOpenCvPx
    << "\nCamera.cy: " << c.cy - mmvo::kContinuousFromOpenCvPx
    << "\nCamera.k1: 0.0\nCamera.k2: 0.0\nCamera.p1: 0.0\n"
    << "Camera.p2: 0.0\nCamera.width: " << c.width << "\nCamera.height: " << c.height
    << "\nCamera.fps: " << scenario.camera.fps << "\nCamera.bf: " << c.fx * rig.baseline_m
    << "\nCamera.RGB: 1\nThDepth: 35.0\n"
    << "ORBextractor.nFeatures: 1200\nORBextractor.scaleFactor: 1.2\nORBextractor.nLevels: 8\n"
    << "ORBextractor.iniThFAST: 20\nORBextractor.minThFAST: 7\n";
  return s.str();
}

std::string MetaJson(const Scenario& scenario, const DatasetTrajectories& t, bool gt_only,
                     const Pose3& base_from_cam0) {
  nlohmann::json meta;
  meta["format"] = "mmvo-dataset";
  meta["format_version"] = 2;  // 2: calib.txt and orbslam2.yaml in the OpenCV pixel convention
  meta["scenario"] = scenario.name;
  meta["seed"] = scenario.seed;
  meta["frames"] = t.times_s.size();
  meta["fps"] = scenario.camera.fps;
  meta["images"] = !gt_only;
  meta["robot_path_length_m"] = t.path_length_m;
  meta["movers"] = scenario.movers.size();
  const Eigen::Matrix4d m = base_from_cam0.matrix();
  meta["base_from_cam0"] = std::vector<double>(m.data(), m.data() + 16);  // column-major
  return meta.dump(2) + "\n";
}

}  // namespace

void WriteDatasetFiles(const fs::path& root, const Scenario& scenario, const mmvo::StereoRig& rig,
                       const Pose3& base_from_cam0, const DatasetTrajectories& t, bool gt_only) {
  mmvo::WriteKittiCalib(root / "calib.txt", rig);
  mmvo::WriteTimes(root / "times.txt", t.times_s);
  // KITTI poses: left camera of frame i in the frame of the left camera at frame 0.
  std::vector<Pose3> cam0_0_from_cam0_i;
  const Pose3 cam0_0_from_world = t.world_from_cam0.front().pose.inverse();
  for (const auto& sp : t.world_from_cam0)
    cam0_0_from_cam0_i.push_back(cam0_0_from_world * sp.pose);
  mmvo::WriteKittiPoses(root / "poses.txt", cam0_0_from_cam0_i);
  // The start pose is what a user of a real robot would know (where it was put down); the
  // pipeline may read it to express its estimate in the world frame.
  mmvo::WriteTum(root / "start_pose.tum", {t.world_from_cam0.front()});
  mmvo::WriteTum(root / "gt" / "cam0.tum", t.world_from_cam0);
  mmvo::WriteTum(root / "gt" / "base.tum", t.world_from_base);
  for (size_t k = 0; k < scenario.movers.size(); ++k) {
    mmvo::WriteTum(root / "gt" / "objects" / (std::to_string(scenario.movers[k].id) + ".tum"),
                   t.world_from_objects[k]);
  }
  mmvo::WriteTextFile(root / "gt" / "objects.yaml", ObjectsYaml(scenario));
  mmvo::WriteTextFile(root / "scenario.yaml", ScenarioToYaml(scenario));
  mmvo::WriteTextFile(root / "orbslam2.yaml", OrbSlamSettings(scenario, rig));
  mmvo::WriteTextFile(root / "meta.json", MetaJson(scenario, t, gt_only, base_from_cam0));
}

}  // namespace sim
