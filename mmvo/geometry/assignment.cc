#include "mmvo/geometry/assignment.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace mmvo {
namespace {

// Minimum-cost assignment of n rows to m >= n columns (cost is 1-based internally), by the
// potentials method (e-maxx formulation). Returns the column of each row.
std::vector<int> MinimumAssignment(const std::vector<std::vector<double>>& cost, int n, int m) {
  const double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(m + 1, 0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, kInf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta, v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  }
  return row_to_col;
}

}  // namespace

std::vector<int> MaximumAssignment(const std::vector<std::vector<double>>& score) {
  const int rows = int(score.size());
  if (rows == 0) return {};
  const int cols = int(score[0].size());
  double top = 0;
  for (const auto& row : score) {
    if (int(row.size()) != cols) throw std::invalid_argument("MaximumAssignment: ragged matrix");
    for (double s : row) top = std::max(top, s);
  }
  // Square it with zero-score dummies, turn scores into costs, solve, drop the dummies.
  const int n = std::max(rows, cols);
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, top));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) cost[r][c] = top - score[r][c];
  }
  const std::vector<int> square = MinimumAssignment(cost, n, n);
  std::vector<int> assignment(rows, -1);
  for (int r = 0; r < rows; ++r) assignment[r] = square[r] < cols ? square[r] : -1;
  return assignment;
}

}  // namespace mmvo
