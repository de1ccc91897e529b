// The paper's sliding-window label vote: a feature of the current key frame is matched into
// each key frame of the window (the previous ones, newest first), takes the label its match
// carries there, and the labels are summed with weights that fall with the key frame's age,
// S = sum_i w(i) l(i). The label with the largest coefficient wins; below a threshold the
// feature has no label it continues (it may belong to a new motion).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace mmvo {

struct WindowVoteOptions {
  // Weight of the window's key frames, newest first; their count is the window's length
  // (the paper: the current and the 4 previous key frames).
  std::vector<double> weights{1.0, 0.8, 0.6, 0.4};
  // A label continues when its share of the window's weight is at least this [0..1].
  double min_coefficient = 0.3;
  std::string Check() const;  // empty when valid
};

// The labels one window key frame passes to the current features: per current feature, the
// label of its match there, or a negative value when it has none.
using PassedLabels = std::vector<int>;

struct LabelVote {
  std::map<int, double> coefficients;  // label -> summed weight over the window's weight [0..1]
  int best = -1;                       // the label with the largest coefficient (-1: none)
  double best_coefficient = 0;         // its coefficient; below min_coefficient: no label
  bool Continues(const WindowVoteOptions& options) const {
    return best >= 0 && best_coefficient >= options.min_coefficient;
  }
};

// One vote per current feature. `window[i]` is what the i-th newest key frame passes; a window
// shorter than the weights uses their first entries, and the coefficients are shares of the
// weight of the key frames present (so a young sequence is not penalised). Ties go to the
// lower label. Throws std::invalid_argument for a window longer than the weights or of
// another size than `features`.
std::vector<LabelVote> VoteLabels(int features, const std::vector<PassedLabels>& window,
                                  const WindowVoteOptions& options);

}  // namespace mmvo
