#include "mmvo/tracking/label_split.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace mmvo {

std::string LabelSplitOptions::Check() const {
  if (!(link_m >= 0)) return "link_m must be >= 0";
  if (!(link_per_m >= 0)) return "link_per_m must be >= 0";
  if (min_points < 1) return "min_points must be >= 1";
  return "";
}

namespace {

int Root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<int> LinkedGroups(const std::vector<Vec3>& points_cam, const LabelSplitOptions& o) {
  const int n = int(points_cam.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  // A label holds at most a few hundred points: all pairs cost less than a k-d tree's build.
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double nearer = std::max(0.0, std::min(points_cam[i].z(), points_cam[j].z()));
      const double link = o.link_m + o.link_per_m * nearer;
      if ((points_cam[i] - points_cam[j]).squaredNorm() < link * link) {
        parent[Root(parent, i)] = Root(parent, j);
      }
    }
  }
  std::vector<int> group(n, -1), group_of_root(n, -1);
  int groups = 0;
  for (int i = 0; i < n; ++i) {
    int& g = group_of_root[Root(parent, i)];
    if (g < 0) g = groups++;
    group[i] = g;
  }
  return group;
}

std::vector<std::vector<int>> DetachedGroups(const std::vector<Vec3>& points_cam,
                                             const std::vector<bool>& held,
                                             const LabelSplitOptions& o) {
  if (held.size() != points_cam.size()) {
    throw std::invalid_argument("DetachedGroups: one `held` flag per point expected");
  }
  if (o.link_m <= 0 || points_cam.empty()) return {};
  const std::vector<int> group = LinkedGroups(points_cam, o);
  const int n = int(group.size()), groups = *std::max_element(group.begin(), group.end()) + 1;
  // Held points first, then size: a held point outweighs any number of new ones.
  std::vector<long> score(groups, 0);
  for (int i = 0; i < n; ++i) score[group[i]] += held[i] ? n + 1 : 1;
  const int main = int(std::max_element(score.begin(), score.end()) - score.begin());
  std::vector<std::vector<int>> members(groups);
  for (int i = 0; i < n; ++i) members[group[i]].push_back(i);
  members.erase(members.begin() + main);
  std::erase_if(members, [&](const std::vector<int>& m) { return int(m.size()) < o.min_points; });
  return members;
}

}  // namespace mmvo
