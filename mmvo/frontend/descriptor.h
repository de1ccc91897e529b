// Binary patch descriptors for temporal matching: BRIEF (256 intensity comparisons on a
// smoothed image, unrotated). The camera of a ground robot barely rolls, so the rotation
// invariance of ORB buys nothing here, while OpenCV's ORB drops every corner within 31 px of
// the border and builds a pyramid we do not use; this costs about 1 us per feature.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "mmvo/frontend/features.h"
#include "mmvo/io/image.h"

namespace mmvo {

using Descriptor = std::array<uint64_t, 4>;

inline int HammingDistance(const Descriptor& a, const Descriptor& b) {
  return std::popcount(a[0] ^ b[0]) + std::popcount(a[1] ^ b[1]) + std::popcount(a[2] ^ b[2]) +
         std::popcount(a[3] ^ b[3]);
}

class BriefExtractor {
 public:
  // Radius of the comparison pattern [px]; features need this much room to the border.
  static constexpr int kRadius = 11;

  BriefExtractor();
  // One descriptor per feature; every feature's whole pixel must be at least kRadius px from the
  // border.
  std::vector<Descriptor> Compute(const Image8& image, const std::vector<Feature>& features) const;

 private:
  struct Pair {
    int8_t x0, y0, x1, y1;
  };
  std::array<Pair, 256> pattern_;  // fixed, from a seeded generator: same bytes every run
};

}  // namespace mmvo
