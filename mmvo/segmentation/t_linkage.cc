#include "mmvo/segmentation/t_linkage.h"

#include <cmath>
#include <string>

#include "mmvo/io/check_options.h"
#include "mmvo/segmentation/linkage.h"
#include "mmvo/segmentation/permutation_segmenter.h"

namespace mmvo {
SoftPreferences::SoftPreferences(const ResidualMatrix& residuals2, double tau)
    : votes_(residuals2.rows(), residuals2.cols()) {
  const float cutoff2 = float(25 * tau * tau), decay = float(1 / tau);
  for (int i = 0; i < int(residuals2.rows()); ++i) {
    for (int h = 0; h < int(residuals2.cols()); ++h) {
      const float r2 = residuals2(i, h);
      votes_(i, h) = r2 <= cutoff2 ? std::exp(-std::sqrt(r2) * decay) : 0.f;
    }
  }
  norms2_ = votes_.rowwise().squaredNorm();
}

float SoftPreferences::Distance(int a, int b) const {
  const float dot = votes_.row(a).dot(votes_.row(b));
  const float denominator = norms2_(a) + norms2_(b) - dot;
  return dot > 0 && denominator > 0 ? 1 - dot / denominator : 1.f;
}

void SoftPreferences::IntersectInto(int keep, int gone) {
  votes_.row(keep) = votes_.row(keep).cwiseMin(votes_.row(gone));
  norms2_(keep) = votes_.row(keep).squaredNorm();
}

std::string TLinkageOptions::Check() const {
  if (std::string e = sampling.Check(); !e.empty()) return e;
  if (hypotheses < 1 || min_points < 3) return "hypotheses >= 1 and min_points >= 3 expected";
  if (!(tau > 0 && std::isfinite(tau))) return "tau must be finite and > 0";
  if (hypotheses > kMaxHypotheses) {
    return "hypotheses must be <= " + std::to_string(kMaxHypotheses) +
           " (the votes are points x hypotheses floats)";
  }
  return "";
}

TLinkage::TLinkage(const TLinkageOptions& options) : options_(options) {
  CheckOptions(options, "T-Linkage options");
}

Segmentation TLinkage::Segment(std::span<const Correspondence> input) const {
  return SegmentInCanonicalOrder(input, [this](std::span<const Correspondence> c) {
    return SegmentByLinkage(c, options_, [this](const ResidualMatrix& residuals2) {
      return SoftPreferences(residuals2, options_.tau);
    });
  });
}

}  // namespace mmvo
