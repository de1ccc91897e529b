#include "mmvo/eval/report.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mmvo/eval/svg_plot.h"
#include "mmvo/io/check_options.h"
#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/frame_files.h"
#include "mmvo/io/image.h"
#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

const char* kColours[] = {"#2ca02c", "#d62728", "#1f77b4", "#ff7f0e",
                          "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t n =
        (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    for (int s : {18, 12, 6, 0}) out += kAlphabet[(n >> s) & 63];
  }
  if (i < bytes.size()) {
    uint32_t n = uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= uint8_t(bytes[i + 1]) << 8;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void XY(const Trajectory& t, std::vector<double>& x, std::vector<double>& y) {
  for (const auto& p : t)
    x.push_back(p.pose.translation().x()), y.push_back(p.pose.translation().y());
}

// The dataset's occupancy map (map/map.pgm + map.yaml, ROS map_server) as a PNG data URI and
// its world rectangle; false when the dataset has none.
bool MapBackground(const fs::path& dataset, std::string& uri, double rect[4]) {
  std::ifstream yaml(dataset / "map" / "map.yaml");
  std::ifstream pgm(dataset / "map" / "map.pgm", std::ios::binary);
  if (!yaml || !pgm) return false;
  double resolution = 0, ox = 0, oy = 0;
  std::string line;
  while (std::getline(yaml, line)) {
    if (line.rfind("resolution:", 0) == 0) resolution = std::atof(line.c_str() + 11);
    if (line.rfind("origin:", 0) == 0) std::sscanf(line.c_str(), "origin: [%lf, %lf", &ox, &oy);
  }
  std::string magic;
  int width = 0, height = 0, max_value = 0;
  pgm >> magic >> width >> height >> max_value;
  pgm.get();
  if (magic != "P5" || width <= 0 || height <= 0 || max_value != 255 || resolution <= 0) {
    throw InputError((dataset / "map").string() + ": not a map_server map (P5 PGM + yaml)");
  }
  Image8 image(width, height);
  pgm.read(reinterpret_cast<char*>(image.pixels.data()), image.pixels.size());
  const fs::path png =
      fs::temp_directory_path() / ("mmvo_map_" + std::to_string(getpid()) + ".png");
  WritePng(png, image);
  uri = "data:image/png;base64," + Base64(Slurp(png));
  fs::remove(png);
  rect[0] = ox, rect[1] = oy, rect[2] = ox + width * resolution, rect[3] = oy + height * resolution;
  return true;
}

std::string TopDown(const fs::path& dataset, const EstimateFolder& estimate, const Evaluation& e) {
  SvgPlot plot(720, 520, "x [m] (world)", "y [m]");
  plot.SetEqualAspect(true);
  std::string map_uri;
  double rect[4];
  if (MapBackground(dataset, map_uri, rect)) {
    plot.SetBackground(map_uri, rect[0], rect[1], rect[2], rect[3]);
    plot.Extend({rect[0], rect[2]}, {rect[1], rect[3]});
  }
  std::vector<double> x, y;
  const Trajectory truth = ReadTum(dataset / "gt" / "cam0.tum");
  XY(truth, x, y);
  plot.AddLine(x, y, "#000", false, "robot, ground truth");
  if (!estimate.cam0.empty() && !truth.empty()) {
    // Drawn as evaluated: origin-aligned to the first ground-truth pose.
    const Pose3 world_from_estimate_world =
        truth.front().pose * estimate.cam0.front().pose.inverse();
    x.clear(), y.clear();
    for (const auto& p : estimate.cam0) {
      const Vec3 t = (world_from_estimate_world * p.pose).translation();
      x.push_back(t.x()), y.push_back(t.y());
    }
    plot.AddLine(x, y, "#000", true, "robot, estimate");
  }
  for (size_t k = 0; k < e.objects.size(); ++k) {
    const ObjectEvaluation& o = e.objects[k];
    const std::string colour = kColours[1 + k % 7];
    x.clear(), y.clear();
    XY(ReadTum(dataset / "gt" / "objects" / (std::to_string(o.gt_id) + ".tum")), x, y);
    plot.AddLine(x, y, colour, false, "object " + std::to_string(o.gt_id) + ", ground truth");
    const auto it = estimate.objects.find(o.label);
    if (it == estimate.objects.end()) continue;
    x.clear(), y.clear();
    XY(it->second, x, y);
    plot.AddLine(x, y, colour, true, "label " + std::to_string(o.label) + ", estimate");
  }
  return plot.Render();
}

std::string ErrorPlot(const fs::path& dataset, const EstimateFolder& estimate,
                      const Evaluation& e) {
  SvgPlot plot(720, 300, "time [s]", "position error [m]");
  const ErrorSeries robot =
      PositionErrorSeries(ReadTum(dataset / "gt" / "cam0.tum"), estimate.cam0, true);
  plot.AddLine(robot.time_s, robot.error_m, "#000", false, "robot (origin aligned)");
  for (size_t k = 0; k < e.objects.size(); ++k) {
    const ObjectEvaluation& o = e.objects[k];
    const auto it = estimate.objects.find(o.label);
    if (it == estimate.objects.end()) continue;
    const ErrorSeries s = PositionErrorSeries(
        ReadTum(dataset / "gt" / "objects" / (std::to_string(o.gt_id) + ".tum")), it->second,
        false);
    plot.AddLine(s.time_s, s.error_m, kColours[1 + k % 7], false,
                 "object " + std::to_string(o.gt_id));
  }
  return plot.Render();
}

// Colour of a label: green for the label matched to the static scene (or unmatched 0), the
// colour of its mover in the plots for matched labels, grey for false objects, black for no
// label.
std::string ColourOf(const Evaluation& e, int label) {
  if (label == LabelledFeature::kNoLabel) return "#000000";
  for (size_t k = 0; k < e.objects.size(); ++k) {
    if (e.objects[k].label == label) return kColours[1 + k % 7];
  }
  if (label == 0) return kColours[0];
  if (!e.segmentation) return "#7f7f7f";
  const auto it = e.segmentation->instance_of_label.find(label);
  return it != e.segmentation->instance_of_label.end() && it->second == 0 ? kColours[0] : "#7f7f7f";
}

std::string LabelledImage(const Evaluation& e, const fs::path& dataset, const fs::path& estimate,
                          int frame) {
  const fs::path image = dataset / "image_0" / FrameFileName(frame, ".png");
  if (!fs::exists(image) || !fs::exists(LabelPath(estimate, frame))) return "";
  std::string svg =
      "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 672 376\" width=\"672\">"
      "<image width=\"672\" height=\"376\" href=\"data:image/png;base64," +
      Base64(Slurp(image)) + "\"/>";
  for (const LabelledFeature& f : ReadLabels(LabelPath(estimate, frame))) {
    char circle[160];
    std::snprintf(circle, sizeof(circle), "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2\" fill=\"%s\"/>",
                  f.u, f.v, ColourOf(e, f.label).c_str());
    svg += circle;
  }
  return svg + "</svg><figcaption>frame " + std::to_string(frame) +
         ": features coloured by label (green = static, as in the plots for objects, grey = "
         "false objects, black = no label)</figcaption></figure>";
}

std::string Page(const Evaluation& e, const std::string& top, const std::string& errors,
                 const std::string& images) {
  return "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>mmvo eval: " + e.scenario +
         "</title><style>body{font-family:sans-serif;margin:24px;max-width:1000px}"
         "pre{background:#f6f6f6;padding:12px}figure{display:inline-block;margin:8px}"
         "</style></head><body><h1>mmvo eval: " +
         (e.scenario.empty() ? e.dataset : e.scenario) + "</h1><p>dataset <code>" + e.dataset +
         "</code>, estimate <code>" + e.estimate + "</code></p><h2>Table I</h2><pre>" + e.Table() +
         "</pre><h2>Top-down view</h2>" + top + "<h2>Position error over time</h2>" + errors +
         "<h2>Segmentation</h2>" +
         (e.segmentation ? "" : "<p>not evaluated (" + e.segmentation_not_evaluated + ")</p>") +
         images + "</body></html>\n";
}

}  // namespace

std::string ReportOptions::Check() const {
  return image_count >= 0 ? "" : "image_count must be >= 0";
}

void WriteReport(const Evaluation& e, const fs::path& dataset, const fs::path& estimate,
                 const fs::path& directory, const ReportOptions& options) {
  CheckOptions(options, "report options");
  const EstimateFolder folder = ReadEstimateFolder(estimate);
  std::string images;
  for (int k = 0; k < options.image_count && e.frames > 0; ++k) {
    const int frame = options.image_count > 1 ? k * (e.frames - 1) / (options.image_count - 1) : 0;
    images += LabelledImage(e, dataset, estimate, frame);
  }
  const std::string html =
      Page(e, TopDown(dataset, folder, e), ErrorPlot(dataset, folder, e), images);
  fs::create_directories(directory);
  const fs::path partial = directory / ".index.html.partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << html;
    out.flush();
    if (!out) throw std::runtime_error(partial.string() + ": write failed");
  }
  fs::rename(partial, directory / "index.html");
  // The figures beside the page, for `mmvo eval --table DIR...`.
  {
    std::ofstream out(directory / ".eval.json.partial");
    out << e.Json();
    out.flush();
    if (!out) throw std::runtime_error((directory / "eval.json").string() + ": write failed");
  }
  fs::rename(directory / ".eval.json.partial", directory / "eval.json");
}

}  // namespace mmvo
