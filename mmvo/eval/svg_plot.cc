#include "mmvo/eval/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace mmvo {
namespace {

constexpr int kMargin = 48;

std::string Format(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c, d);
  return buffer;
}

// A tick step of 1, 2 or 5 times a power of ten giving about 6 ticks over the span.
double TickStep(double span) {
  const double raw = std::max(span, 1e-9) / 6;
  const double power = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10 * power;
}

}  // namespace

SvgPlot::SvgPlot(int width, int height, std::string x_label, std::string y_label)
    : width_(width), height_(height), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {
  if (width <= 2 * kMargin || height <= 2 * kMargin) {
    throw std::invalid_argument("SvgPlot: " + std::to_string(width) + " x " +
                                std::to_string(height) + " px leaves no plot inside the " +
                                std::to_string(kMargin) + " px margins");
  }
}

void SvgPlot::Extend(const std::vector<double>& x, const std::vector<double>& y) {
  for (const std::vector<double>* values : {&x, &y}) {
    for (double v : *values) {
      if (!std::isfinite(v)) throw std::invalid_argument("SvgPlot: non-finite data");
    }
  }
  for (double v : x) x_min_ = std::min(x_min_, v), x_max_ = std::max(x_max_, v);
  for (double v : y) y_min_ = std::min(y_min_, v), y_max_ = std::max(y_max_, v);
}

void SvgPlot::AddLine(const std::vector<double>& x, const std::vector<double>& y,
                      const std::string& colour, bool dashed, const std::string& legend) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("SvgPlot::AddLine: " + std::to_string(x.size()) + " x for " +
                                std::to_string(y.size()) + " y values ('" + legend + "')");
  }
  Extend(x, y);
  lines_.push_back({x, y, colour, legend, dashed});
}

void SvgPlot::SetBackground(std::string data_uri, double x0, double y0, double x1, double y1) {
  background_ = std::move(data_uri);
  bg_x0_ = x0, bg_y0_ = y0, bg_x1_ = x1, bg_y1_ = y1;
}

void SvgPlot::Limits(double& x0, double& x1, double& y0, double& y1) const {
  x0 = x_min_, x1 = x_max_, y0 = y_min_, y1 = y_max_;
  if (x0 > x1) x0 = 0, x1 = 1;
  if (y0 > y1) y0 = 0, y1 = 1;
  const double pad_x = std::max((x1 - x0) * 0.05, 0.05), pad_y = std::max((y1 - y0) * 0.05, 0.05);
  x0 -= pad_x, x1 += pad_x, y0 -= pad_y, y1 += pad_y;
  if (!equal_aspect_) return;
  // Same metres per pixel on both axes: widen the tighter one around its centre.
  const double w = width_ - 2 * kMargin, h = height_ - 2 * kMargin;
  const double scale = std::max((x1 - x0) / w, (y1 - y0) / h);
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  x0 = cx - scale * w / 2, x1 = cx + scale * w / 2, y0 = cy - scale * h / 2,
  y1 = cy + scale * h / 2;
}

std::string SvgPlot::Render() const {
  double x0, x1, y0, y1;
  Limits(x0, x1, y0, y1);
  const double w = width_ - 2 * kMargin, h = height_ - 2 * kMargin;
  auto px = [&](double x) { return kMargin + (x - x0) / (x1 - x0) * w; };
  auto py = [&](double y) { return height_ - kMargin - (y - y0) / (y1 - y0) * h; };
  std::string svg = Format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "font-family=\"sans-serif\" font-size=\"11\">",
      width_, height_);
  svg += Format(
      "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"#fff\" "
      "stroke=\"#888\"/>",
      kMargin, kMargin, w, h);
  if (!background_.empty()) {
    svg += Format(
        "<clipPath id=\"plotbox\"><rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" "
        "height=\"%.0f\"/></clipPath>",
        kMargin, kMargin, w, h);
    svg += Format(
               "<image clip-path=\"url(#plotbox)\" preserveAspectRatio=\"none\" "
               "x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" ",
               px(bg_x0_), py(bg_y1_), px(bg_x1_) - px(bg_x0_), py(bg_y0_) - py(bg_y1_)) +
           "opacity=\"0.6\" href=\"" + background_ + "\"/>";
  }
  const double sx = TickStep(x1 - x0), sy = TickStep(y1 - y0);
  for (double t = std::ceil(x0 / sx) * sx; t <= x1; t += sx) {
    svg += Format("<line x1=\"%.1f\" y1=\"%.0f\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"#eee\"/>", px(t),
                  kMargin, px(t), height_ - kMargin);
    svg += Format("<text x=\"%.1f\" y=\"%.0f\" text-anchor=\"middle\">%g</text>", px(t),
                  height_ - kMargin + 14, std::abs(t) < 1e-9 * sx ? 0.0 : t);
  }
  for (double t = std::ceil(y0 / sy) * sy; t <= y1; t += sy) {
    svg += Format("<line x1=\"%.0f\" y1=\"%.1f\" x2=\"%.0f\" y2=\"%.1f\" stroke=\"#eee\"/>",
                  kMargin, py(t), width_ - kMargin, py(t));
    svg += Format("<text x=\"%.0f\" y=\"%.1f\" text-anchor=\"end\">%g</text>", kMargin - 4,
                  py(t) + 4, std::abs(t) < 1e-9 * sy ? 0.0 : t);
  }
  svg += "<text x=\"" + Format("%.0f", width_ / 2.0) + "\" y=\"" + Format("%.0f", height_ - 8.0) +
         "\" text-anchor=\"middle\">" + x_label_ + "</text>";
  svg += "<text x=\"12\" y=\"" + Format("%.0f", height_ / 2.0) +
         "\" text-anchor=\"middle\" transform=\"rotate(-90 12 " + Format("%.0f", height_ / 2.0) +
         ")\">" + y_label_ + "</text>";
  for (size_t k = 0; k < lines_.size(); ++k) {
    const Line& l = lines_[k];
    svg += "<polyline fill=\"none\" stroke=\"" + l.colour + "\" stroke-width=\"1.5\"" +
           (l.dashed ? " stroke-dasharray=\"5,3\"" : "") + " points=\"";
    for (size_t i = 0; i < l.x.size(); ++i) svg += Format("%.1f,%.1f ", px(l.x[i]), py(l.y[i]));
    svg += "\"/>";
    const double ly = kMargin + 14 + 14 * k;
    svg += Format("<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" ", kMargin + 8, ly - 4,
                  kMargin + 28, ly - 4) +
           "stroke=\"" + l.colour + "\" stroke-width=\"2\"" +
           (l.dashed ? " stroke-dasharray=\"5,3\"" : "") + "/>";
    svg += Format("<text x=\"%.0f\" y=\"%.0f\">", kMargin + 32, ly) + l.legend + "</text>";
  }
  return svg + "</svg>";
}

}  // namespace mmvo
