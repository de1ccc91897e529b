#include "mmvo/segmentation/j_linkage.h"

#include <bit>
#include <cstdint>

#include "mmvo/io/check_options.h"
#include "mmvo/segmentation/linkage.h"
#include "mmvo/segmentation/permutation_segmenter.h"

namespace mmvo {
namespace {

// Preference sets as bit sets, one row of `words` 64-bit words per cluster.
class PreferenceSets {
 public:
  PreferenceSets(const ResidualMatrix& residuals, double chi2)
      : words_((int(residuals.cols()) + 63) / 64), bits_(size_t(residuals.rows()) * words_, 0) {
    for (int i = 0; i < int(residuals.rows()); ++i) {
      for (int h = 0; h < int(residuals.cols()); ++h) {
        if (residuals(i, h) <= chi2) Row(i)[h / 64] |= uint64_t(1) << (h % 64);
      }
    }
  }
  uint64_t* Row(int i) { return bits_.data() + size_t(i) * words_; }
  const uint64_t* Row(int i) const { return bits_.data() + size_t(i) * words_; }
  // Jaccard distance; 1 when disjoint or both empty.
  float Distance(int a, int b) const {
    int both = 0, either = 0;
    for (int w = 0; w < words_; ++w) {
      both += std::popcount(Row(a)[w] & Row(b)[w]);
      either += std::popcount(Row(a)[w] | Row(b)[w]);
    }
    return either == 0 ? 1.f : 1.f - float(both) / float(either);
  }
  void IntersectInto(int keep, int gone) {
    for (int w = 0; w < words_; ++w) Row(keep)[w] &= Row(gone)[w];
  }

 private:
  int words_;
  std::vector<uint64_t> bits_;
};

}  // namespace

std::string JLinkageOptions::Check() const {
  if (std::string e = sampling.Check(); !e.empty()) return e;
  if (hypotheses < 1 || min_points < 3) return "hypotheses >= 1 and min_points >= 3 expected";
  if (!(chi2_inlier > 0)) return "chi2_inlier must be > 0";
  return "";
}

JLinkage::JLinkage(const JLinkageOptions& options) : options_(options) {
  CheckOptions(options, "J-Linkage options");
}

Segmentation JLinkage::Segment(std::span<const Correspondence> input) const {
  return SegmentInCanonicalOrder(input, [this](std::span<const Correspondence> c) {
    return SegmentByLinkage(c, options_, [this](const ResidualMatrix& residuals2) {
      return PreferenceSets(residuals2, options_.chi2_inlier);
    });
  });
}

}  // namespace mmvo
