#include "boundary.h"

#include <algorithm>

namespace workcell::hpa {

std::vector<RowExtent> SweepRows(const Occupancy& occupancy) {
  std::vector<RowExtent> rows;
  for (int j = 0; j < occupancy.n_z; ++j) {
    int first = -1, last = -1;
    for (int i = 0; i < occupancy.n_r; ++i) {  // Eq. 11
      if (occupancy.at(i, j)) {
        first = i;
        break;
      }
    }
    if (first < 0) continue;                            // no coloured cell: the row is abandoned
    for (int i = occupancy.n_r - 1; i >= first; --i) {  // Eq. 12
      if (occupancy.at(i, j)) {
        last = i;
        break;
      }
    }
    rows.push_back({j, first, last});
  }
  return rows;
}

std::vector<std::vector<RowExtent>> SplitIntoRuns(const std::vector<RowExtent>& rows) {
  std::vector<std::vector<RowExtent>> runs;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k == 0 || rows[k].row != rows[k - 1].row + 1) runs.emplace_back();
    runs.back().push_back(rows[k]);
  }
  return runs;
}

namespace {

// One branch of Eq. 13/14 for index `x` between neighbours `below` and `above`.
int Corrected(int x, int below, int above) {
  if (x < below && x < above) return std::min(below, above);
  if (x > below && x > above) return std::max(below, above);
  return x;
}

}  // namespace

void CorrectNeighbours(std::vector<RowExtent>* run) {
  const std::vector<RowExtent> swept = *run;  // neighbours from the first sweep
  for (std::size_t k = 1; k + 1 < swept.size(); ++k) {
    RowExtent& row = (*run)[k];
    row.first = Corrected(swept[k].first, swept[k - 1].first, swept[k + 1].first);  // Eq. 13
    // Eq. 14. first <= last still holds: each moves only to a neighbour's index, and a
    // neighbour's first never exceeds its last.
    row.last = Corrected(swept[k].last, swept[k - 1].last, swept[k + 1].last);
  }
}

std::vector<Eigen::Vector2d> BoundaryPointArray(const std::vector<RowExtent>& run,
                                                const Occupancy& occupancy) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(2 * run.size());
  auto push = [&](int i, int j) {
    const Eigen::Vector2d p(occupancy.r_center(i), occupancy.z_center(j));
    if (points.empty() || (points.back() - p).squaredNorm() > 0.0) points.push_back(p);
  };
  for (const RowExtent& row : run) push(row.first, row.row);  // first cells, upward
  for (auto it = run.rbegin(); it != run.rend(); ++it) push(it->last, it->row);  // last, downward
  if (points.size() > 1 && (points.front() - points.back()).squaredNorm() == 0.0) {
    points.pop_back();
  }
  return points;
}

}  // namespace workcell::hpa
