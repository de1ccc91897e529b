// `mmvo eval --report DIR`: one self-contained HTML page (inline SVG, images embedded as data
// URIs, no scripts) with the Table-I table, a top-down plot of ground truth and estimate for the
// robot and every object, error-over-time plots and a few left images with the features
// coloured by label.
#pragma once

#include <filesystem>

#include "mmvo/eval/evaluate.h"

namespace mmvo {

struct ReportOptions {
  int image_count = 4;  // labelled left images shown, spread over the sequence
  std::string Check() const;
};

// Writes DIR/index.html and DIR/eval.json (each atomically: nothing under those names if
// writing fails).
void WriteReport(const Evaluation& evaluation, const std::filesystem::path& dataset,
                 const std::filesystem::path& estimate, const std::filesystem::path& directory,
                 const ReportOptions& options = {});

}  // namespace mmvo
