#include "mmvo/segmentation/segmenter.h"

#include <map>

#include "mmvo/io/input_error.h"
#include "mmvo/segmentation/j_linkage.h"
#include "mmvo/segmentation/permutation_segmenter.h"
#include "mmvo/segmentation/sequential_ransac.h"
#include "mmvo/segmentation/t_linkage.h"

namespace mmvo {

bool SamePartition(std::span<const int> a, std::span<const int> b) {
  if (a.size() != b.size()) return false;
  std::map<int, int> a_to_b, b_to_a;
  for (size_t i = 0; i < a.size(); ++i) {
    if ((a[i] < 0) != (b[i] < 0)) return false;
    if (a[i] < 0) continue;
    const auto [ab, new_ab] = a_to_b.emplace(a[i], b[i]);
    const auto [ba, new_ba] = b_to_a.emplace(b[i], a[i]);
    if (ab->second != b[i] || ba->second != a[i]) return false;
  }
  return true;
}
std::vector<std::string> SegmenterNames() {
  return {"permutation", "sequential_ransac", "j_linkage", "t_linkage"};
}

std::unique_ptr<MotionSegmenter> MakeSegmenter(const std::string& name) {
  if (name == "permutation") return std::make_unique<PermutationSegmenter>();
  if (name == "sequential_ransac") return std::make_unique<SequentialRansac>();
  if (name == "j_linkage") return std::make_unique<JLinkage>();
  if (name == "t_linkage") return std::make_unique<TLinkage>();
  std::string known;
  for (const std::string& n : SegmenterNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown segmentation method '" + name + "' (expected one of: " + known + ")");
}

}  // namespace mmvo
