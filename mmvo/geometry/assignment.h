// Optimal assignment (Hungarian / Kuhn-Munkres, O(n^3)): rows to columns maximising the summed
// score, for rectangular matrices. The judge matches estimated motion labels to ground-truth
// movers by their co-occurrence with it; the label tracker matches new motion clusters to the
// labels they continue. Written here: none of the project's libraries exposes one.
#pragma once

#include <vector>

namespace mmvo {

// score[r][c] >= 0; returns for every row the column it is assigned to, or -1 when there are
// more rows than columns and the row is left out. Pairs with score 0 are still assigned when a
// column is free; callers drop them if a zero overlap is no match.
std::vector<int> MaximumAssignment(const std::vector<std::vector<double>>& score);

}  // namespace mmvo
