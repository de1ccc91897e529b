// The evaluation report: SVG plots with known coordinates, and the self-contained page.
#include "mmvo/eval/report.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "mmvo/eval/svg_plot.h"
#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/frame_files.h"
#include "mmvo/io/image.h"
#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

size_t Count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// 206 x 206 px: a 110 x 110 px box inside the 48 px margins. Data x in [0, 10], y in [0, 20]
// are padded by 5 % to [-0.5, 10.5] x [-1, 21]: 10 px per unit along x, 5 px along y, the
// point (0, 0) at pixel (48 + 0.5 * 10, 206 - 48 - 1 * 5) = (53, 153).
TEST(SvgPlot, PolylineTicksAndLegendAtTheirPixels) {
  SvgPlot plot(206, 206, "time [s]", "error [m]");
  plot.AddLine({0, 5, 10}, {0, 10, 20}, "#123456", true, "robot");
  const std::string svg = plot.Render();
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"206\" height=\"206\" "
                      "font-family=\"sans-serif\" font-size=\"11\">",
                      0),
            0u)
      << svg;
  EXPECT_TRUE(Has(svg, "<rect x=\"48\" y=\"48\" width=\"110\" height=\"110\" fill=\"#fff\""));
  EXPECT_TRUE(Has(svg,
                  "<polyline fill=\"none\" stroke=\"#123456\" stroke-width=\"1.5\" "
                  "stroke-dasharray=\"5,3\" points=\"53.0,153.0 103.0,103.0 153.0,53.0 \"/>"))
      << svg;
  // Ticks: every 2 along x (span 11 / 6 = 1.8, rounded up to 2), every 5 along y (22 / 6).
  EXPECT_TRUE(Has(svg, "<text x=\"53.0\" y=\"172\" text-anchor=\"middle\">0</text>")) << svg;
  EXPECT_TRUE(Has(svg, "<text x=\"73.0\" y=\"172\" text-anchor=\"middle\">2</text>")) << svg;
  EXPECT_TRUE(Has(svg, "<text x=\"153.0\" y=\"172\" text-anchor=\"middle\">10</text>")) << svg;
  EXPECT_EQ(Count(svg, "text-anchor=\"middle\">"), 6u + 1u) << "x ticks 0..10 and the x label";
  EXPECT_TRUE(Has(svg, "<text x=\"44\" y=\"132.0\" text-anchor=\"end\">5</text>")) << svg;
  EXPECT_EQ(Count(svg, "text-anchor=\"end\">"), 5u) << "y ticks 0, 5, 10, 15, 20";
  // Axis labels, and the legend's sample line and text in the top-left corner.
  EXPECT_TRUE(Has(svg, "text-anchor=\"middle\">time [s]</text>"));
  EXPECT_TRUE(Has(svg, "transform=\"rotate(-90 12 103)\">error [m]</text>"));
  EXPECT_TRUE(Has(svg,
                  "<line x1=\"56\" y1=\"58\" x2=\"76\" y2=\"58\" stroke=\"#123456\" "
                  "stroke-width=\"2\" stroke-dasharray=\"5,3\"/>"))
      << svg;
  EXPECT_TRUE(Has(svg, "<text x=\"80\" y=\"62\">robot</text>"));
  EXPECT_EQ(svg.substr(svg.size() - 6), "</svg>");
}

// Equal aspect: 110 x 55 px for x in [-0.5, 10.5] (0.1 m/px) and y in [-0.1, 2.1] (0.04 m/px):
// y is widened around its centre 1 to 0.1 m/px, [-1.75, 3.75].
TEST(SvgPlot, EqualAspectWidensTheTighterAxisAndPlacesTheBackground) {
  SvgPlot plot(206, 151, "x [m]", "y [m]");
  plot.SetEqualAspect(true);
  plot.SetBackground("data:image/png;base64,AAAA", 0, 0, 10, 2);
  plot.AddLine({0, 10}, {0, 2}, "#000", false, "path");
  const std::string svg = plot.Render();
  EXPECT_TRUE(Has(svg, "points=\"53.0,85.5 153.0,65.5 \"/>")) << svg;
  EXPECT_FALSE(Has(svg, "stroke-dasharray")) << "a solid line";
  EXPECT_TRUE(Has(svg,
                  "<clipPath id=\"plotbox\"><rect x=\"48\" y=\"48\" width=\"110\" "
                  "height=\"55\"/></clipPath>"))
      << svg;
  EXPECT_TRUE(Has(svg,
                  "<image clip-path=\"url(#plotbox)\" preserveAspectRatio=\"none\" "
                  "x=\"53.0\" y=\"65.5\" width=\"100.0\" height=\"20.0\" opacity=\"0.6\" "
                  "href=\"data:image/png;base64,AAAA\"/>"))
      << svg;
}

TEST(SvgPlot, InvalidInputIsRejected) {
  EXPECT_THROW(SvgPlot(96, 200, "x", "y"), std::invalid_argument) << "no box inside the margins";
  EXPECT_THROW(SvgPlot(200, 0, "x", "y"), std::invalid_argument);
  SvgPlot plot(200, 200, "x", "y");
  EXPECT_THROW(plot.AddLine({0, 1, 2}, {0, 1}, "#000", false, "short"), std::invalid_argument);
  EXPECT_THROW(
      plot.AddLine({0, std::numeric_limits<double>::quiet_NaN()}, {0, 1}, "#000", false, "nan"),
      std::invalid_argument);
  EXPECT_THROW(plot.Extend({0}, {std::numeric_limits<double>::infinity()}), std::invalid_argument);
  // Nothing drawn: the unit square, and no polyline.
  EXPECT_FALSE(Has(plot.Render(), "<polyline"));
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A dataset of 10 frames (40 x 30 px): the robot driving along x, mover 5 standing on the
// right half of every image, a map, left images; the estimate is the truth with the mover as
// label 3 and two labelled features per frame.
struct ReportFolders {
  fs::path dataset, estimate, report;
};

ReportFolders MakeReportFolders(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / name;
  fs::remove_all(root);
  ReportFolders f{root / "dataset", root / "estimate", root / "report"};
  for (const char* folder : {"gt/instance_0", "gt/objects", "image_0", "map"}) {
    fs::create_directories(f.dataset / folder);
  }
  fs::create_directories(f.estimate / "objects");
  fs::create_directories(f.estimate / "labels");
  Image16 instance(40, 30, 0);
  for (int y = 0; y < 30; ++y) {
    for (int x = 20; x < 40; ++x) instance.at(x, y) = 5;
  }
  Trajectory robot, object;
  for (int i = 0; i < 10; ++i) {
    robot.push_back({i / 30.0, PlanarPose(0.1 * i, 0, 0.45, 0)});
    object.push_back({i / 30.0, PlanarPose(3, 0, 0.5, 0)});
    WritePng(f.dataset / "gt" / "instance_0" / FrameFileName(i, ".png"), instance);
    WritePng(f.dataset / "image_0" / FrameFileName(i, ".png"), Image8(40, 30, 128));
    WriteLabels(LabelPath(f.estimate, i), {{10.5, 15.5, 0}, {30.5, 15.5, 3}});
  }
  WriteTum(f.dataset / "gt" / "cam0.tum", robot);
  WriteTum(f.dataset / "gt" / "objects" / "5.tum", object);
  WriteTum(f.estimate / "cam0.tum", robot);
  WriteTum(f.estimate / "objects" / "3.tum", object);
  std::ofstream(f.dataset / "map" / "map.yaml") << "image: map.pgm\nresolution: 0.5\n"
                                                << "origin: [-1, -1, 0.0]\n";
  std::ofstream(f.dataset / "map" / "map.pgm", std::ios::binary) << "P5\n4 2\n255\n"
                                                                 << std::string(8, char(254));
  return f;
}

TEST(Report, SelfContainedPageWithTableAndPlots) {
  const ReportFolders f = MakeReportFolders("mmvo_report_test");
  const Evaluation e = Evaluate(f.dataset, f.estimate);
  ReportOptions options;
  options.image_count = 2;  // frames 0 and 9
  WriteReport(e, f.dataset, f.estimate, f.report, options);
  const std::string page = Slurp(f.report / "index.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.substr(page.size() - 15), "</body></html>\n");
  EXPECT_TRUE(Has(page, "<h2>Table I</h2><pre>" + e.Table() + "</pre>")) << page;
  EXPECT_TRUE(Has(e.Table(), "Object_5"));
  // The two plots (top-down, error over time) and the two labelled images.
  EXPECT_TRUE(Has(page, "<h2>Top-down view</h2><svg"));
  EXPECT_TRUE(Has(page, "<h2>Position error over time</h2><svg"));
  EXPECT_EQ(Count(page, "<polyline"), 4u + 2u) << "robot and object, truth and estimate; errors";
  EXPECT_TRUE(Has(page, "robot, ground truth") && Has(page, "label 3, estimate"));
  EXPECT_EQ(Count(page, "<figure>"), 2u);
  EXPECT_TRUE(Has(page, "frame 0: features") && Has(page, "frame 9: features"));
  // Features coloured by label: green static, the mover's plot colour for label 3.
  EXPECT_EQ(Count(page, "<circle cx=\"10.5\" cy=\"15.5\" r=\"2\" fill=\"#2ca02c\"/>"), 2u);
  EXPECT_EQ(Count(page, "<circle cx=\"30.5\" cy=\"15.5\" r=\"2\" fill=\"#d62728\"/>"), 2u);
  // Self-contained: no scripts, every image inline (the map and the two left images as PNG).
  EXPECT_FALSE(Has(page, "<script"));
  EXPECT_FALSE(Has(page, "src="));
  const std::regex href("href=\"([^\"]*)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), href); it != std::sregex_iterator();
       ++it, ++images) {
    EXPECT_EQ((*it)[1].str().rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u)
        << (*it)[1].str().substr(0, 40);
  }
  EXPECT_EQ(images, 3);
  // The map rectangle: 4 x 2 cells of 0.5 m from (-1, -1), drawn under the plot.
  EXPECT_TRUE(Has(page, "<clipPath id=\"plotbox\">"));
  // eval.json beside the page is the evaluation's JSON.
  EXPECT_EQ(Slurp(f.report / "eval.json"), e.Json());
  EXPECT_FALSE(fs::exists(f.report / ".index.html.partial"));
}

TEST(Report, InvalidInputIsRejectedBeforeWriting) {
  const ReportFolders f = MakeReportFolders("mmvo_report_bad_test");
  const Evaluation e = Evaluate(f.dataset, f.estimate);
  ReportOptions bad;
  bad.image_count = -1;
  try {
    WriteReport(e, f.dataset, f.estimate, f.report, bad);
    FAIL() << "no error for image_count -1";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "report options: image_count must be >= 0");
  }
  EXPECT_FALSE(fs::exists(f.report));
  // A map that is not a map_server map names the folder.
  std::ofstream(f.dataset / "map" / "map.pgm", std::ios::binary) << "P2\n4 2\n255\n";
  try {
    WriteReport(e, f.dataset, f.estimate, f.report);
    FAIL() << "no error for a P2 map";
  } catch (const InputError& error) {
    EXPECT_TRUE(Has(error.what(), (f.dataset / "map").string())) << error.what();
  }
  EXPECT_FALSE(fs::exists(f.report / "index.html"));
  // A missing estimate folder names it.
  EXPECT_THROW(WriteReport(e, f.dataset, f.estimate / "missing", f.report), InputError);
}

}  // namespace
}  // namespace mmvo
