#include "mmvo/io/trajectory.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

std::ofstream OpenForWriting(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
  out << std::setprecision(9);
  return out;
}

void Finish(std::ofstream& out, const std::filesystem::path& path) {
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

// Prints a double without trailing zeros and without "-0".
std::string Number(double value, int precision) {
  if (value == 0.0) value = 0.0;
  std::ostringstream s;
  s << std::setprecision(precision) << value;
  return s.str();
}

}  // namespace

void WriteTum(const std::filesystem::path& path, const Trajectory& trajectory) {
  std::ofstream out = OpenForWriting(path);
  for (const StampedPose& sp : trajectory) {
    const Vec3 t = sp.pose.translation();
    Quat q(sp.pose.linear());
    if (q.w() < 0) q.coeffs() *= -1;  // one canonical sign keeps files comparable
    out << std::fixed << std::setprecision(6) << sp.time_s << std::defaultfloat;
    for (double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()}) out << ' ' << Number(v, 9);
    out << '\n';
  }
  Finish(out, path);
}

Trajectory ReadTum(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  Trajectory trajectory;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double v[8];
    for (double& x : v) {
      if (!(fields >> x)) {
        throw InputError(path.string() + ":" + std::to_string(number) +
                         ": expected 8 numbers 't tx ty tz qx qy qz qw'");
      }
    }
    std::string extra;
    if (fields >> extra) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": more than 8 fields");
    }
    Quat q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw InputError(path.string() + ":" + std::to_string(number) +
                       ": quaternion is not unit (norm " + Number(q.norm(), 6) + ")");
    }
    trajectory.push_back({v[0], MakePose(q, Vec3(v[1], v[2], v[3]))});
  }
  return trajectory;
}

void WriteKittiPoses(const std::filesystem::path& path, const std::vector<Pose3>& poses) {
  std::ofstream out = OpenForWriting(path);
  for (const Pose3& pose : poses) {
    const Eigen::Matrix<double, 3, 4> m = pose.matrix().topRows<3>();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) out << (r || c ? " " : "") << Number(m(r, c), 9);
    }
    out << '\n';
  }
  Finish(out, path);
}

void WriteTimes(const std::filesystem::path& path, const std::vector<double>& times_s) {
  std::ofstream out = OpenForWriting(path);
  for (double t : times_s) out << std::scientific << std::setprecision(6) << t << '\n';
  Finish(out, path);
}

void WriteKittiCalib(const std::filesystem::path& path, const StereoRig& rig) {
  std::ofstream out = OpenForWriting(path);
  const PinholeCamera& c = rig.left;
  const double cx = c.cx - kContinuousFromOpenCvPx, cy = c.cy - kContinuousFromOpenCvPx;
  for (int i = 0; i < 2; ++i) {
    const double tx = i == 0 ? 0.0 : -c.fx * rig.baseline_m;
    out << 'P' << i << ':';
    for (double v : {c.fx, 0.0, cx, tx, 0.0, c.fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0}) {
      out << ' ' << std::scientific << std::setprecision(12) << v;
    }
    out << '\n';
  }
  Finish(out, path);
}

namespace {

[[noreturn]] void BadLine(const std::filesystem::path& path, int number, const std::string& what) {
  throw InputError(path.string() + ":" + std::to_string(number) + ": " + what);
}

std::ifstream OpenForReading(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  return in;
}

// Reads exactly n numbers from a line; false if there are fewer or more.
bool ReadNumbers(std::istringstream& fields, double* values, int n) {
  for (int i = 0; i < n; ++i) {
    if (!(fields >> values[i])) return false;
  }
  std::string extra;
  return !(fields >> extra);
}

}  // namespace

std::vector<Pose3> ReadKittiPoses(const std::filesystem::path& path) {
  std::ifstream in = OpenForReading(path);
  std::vector<Pose3> poses;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    double v[12];
    if (!ReadNumbers(fields, v, 12)) BadLine(path, number, "expected 12 numbers (3x4 row-major)");
    Mat3 r;
    r << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
    if ((r * r.transpose() - Mat3::Identity()).norm() > 1e-4 || r.determinant() < 0) {
      BadLine(path, number, "the 3x3 part is not a rotation");
    }
    poses.push_back(MakePose(r, Vec3(v[3], v[7], v[11])));
  }
  return poses;
}

std::vector<double> ReadTimes(const std::filesystem::path& path) {
  std::ifstream in = OpenForReading(path);
  std::vector<double> times;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    double t;
    if (!ReadNumbers(fields, &t, 1)) BadLine(path, number, "expected one time in seconds");
    if (!times.empty() && !(t > times.back())) {
      BadLine(path, number,
              t < times.back() ? "time goes backwards"
                               : "time repeats the line before (one time per frame)");
    }
    times.push_back(t);
  }
  return times;
}

StereoRig ReadKittiCalib(const std::filesystem::path& path, int image_width, int image_height) {
  std::ifstream in = OpenForReading(path);
  double p[2][12];
  bool found[2] = {false, false};
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string name;
    if (!(fields >> name) || (name != "P0:" && name != "P1:")) continue;  // P2, P3, Tr: unused
    const int k = name == "P0:" ? 0 : 1;
    if (!ReadNumbers(fields, p[k], 12))
      BadLine(path, number, "expected " + name + " and 12 numbers");
    found[k] = true;
  }
  if (!found[0] || !found[1]) throw InputError(path.string() + ": needs both P0: and P1:");
  if (std::abs(p[0][0] - p[1][0]) > 1e-6 || std::abs(p[0][2] - p[1][2]) > 1e-6 || !(p[0][0] > 0)) {
    throw InputError(path.string() + ": P0 and P1 are not a rectified pair (fx, cx differ)");
  }
  StereoRig rig;
  rig.left = PinholeCamera{image_width,
                           image_height,
                           p[0][0],
                           p[0][5],
                           p[0][2] + kContinuousFromOpenCvPx,
                           p[0][6] + kContinuousFromOpenCvPx};
  rig.baseline_m = -p[1][3] / p[1][0];
  return rig;
}

}  // namespace mmvo
