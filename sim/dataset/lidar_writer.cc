#include "sim/dataset/lidar_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mmvo/io/text_file.h"

namespace sim {
namespace fs = std::filesystem;
namespace {

std::ofstream OpenFile(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return out;
}

// Ranges to 0.1 mm; REP 117's infinities as "inf" / "-inf" (what std::stod reads back).
void AppendRange(std::string* line, float r) {
  char text[32];
  if (std::isinf(r)) {
    std::snprintf(text, sizeof(text), "%s", r > 0 ? "inf" : "-inf");
  } else {
    std::snprintf(text, sizeof(text), "%.4f", double(r));
  }
  line->append(text);
}

std::string Header(const LidarModel& m, const Pose3& base_from_lidar) {
  const Vec3 t = base_from_lidar.translation();
  std::string out = "# ROS sensor_msgs/LaserScan fields of every scan (docs/formats.md)\n";
  out += "frame_id: laser\n";
  out += "angle_min: " + mmvo::FormatShortest(-m.fov_rad / 2) + "\n";
  out += "angle_max: " + mmvo::FormatShortest(m.fov_rad / 2) + "\n";
  out += "angle_increment: " + mmvo::FormatShortest(m.AngleIncrement()) + "\n";
  out += "time_increment: " + mmvo::FormatShortest(m.TimeIncrement()) + "\n";
  out += "scan_time: " + mmvo::FormatShortest(1.0 / m.rate_hz) + "\n";
  out += "range_min: " + mmvo::FormatShortest(m.range_min_m) + "\n";
  out += "range_max: " + mmvo::FormatShortest(m.range_max_m) + "\n";
  out += "beams: " + std::to_string(m.beams) + "\n";
  out += "base_from_lidar_xyz: [" + mmvo::FormatShortest(t.x()) + ", " +
         mmvo::FormatShortest(t.y()) + ", " + mmvo::FormatShortest(t.z()) + "]\n";
  return out;
}

}  // namespace

LidarWriter::LidarWriter(const fs::path& root, const LidarModel& model,
                         const Pose3& base_from_lidar)
    : root_(root) {
  fs::create_directories(root / "lidar");
  fs::create_directories(root / "gt" / "lidar");
  mmvo::WriteTextFile(root / "lidar" / "scan.yaml", Header(model, base_from_lidar));
  times_ = OpenFile(root / "lidar" / "times.txt");
  ranges_ = OpenFile(root / "lidar" / "ranges.txt");
  instance_ = OpenFile(root / "gt" / "lidar" / "instance.txt");
}

void LidarWriter::Add(const LidarScan& scan, const Pose3& world_from_lidar_first_beam) {
  char time[32];
  std::snprintf(time, sizeof(time), "%.9f\n", scan.time_s);
  times_ << time;
  std::string ranges, ids;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    if (i) ranges += ' ', ids += ' ';
    AppendRange(&ranges, scan.ranges[i]);
    ids += std::to_string(scan.instance[i] == LidarScan::kNoReturn ? -1 : int(scan.instance[i]));
  }
  ranges_ << ranges << '\n';
  instance_ << ids << '\n';
  poses_.push_back({scan.time_s, world_from_lidar_first_beam});
}

void LidarWriter::Finish() {
  for (std::ofstream* f : {&times_, &ranges_, &instance_}) {
    f->close();
    if (!*f)
      throw std::runtime_error("writing the lidar files under " + root_.string() + " failed");
  }
  mmvo::WriteTum(root_ / "gt" / "lidar" / "world_from_lidar.tum", poses_);
}

}  // namespace sim
