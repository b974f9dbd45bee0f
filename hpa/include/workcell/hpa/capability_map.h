#pragma once

// The 4D capability map: per (r, z) cell of H's half-planes and per direction bin of the tool
// axis, the largest index value sampled. The tool axis is expressed in the cylindrical frame at
// the sample's own reference point (radial, tangential, vertical: RM4D's reduction), where it
// does not change when joint 1 turns, so one q1 = 0 sampling pass serves every azimuth.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "workcell/hpa/grid.h"
#include "workcell/hpa/sample_block.h"

namespace workcell::hpa {

/// Equal-area bins of directions: Clarberg's octahedral equal-area map ("Fast equal-area mapping
/// of the (hemi)sphere using SIMD", 2008) of the unit sphere onto the square [-1, 1]^2, cut into
/// n x n squares. Each bin covers 4 pi / n^2 sr exactly (the map preserves area); the default
/// 16 x 16 gives 256 bins of 0.0491 sr, as large as a 12.7 deg square. The azimuth inside an
/// octant comes from a polynomial arctangent (AtanUnit, within 1.2e-5 rad of atan), so a bin's
/// edges lie within 1.2e-5 rad of the exact map's; Bin and Center are the same map both ways.
/// atan(x) for x in [0, 1] by Abramowitz and Stegun 4.4.49 (odd, degree 9): within 1.2e-5 rad.
double AtanUnit(double x);

class DirectionBins {
 public:
  static constexpr int kMinPerSide = 2;
  static constexpr int kMaxPerSide = 64;
  /// `hpa --map`'s: 256 bins of 0.0491 sr.
  static constexpr int kDefaultPerSide = 16;

  DirectionBins() = default;
  /// @throws InputError unless kMinPerSide <= per_side <= kMaxPerSide.
  explicit DirectionBins(int per_side);

  int per_side() const { return n_; }
  int size() const { return n_ * n_; }
  /// 4 pi / size() (sr).
  double bin_area_sr() const;

  /// The bin of direction (x, y, z), expected of unit length (within 1e-9).
  int Bin(double x, double y, double z) const;
  /// The direction at the bin's centre in the square (unit).
  const Eigen::Vector3d& Center(int bin) const { return centers_[bin]; }
  /// The largest angle from Center(bin) to any direction of the bin (rad): its edges sampled
  /// 16 times each, enlarged by 2 % for the arcs between the samples.
  double Radius(int bin) const { return radii_[bin]; }

  /// The direction of square point (u, v) in [-1, 1]^2 (the inverse map, exact).
  static Eigen::Vector3d Direction(double u, double v);

 private:
  int n_ = 0;
  std::vector<Eigen::Vector3d> centers_;
  std::vector<double> radii_;
};

/// The axis (unit, in H) in the cylindrical frame at reference point p_H: components along the
/// radial direction (p's projection on H's x-y plane, normalised; H's x axis on the z axis),
/// the tangential one (z cross radial) and H's z.
Eigen::Vector3d CylindricalAxis(const Eigen::Vector3d& p_H, const Eigen::Vector3d& axis_H);

namespace internal {
/// Memory for large tables that are read and written at random: aligned to 2 MiB and, on Linux,
/// advised to be backed by transparent huge pages, so that a random access into tens of MB
/// does not also miss the TLB (a page walk, nested under a hypervisor, costs more than the
/// cache miss). @throws std::bad_alloc.
void* AllocateHugePages(std::size_t bytes);
void FreeHugePages(void* p) noexcept;

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(AllocateHugePages(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { FreeHugePages(p); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};
}  // namespace internal

/// An index value in 16 bits, ordered as the values (so the largest of several is their integer
/// maximum): 0 for no sample; 1 to 2047 for a value below 2^-14 (decoded as 0); else an
/// unsigned float of 5 exponent bits (bias 15) and 11 mantissa bits, 2^-14 to 131,040, a
/// relative step of 2^-11 (0.05 %). Encoding truncates: the code never stands for more than
/// the value (a value beyond the range gets the largest code).
using IndexCode = std::uint16_t;
IndexCode EncodeIndex(double w);
/// The value a code stands for; -infinity for 0 (no sample).
double DecodeIndex(IndexCode code);

/// The map: on the lattice of PerformanceGrid(cell, reach) (its halves, rows and columns), per
/// cell and direction bin the largest index value of the samples there as an IndexCode, 0
/// where no sample fell. Memory: cells x bins x 2 bytes, whatever the sample count (MH12,
/// 20 mm cells, 256 bins: 11.8 MB).
class CapabilityMap {
 public:
  CapabilityMap() = default;
  /// @throws InputError as PerformanceGrid(cell, reach) does, for bins outside DirectionBins'
  /// range, or when the map would exceed kMaxBytes.
  CapabilityMap(double cell, double reach, int bins_per_side);
  /// The lattice of PerformanceGrid::WithHalfRows, every entry empty: for a map read from a file.
  static CapabilityMap WithHalfRows(double cell, int half_rows, int bins_per_side);

  /// The bytes a map of that lattice takes, computed without building it.
  static double Bytes(double cell, double reach, int bins_per_side);
  static constexpr double kMaxBytes = 2e9;

  /// Adds the first n samples of `block` (reference points and tool axes in H, index values; a
  /// sample with w < 0, dropped, is skipped). The block's entries are prefetched and written at
  /// the next AddBlock or Flush (by then they are in cache): call Flush() before reading the
  /// map.
  void AddBlock(const SampleBlock& block, int n);
  /// Writes the last AddBlock's samples.
  void Flush();
  /// Entry-wise maximum with a map of the same lattice: exact and order-independent. Flushes
  /// both maps first.
  void Merge(CapabilityMap& other);

  double cell() const { return cell_; }
  int half_rows() const { return half_rows_; }
  int n_r() const { return n_r_; }
  int n_z() const { return n_z_; }
  double z0() const { return z0_; }
  const DirectionBins& bins() const { return bins_; }
  std::size_t num_cells() const { return static_cast<std::size_t>(2) * n_r_ * n_z_; }
  /// Flat cell index as PerformanceGrid's (half, row j, column i), or -1 outside the lattice.
  long CellAt(Half half, double r, double z) const;
  /// Whether flat cell c holds a sample in some bin.
  bool reached(std::size_t c) const;
  /// The bins' codes of flat cell c: bins().size() of them.
  const IndexCode* values(std::size_t c) const { return &values_[c * bins_.size()]; }
  IndexCode* mutable_values(std::size_t c) { return &values_[c * bins_.size()]; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  double cell_ = 0.0;
  double inv_cell_ = 0.0;
  double z0_ = 0.0;
  int half_rows_ = 0;
  int n_r_ = 0;
  int n_z_ = 0;
  DirectionBins bins_;
  std::vector<IndexCode, internal::HugePageAllocator<IndexCode>> values_;
  std::uint64_t dropped_ = 0;
  // The last AddBlock's entries (flat value index, or < 0 for none) and codes to write.
  std::array<long long, kFastBlock> pending_entry_{};
  std::array<IndexCode, kFastBlock> pending_code_{};
  int pending_ = 0;
};

/// Which bins a cone query takes.
enum class ConeRule {
  /// Every bin the cone touches: some direction of the bin within tilt of the axis (its centre
  /// within tilt + its radius). Never misses a direction of the cone; takes a bin's best even
  /// when it lies outside the cone (an upper bound, up to a bin's width beyond the tilt).
  kTouch,
  /// The axis's own bin and the bins whose centres lie within tilt of the axis: about as often
  /// above the cone's true best as below it, for a search that should not chase the bins' edges.
  kCentre,
};

/// A cone query's bins, precomputed for one tilt and rule: for an axis in bin b, the bins that
/// may pass the rule's test for some axis of b (centre angle <= tilt + both radii), each with
/// the cosine of the test's angle about the exact axis.
class ConeBins {
 public:
  /// `tilt` in [0, pi/2) rad. @throws InputError otherwise.
  ConeBins(const DirectionBins& bins, double tilt, ConeRule rule = ConeRule::kTouch);

  double tilt() const { return tilt_; }
  ConeRule rule() const { return rule_; }
  /// The direction bins it was built for (a map queried with it must have the same).
  const DirectionBins& bins() const { return bins_; }
  /// The largest code in `values` (one cell's bins) over the bins the cone of half-angle tilt
  /// about `axis_c` (unit, in the cell's cylindrical frame) touches; 0 for none.
  IndexCode ConeMax(const IndexCode* values, const Eigen::Vector3d& axis_c) const;
  /// Neighbour candidates per bin, on average (for docs/benchmarks.md's figures).
  double mean_candidates() const;

 private:
  DirectionBins bins_;
  double tilt_ = 0.0;
  ConeRule rule_ = ConeRule::kTouch;
  std::vector<std::uint32_t> begin_;  // size bins + 1
  std::vector<std::uint32_t> bin_;
  std::vector<float> cx_, cy_, cz_, cos_limit_;
};

/// The largest index value the map holds for reference point p_H (m, in H) reached with the
/// tool axis (unit, in H) within `cone`'s tilt, on `half`; -infinity where the map holds none
/// (no sample, or p outside the lattice). The caller picks the half joint 1's limits allow at
/// p's azimuth. @throws InputError when the map's bins are not the cone's.
double CapabilityAt(const CapabilityMap& map, const ConeBins& cone, Half half,
                    const Eigen::Vector3d& p_H, const Eigen::Vector3d& axis_H);

}  // namespace workcell::hpa
