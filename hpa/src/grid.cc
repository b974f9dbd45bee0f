#include "workcell/hpa/grid.h"

#include <algorithm>
#include <array>
#include <limits>

#include "binning_lanes.h"
#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/hpa/hpa_settings.h"
#include "workcell/hpa/sample_block.h"

namespace workcell::hpa {

double PerformanceGrid::CellCount(double cell, double reach) {
  const double half_rows = std::ceil(reach / cell);
  return 2.0 * (half_rows + 1.0) * (2.0 * half_rows);
}

void PerformanceGrid::CheckSize(double cell, double reach) {
  if (!(cell > 0.0) || !(reach > 0.0) || !std::isfinite(cell) || !std::isfinite(reach)) {
    throw InputError(std::string(kHpaCell.key),
                     "expected a cell size > 0 and a finite reach > 0, found cell " +
                         FormatNumber(cell) + " m, reach " + FormatNumber(reach) + " m");
  }
  const double cells = CellCount(cell, reach);
  if (cells > kMaxCells) {
    throw InputError(std::string(kHpaCell.key),
                     FormatNumber(cell) + " m gives " + FormatNumber(cells) +
                         " grid cells for a reach of " + FormatNumber(reach) +
                         " m; expected at most 100000000 (1.2 GB: choose a larger cell)");
  }
}

PerformanceGrid::PerformanceGrid(double cell, double reach) : cell_(cell) {
  CheckSize(cell, reach);
  inv_cell_ = 1.0 / cell;
  const double half_rows = std::ceil(reach / cell);
  n_r_ = static_cast<int>(half_rows) + 1;
  n_z_ = 2 * static_cast<int>(half_rows);
  z0_ = -half_rows * cell;
  const std::size_t size = 2 * static_cast<std::size_t>(n_r_) * n_z_;
  count_.assign(size, 0);
  max_index_.assign(size, -std::numeric_limits<double>::infinity());
}

PerformanceGrid PerformanceGrid::WithHalfRows(double cell, int half_rows) {
  if (half_rows < 1) {
    throw InputError(std::string(kHpaCell.key),
                     "expected a grid of at least one row each side of z = 0, found " +
                         std::to_string(half_rows));
  }
  // reach = half_rows cells less a little gives ceil(reach / cell) = half_rows exactly.
  const double reach = (half_rows - 0.5) * cell;
  PerformanceGrid grid(cell, reach);
  if (grid.n_r_ != half_rows + 1)
    throw InputError(std::string(kHpaCell.key), "cannot rebuild a grid of that lattice");
  return grid;
}

void PerformanceGrid::AddPoints(const double* x, const double* y, const double* z, const double* w,
                                int n) {
  std::array<long long, kFastBlock> cell;
  for (int first = 0; first < n; first += kFastBlock) {
    const int m = std::min(kFastBlock, n - first);
    internal::GridCells(inv_cell_, z0_, n_r_, n_z_, x + first, y + first, z + first, m,
                        cell.data());
    for (int k = 0; k < m; ++k) {
      const long long c = cell[k];
      if (c < 0) {
        ++dropped_;
        continue;
      }
      const std::size_t at = static_cast<std::size_t>(c);
      ++count_[at];
      if (w[first + k] > max_index_[at]) max_index_[at] = w[first + k];
    }
  }
}

void PerformanceGrid::Merge(const PerformanceGrid& other) {
  for (std::size_t c = 0; c < count_.size(); ++c) {
    count_[c] += other.count_[c];
    max_index_[c] = std::max(max_index_[c], other.max_index_[c]);
  }
  dropped_ += other.dropped_;
}

double PerformanceGrid::folded_max_index(int i, int j) const {
  return std::max(max_index(Half::kFront, i, j), max_index(Half::kBack, i, j));
}

int Occupancy::num_flagged() const {
  return static_cast<int>(std::count(flag.begin(), flag.end(), std::uint8_t{1}));
}

Occupancy Threshold(const PerformanceGrid& grid, double h, ProfileSide side) {
  Occupancy out;
  out.n_r = grid.n_r();
  out.n_z = grid.n_z();
  out.cell = grid.cell();
  out.r0 = 0.0;
  out.z0 = grid.z0();
  out.flag.assign(static_cast<std::size_t>(out.n_r) * out.n_z, 0);
  for (int j = 0; j < out.n_z; ++j) {
    for (int i = 0; i < out.n_r; ++i) {
      double w = 0.0;
      switch (side) {
        case ProfileSide::kFolded:
          w = grid.folded_max_index(i, j);
          break;
        case ProfileSide::kFront:
          w = grid.max_index(Half::kFront, i, j);
          break;
        case ProfileSide::kBack:
          w = grid.max_index(Half::kBack, i, j);
          break;
      }
      out.flag[static_cast<std::size_t>(j) * out.n_r + i] = w > h ? 1 : 0;  // Eq. 6
    }
  }
  return out;
}

}  // namespace workcell::hpa
