// Minimal SVG line plots for the evaluation report: data coordinates mapped into a box, polylines,
// a metre grid with labelled ticks. Equal axis scales on request (top-down views).
#pragma once

#include <string>
#include <vector>

namespace mmvo {

class SvgPlot {
 public:
  // width x height pixels, of which a 48 px margin on every side frames the plot box; throws
  // std::invalid_argument unless both leave a box of at least 1 px.
  SvgPlot(int width, int height, std::string x_label, std::string y_label);
  // Grows the data range to include the points (call for every series before drawing). Throws
  // std::invalid_argument for a non-finite value.
  void Extend(const std::vector<double>& x, const std::vector<double>& y);
  void SetEqualAspect(bool equal) { equal_aspect_ = equal; }
  // A polyline through (x[i], y[i]); throws std::invalid_argument unless x and y have the same
  // length and finite values.
  void AddLine(const std::vector<double>& x, const std::vector<double>& y,
               const std::string& colour, bool dashed, const std::string& legend);
  // An image (data URI) drawn under the grid, covering data rectangle [x0, x1] x [y0, y1].
  void SetBackground(std::string data_uri, double x0, double y0, double x1, double y1);
  std::string Render() const;

 private:
  struct Line {
    std::vector<double> x, y;
    std::string colour, legend;
    bool dashed;
  };
  void Limits(double& x0, double& x1, double& y0, double& y1) const;

  int width_, height_;
  std::string x_label_, y_label_;
  bool equal_aspect_ = false;
  std::string background_;
  double bg_x0_ = 0, bg_y0_ = 0, bg_x1_ = 0, bg_y1_ = 0;
  double x_min_ = 1e300, x_max_ = -1e300, y_min_ = 1e300, y_max_ = -1e300;
  std::vector<Line> lines_;
};

}  // namespace mmvo
