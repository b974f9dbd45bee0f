#include "workcell/hpa/capability_map.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <Eigen/Geometry>

#include "binning_lanes.h"
#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"

namespace workcell::hpa {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The angle between two unit vectors, accurate near 0 (atan2 of |a x b| and a . b).
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

namespace internal {

void* AllocateHugePages(std::size_t bytes) {
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  if (bytes < kHugePage) {
    void* p = std::malloc(bytes > 0 ? bytes : 1);
    if (p == nullptr) throw std::bad_alloc();
    return p;
  }
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
#ifdef __linux__
  madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without huge pages it is slower, not wrong
#endif
  return p;
}

void FreeHugePages(void* p) noexcept { std::free(p); }

}  // namespace internal

DirectionBins::DirectionBins(int per_side) : n_(per_side) {
  if (per_side < kMinPerSide || per_side > kMaxPerSide) {
    throw InputError("capability map: bins: expected " + std::to_string(kMinPerSide) + " to " +
                     std::to_string(kMaxPerSide) + " direction bins a side, found " +
                     std::to_string(per_side));
  }
  const double step = 2.0 / n_;
  centers_.resize(static_cast<std::size_t>(size()));
  radii_.resize(static_cast<std::size_t>(size()));
  constexpr int kEdgeSamples = 16;
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      const int b = j * n_ + i;
      const double u0 = -1.0 + i * step;
      const double v0 = -1.0 + j * step;
      centers_[b] = Direction(u0 + 0.5 * step, v0 + 0.5 * step);
      double radius = 0.0;
      for (int k = 0; k <= kEdgeSamples; ++k) {
        const double f = step * k / kEdgeSamples;
        for (const Eigen::Vector3d& d : {Direction(u0 + f, v0), Direction(u0 + f, v0 + step),
                                         Direction(u0, v0 + f), Direction(u0 + step, v0 + f)}) {
          radius = std::max(radius, AngleBetween(centers_[b], d));
        }
      }
      radii_[b] = 1.02 * radius;
    }
  }
}

double AtanUnit(double x) { return internal::AtanUnitPoly(x); }

IndexCode EncodeIndex(double w) {
  if (!(w > 0.0)) return 1;  // 0 (a singular sample) and below: "sampled, below 2^-14"
  float f = static_cast<float>(w);
  std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  if (static_cast<double>(f) > w) --bits;
  return static_cast<IndexCode>(internal::IndexCodeOfFloatBits(static_cast<int>(bits)));
}

double DecodeIndex(IndexCode code) {
  if (code == 0) return -std::numeric_limits<double>::infinity();
  const std::uint32_t e = code >> 11;
  if (e == 0) return 0.0;
  const std::uint32_t bits = ((e + 112) << 23) | ((code & 0x7ffu) << 12);
  return static_cast<double>(std::bit_cast<float>(bits));
}

int DirectionBins::Bin(double x, double y, double z) const {
  return static_cast<int>(internal::DirectionBinOf(x, y, z, n_));
}

double DirectionBins::bin_area_sr() const { return 4.0 * kPi / size(); }

Eigen::Vector3d DirectionBins::Direction(double u, double v) {
  const double au = std::fabs(u);
  const double av = std::fabs(v);
  // The upper hemisphere maps to the diamond |u| + |v| <= 1, the lower one to the square's
  // corners folded over the diamond's edges.
  const bool lower = au + av > 1.0;
  const double a = lower ? 1.0 - av : au;
  const double b = lower ? 1.0 - au : av;
  const double t = a + b;  // sqrt(1 - |z|): the L1 radius
  const double z = lower ? -(1.0 - t * t) : 1.0 - t * t;
  const double phi = t > 0.0 ? 0.5 * kPi * b / t : 0.0;
  const double rxy = t * std::sqrt(std::max(0.0, 2.0 - t * t));  // sqrt(1 - z^2)
  return Eigen::Vector3d(std::copysign(rxy * std::cos(phi), u),
                         std::copysign(rxy * std::sin(phi), v), z);
}

Eigen::Vector3d CylindricalAxis(const Eigen::Vector3d& p_H, const Eigen::Vector3d& axis_H) {
  const double r = std::sqrt(p_H.x() * p_H.x() + p_H.y() * p_H.y());
  // As binning_lanes.cc computes it: the same bins for a query as for the samples.
  const double inv_r = r > 0.0 ? 1.0 / r : 0.0;
  const double ex = r > 0.0 ? p_H.x() * inv_r : 1.0;
  const double ey = p_H.y() * inv_r;
  return Eigen::Vector3d(axis_H.x() * ex + axis_H.y() * ey, -axis_H.x() * ey + axis_H.y() * ex,
                         axis_H.z());
}

double CapabilityMap::Bytes(double cell, double reach, int bins_per_side) {
  return PerformanceGrid::CellCount(cell, reach) * bins_per_side * bins_per_side *
         sizeof(IndexCode);
}

CapabilityMap::CapabilityMap(double cell, double reach, int bins_per_side) : bins_(bins_per_side) {
  PerformanceGrid::CheckSize(cell, reach);
  const double bytes = Bytes(cell, reach, bins_per_side);
  if (bytes > kMaxBytes) {
    throw InputError("capability map: cells of " + FormatNumber(cell) + " m and " +
                     std::to_string(bins_.size()) + " direction bins take " +
                     FormatNumber(std::round(bytes / 1e6)) + " MB for a reach of " +
                     FormatNumber(reach) + " m; expected at most " + FormatNumber(kMaxBytes / 1e6) +
                     " MB: choose a larger cell or fewer bins");
  }
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  half_rows_ = static_cast<int>(std::ceil(reach / cell));
  n_r_ = half_rows_ + 1;
  n_z_ = 2 * half_rows_;
  z0_ = -half_rows_ * cell;
  values_.assign(num_cells() * static_cast<std::size_t>(bins_.size()), IndexCode{0});
}

CapabilityMap CapabilityMap::WithHalfRows(double cell, int half_rows, int bins_per_side) {
  if (half_rows < 1) {
    throw InputError("capability map: expected at least one row each side of z = 0, found " +
                     std::to_string(half_rows));
  }
  // As PerformanceGrid::WithHalfRows: ceil(reach / cell) = half_rows exactly.
  CapabilityMap map(cell, (half_rows - 0.5) * cell, bins_per_side);
  if (map.half_rows_ != half_rows) {
    throw InputError("capability map: cannot rebuild a map of that lattice");
  }
  return map;
}

long CapabilityMap::CellAt(Half half, double r, double z) const {
  const double fi = std::floor(r * inv_cell_);
  const double fj = std::floor((z - z0_) * inv_cell_);
  if (!(fi >= 0.0 && fi < n_r_ && fj >= 0.0 && fj < n_z_)) return -1;
  return (static_cast<long>(half) * n_z_ + static_cast<long>(fj)) * n_r_ + static_cast<long>(fi);
}

bool CapabilityMap::reached(std::size_t c) const {
  const IndexCode* v = values(c);
  return std::any_of(v, v + bins_.size(), [](IndexCode code) { return code != 0; });
}

void CapabilityMap::AddBlock(const SampleBlock& block, int n) {
  // The block's entries in vector registers (binning_lanes.cc) and a prefetch of each; the
  // previous block's updates meanwhile, whose prefetches have had a block's time to arrive: the
  // map is tens of MB and each sample lands anywhere in it, so written at once every sample
  // would wait for memory.
  const internal::CapabilityLattice lattice{inv_cell_, z0_, static_cast<double>(n_r_),
                                            static_cast<double>(n_z_),
                                            static_cast<double>(bins_.per_side())};
  std::array<long long, kFastBlock> entry;
  std::array<IndexCode, kFastBlock> code;
  internal::CapabilityEntries(lattice, block.x.data(), block.y.data(), block.z.data(),
                              block.ax.data(), block.ay.data(), block.az.data(), block.w.data(), n,
                              entry.data(), code.data());
  const IndexCode* values = values_.data();
  for (int l = 0; l < n; ++l) {
    if (entry[l] >= 0) __builtin_prefetch(values + entry[l], 1);
  }
  Flush();
  pending_entry_ = entry;
  pending_code_ = code;
  pending_ = n;
}

void CapabilityMap::Flush() {
  IndexCode* values = values_.data();
  for (int l = 0; l < pending_; ++l) {
    const long long e = pending_entry_[l];
    if (e < 0) {
      dropped_ += e == -2 ? 1 : 0;
      continue;
    }
    if (pending_code_[l] > values[e]) values[e] = pending_code_[l];
  }
  pending_ = 0;
}

void CapabilityMap::Merge(CapabilityMap& other) {
  Flush();
  other.Flush();
  for (std::size_t k = 0; k < values_.size(); ++k) {
    values_[k] = std::max(values_[k], other.values_[k]);
  }
  dropped_ += other.dropped_;
}

ConeBins::ConeBins(const DirectionBins& bins, double tilt, ConeRule rule)
    : bins_(bins), tilt_(tilt), rule_(rule) {
  if (!(tilt >= 0.0 && tilt < 0.5 * kPi)) {
    throw InputError("capability map: tilt: expected an angle in [0, 90) deg, found " +
                     FormatNumber(tilt * 180.0 / kPi) + " deg");
  }
  const int n = bins.size();
  begin_.reserve(static_cast<std::size_t>(n) + 1);
  for (int b = 0; b < n; ++b) {
    begin_.push_back(static_cast<std::uint32_t>(bin_.size()));
    for (int c = 0; c < n; ++c) {
      // The test's angle about the exact axis: tilt + the bin's radius (touching), or tilt
      // (its centre in the cone); an axis in bin b is within Radius(b) of b's centre.
      const double test = rule == ConeRule::kTouch ? tilt + bins.Radius(c) : tilt;
      if (AngleBetween(bins.Center(b), bins.Center(c)) > test + bins.Radius(b)) continue;
      bin_.push_back(static_cast<std::uint32_t>(c));
      cx_.push_back(static_cast<float>(bins.Center(c).x()));
      cy_.push_back(static_cast<float>(bins.Center(c).y()));
      cz_.push_back(static_cast<float>(bins.Center(c).z()));
      // Rounded down (float) and loosened by 1e-6: the test never misses a bin it should take.
      cos_limit_.push_back(static_cast<float>(std::cos(std::min(kPi, test))) - 1e-6f);
    }
  }
  begin_.push_back(static_cast<std::uint32_t>(bin_.size()));
}

IndexCode ConeBins::ConeMax(const IndexCode* values, const Eigen::Vector3d& axis_c) const {
  const int b = bins_.Bin(axis_c.x(), axis_c.y(), axis_c.z());
  const float x = static_cast<float>(axis_c.x());
  const float y = static_cast<float>(axis_c.y());
  const float z = static_cast<float>(axis_c.z());
  // The axis's own bin always counts (under kTouch it passes the test anyway).
  // Branch-free: about half the candidates near the cone's edge pass, which a branch would
  // mispredict; every candidate's value is loaded (one cell's 512 bytes sit in L1) and kept or
  // zeroed by the test.
  IndexCode best = values[b];
  for (std::uint32_t k = begin_[b]; k < begin_[b + 1]; ++k) {
    const IndexCode v = values[bin_[k]];
    const bool in = x * cx_[k] + y * cy_[k] + z * cz_[k] >= cos_limit_[k];
    best = std::max<IndexCode>(best, static_cast<IndexCode>(v & -static_cast<IndexCode>(in)));
  }
  return best;
}

double ConeBins::mean_candidates() const { return static_cast<double>(bin_.size()) / bins_.size(); }

double CapabilityAt(const CapabilityMap& map, const ConeBins& cone, Half half,
                    const Eigen::Vector3d& p_H, const Eigen::Vector3d& axis_H) {
  if (cone.bins().per_side() != map.bins().per_side()) {
    throw InputError("capability map: the cone was built for " +
                     std::to_string(cone.bins().size()) + " direction bins, the map has " +
                     std::to_string(map.bins().size()));
  }
  const long c = map.CellAt(half, std::sqrt(p_H.x() * p_H.x() + p_H.y() * p_H.y()), p_H.z());
  if (c < 0) return -std::numeric_limits<double>::infinity();
  return DecodeIndex(
      cone.ConeMax(map.values(static_cast<std::size_t>(c)), CylindricalAxis(p_H, axis_H)));
}

}  // namespace workcell::hpa
