#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace workcell::hpa {

/// Which side of joint 1's axis a sample's reference point lies on, in the q1 = 0 plane.
enum class Half : int {
  kFront = 0,  ///< x_H >= 0 (H: the HPA frame, = B for DH models)
  kBack = 1,   ///< x_H < 0: reached over or behind the base
};

/// The performance grid: the occupancy grid of Eq. 8-10 over the (r, z) plane, r = sqrt(x^2+y^2)
/// (Eq. 7), kept separately for the front and back halves, with per cell the number of samples
/// and the largest index value among them (the performance map).
///
/// Unlike Eq. 8-10, whose origin is the filtered cloud's minimum, the lattice here is fixed before
/// sampling: cell (i, j) covers r in [i dr, (i+1) dr) and z in [z0 + j dz, z0 + (j+1) dz) with
/// z0 a multiple of the cell size. One binning pass then serves every threshold, relative ones
/// included: a cell holds a point with w > h exactly when its largest index value exceeds h, so
/// Eq. 6 is applied to the grid after sampling, and profiles of nested thresholds nest exactly.
class PerformanceGrid {
 public:
  PerformanceGrid() = default;
  /// A grid of square cells of side `cell` (m) covering r in [0, reach] and z in [-reach, reach].
  /// @throws InputError if cell <= 0, reach <= 0, or the grid would exceed 100 million cells (1.2
  /// GB).
  PerformanceGrid(double cell, double reach);

  /// The lattice PerformanceGrid(cell, reach) builds for ceil(reach / cell) = half_rows, with
  /// no samples: n_r() = half_rows + 1, n_z() = 2 half_rows, z0() = -half_rows cell. For a grid
  /// read back from a file (SetCell fills it). @throws InputError as the constructor does.
  static PerformanceGrid WithHalfRows(double cell, int half_rows);

  /// Cells by flat index c in [0, num_cells()): half, then row j, then column i, as Add() fills
  /// them. For storing a grid and reading it back exactly.
  std::size_t num_cells() const { return count_.size(); }
  std::uint32_t count_at(std::size_t c) const { return count_[c]; }
  double max_index_at(std::size_t c) const { return max_index_[c]; }
  /// Sets cell c's sample count and largest index value (-infinity for no sample).
  void SetCell(std::size_t c, std::uint32_t count, double max_index) {
    count_[c] = count;
    max_index_[c] = max_index;
  }

  /// Adds one sample: reference point (x, y, z) in the HPA frame H with index value w. Points
  /// outside the lattice are counted in `dropped()` (cannot happen when reach bounds the
  /// workspace).
  void Add(double x, double y, double z, double w) {
    const double r = std::sqrt(x * x + y * y);
    const long i = static_cast<long>(std::floor(r * inv_cell_));
    const long j = static_cast<long>(std::floor((z - z0_) * inv_cell_));
    if (i < 0 || i >= n_r_ || j < 0 || j >= n_z_) {
      ++dropped_;
      return;
    }
    const std::size_t c =
        Index(x >= 0.0 ? Half::kFront : Half::kBack, static_cast<int>(i), static_cast<int>(j));
    ++count_[c];
    if (w > max_index_[c]) max_index_[c] = w;
  }

  /// Add() for n points given as structure of arrays, their cells found in vector registers a
  /// block at a time (the same cells as Add's).
  void AddPoints(const double* x, const double* y, const double* z, const double* w, int n);

  /// Adds another grid of the same lattice (counts summed, maxima taken): exact and
  /// order-independent, so merging per-thread grids gives the same bytes for any thread count.
  void Merge(const PerformanceGrid& other);

  /// The number of cells (both halves) a grid of `cell` and `reach` has, computed without
  /// building it; each takes kBytesPerCell.
  static double CellCount(double cell, double reach);
  /// The constructor's checks, without building the grid. @throws InputError as it does.
  static void CheckSize(double cell, double reach);
  static constexpr double kMaxCells = 1e8;
  static constexpr double kBytesPerCell = sizeof(std::uint32_t) + sizeof(double);

  double cell() const { return cell_; }
  int n_r() const { return n_r_; }
  int n_z() const { return n_z_; }
  /// z of the lower edge of row 0 (m).
  double z0() const { return z0_; }
  double r_center(int i) const { return (i + 0.5) * cell_; }
  double z_center(int j) const { return z0_ + (j + 0.5) * cell_; }

  std::uint32_t count(Half half, int i, int j) const { return count_[Index(half, i, j)]; }
  /// Largest index value of the cell's samples; -infinity for a cell without samples.
  double max_index(Half half, int i, int j) const { return max_index_[Index(half, i, j)]; }
  /// Largest of the two halves' max_index: the paper's folded plane.
  double folded_max_index(int i, int j) const;
  std::uint64_t dropped() const { return dropped_; }

 private:
  std::size_t Index(Half half, int i, int j) const {
    return (static_cast<std::size_t>(half) * n_z_ + j) * n_r_ + i;
  }

  double cell_ = 0.0;
  double inv_cell_ = 0.0;
  double z0_ = 0.0;
  int n_r_ = 0;
  int n_z_ = 0;
  std::vector<std::uint32_t> count_;
  std::vector<double> max_index_;
  std::uint64_t dropped_ = 0;
};

/// Cell flags v_ij (Eq. 10) of one threshold on the lattice of a PerformanceGrid, row-major
/// (row j = z), and the geometry needed to turn indices into cell centres.
struct Occupancy {
  int n_r = 0;
  int n_z = 0;
  double cell = 0.0;
  double r0 = 0.0;  ///< r of the left edge of column 0 (m).
  double z0 = 0.0;  ///< z of the lower edge of row 0 (m).
  std::vector<std::uint8_t> flag;

  bool at(int i, int j) const { return flag[static_cast<std::size_t>(j) * n_r + i] != 0; }
  double r_center(int i) const { return r0 + (i + 0.5) * cell; }
  double z_center(int j) const { return z0 + (j + 0.5) * cell; }
  int num_flagged() const;
};

/// Which plane a profile describes.
enum class ProfileSide {
  kFolded,  ///< front and back together, as the paper's Eq. 7 folds them
  kFront,
  kBack,
};

/// Eq. 6 applied to the grid: v_ij = 1 where the cell's largest index value exceeds h.
Occupancy Threshold(const PerformanceGrid& grid, double h, ProfileSide side = ProfileSide::kFolded);

}  // namespace workcell::hpa
