#include "mmvo/tracking/window_vote.h"

#include <cmath>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {

std::string WindowVoteOptions::Check() const {
  if (weights.empty()) return "weights: at least one key frame expected";
  for (size_t i = 0; i < weights.size(); ++i) {
    if (!(std::isfinite(weights[i]) && weights[i] > 0)) return "weights must be > 0";
    if (i > 0 && weights[i] > weights[i - 1]) {
      return "weights must not grow with age (newest first)";
    }
  }
  if (!(min_coefficient >= 0 && min_coefficient <= 1)) return "min_coefficient must be in [0, 1]";
  return "";
}

std::vector<LabelVote> VoteLabels(int features, const std::vector<PassedLabels>& window,
                                  const WindowVoteOptions& options) {
  CheckOptions(options, "window vote options");
  if (window.size() > options.weights.size()) {
    throw std::invalid_argument("VoteLabels: " + std::to_string(window.size()) +
                                " key frames for a window of " +
                                std::to_string(options.weights.size()));
  }
  double total = 0;
  for (size_t i = 0; i < window.size(); ++i) {
    if (int(window[i].size()) != features) {
      throw std::invalid_argument("VoteLabels: key frame " + std::to_string(i) + " passes " +
                                  std::to_string(window[i].size()) + " labels for " +
                                  std::to_string(features) + " features");
    }
    total += options.weights[i];
  }
  std::vector<LabelVote> votes(features);
  for (int f = 0; f < features; ++f) {
    LabelVote& vote = votes[f];
    for (size_t i = 0; i < window.size(); ++i) {
      if (window[i][f] >= 0) vote.coefficients[window[i][f]] += options.weights[i] / total;
    }
    for (const auto& [label, coefficient] : vote.coefficients) {
      if (coefficient > vote.best_coefficient)
        vote.best = label, vote.best_coefficient = coefficient;
    }
  }
  return votes;
}

}  // namespace mmvo
