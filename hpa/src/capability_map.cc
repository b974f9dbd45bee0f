#include "workcell/hpa/capability_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"

namespace workcell::hpa {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kEmpty = -std::numeric_limits<float>::infinity();

// The angle between two unit vectors, accurate near 0 (atan2 of |a x b| and a . b).
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

double AtanUnit(double x) {
  const double x2 = x * x;
  return x * (0.9998660 +
              x2 * (-0.3302995 + x2 * (0.1801410 + x2 * (-0.0851330 + x2 * 0.0208351))));
}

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
        for (const Eigen::Vector3d& d :
             {Direction(u0 + f, v0), Direction(u0 + f, v0 + step), Direction(u0, v0 + f),
              Direction(u0 + step, v0 + f)}) {
          radius = std::max(radius, AngleBetween(centers_[b], d));
        }
      }
      radii_[b] = 1.02 * radius;
    }
  }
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
  return Eigen::Vector3d(std::copysign(rxy * std::cos(phi), u), std::copysign(rxy * std::sin(phi), v),
                         z);
}

int DirectionBins::Bin(double x, double y, double z) const {
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  const double t = std::sqrt(std::max(0.0, 1.0 - std::fabs(z)));
  const double lo = std::min(ax, ay);
  const double hi = std::max(ax, ay);
  // The azimuth in the octant, as a fraction of the quadrant: phi / (pi / 2).
  double s = hi > 0.0 ? AtanUnit(lo / hi) * (2.0 / kPi) : 0.0;
  if (ay > ax) s = 1.0 - s;
  double v = t * s;
  double u = t - v;
  if (z < 0.0) {
    const double folded_u = 1.0 - v;
    v = 1.0 - u;
    u = folded_u;
  }
  u = std::copysign(u, x);
  v = std::copysign(v, y);
  const int i = std::clamp(static_cast<int>((u + 1.0) * 0.5 * n_), 0, n_ - 1);
  const int j = std::clamp(static_cast<int>((v + 1.0) * 0.5 * n_), 0, n_ - 1);
  return j * n_ + i;
}

Eigen::Vector3d CylindricalAxis(const Eigen::Vector3d& p_H, const Eigen::Vector3d& axis_H) {
  const double r = std::hypot(p_H.x(), p_H.y());
  const double ex = r > 0.0 ? p_H.x() / r : 1.0;
  const double ey = r > 0.0 ? p_H.y() / r : 0.0;
  return Eigen::Vector3d(axis_H.x() * ex + axis_H.y() * ey, -axis_H.x() * ey + axis_H.y() * ex,
                         axis_H.z());
}

double CapabilityMap::Bytes(double cell, double reach, int bins_per_side) {
  return PerformanceGrid::CellCount(cell, reach) * bins_per_side * bins_per_side * sizeof(float);
}

CapabilityMap::CapabilityMap(double cell, double reach, int bins_per_side)
    : bins_(bins_per_side) {
  PerformanceGrid::CheckSize(cell, reach);
  const double bytes = Bytes(cell, reach, bins_per_side);
  if (bytes > kMaxBytes) {
    throw InputError("capability map: cells of " + FormatNumber(cell) + " m and " +
                     std::to_string(bins_.size()) + " direction bins take " +
                     FormatNumber(std::round(bytes / 1e6)) + " MB for a reach of " +
                     FormatNumber(reach) + " m; expected at most " +
                     FormatNumber(kMaxBytes / 1e6) + " MB: choose a larger cell or fewer bins");
  }
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  half_rows_ = static_cast<int>(std::ceil(reach / cell));
  n_r_ = half_rows_ + 1;
  n_z_ = 2 * half_rows_;
  z0_ = -half_rows_ * cell;
  values_.assign(num_cells() * static_cast<std::size_t>(bins_.size()), kEmpty);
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

void CapabilityMap::Add(double x, double y, double z, double ax, double ay, double az, double w) {
  const double r = std::sqrt(x * x + y * y);
  const long c = CellAt(x >= 0.0 ? Half::kFront : Half::kBack, r, z);
  if (c < 0) {
    ++dropped_;
    return;
  }
  // The axis in the cylindrical frame at the point (CylindricalAxis, inlined).
  const double ex = r > 0.0 ? x / r : 1.0;
  const double ey = r > 0.0 ? y / r : 0.0;
  const int bin = bins_.Bin(ax * ex + ay * ey, -ax * ey + ay * ex, az);
  float f = static_cast<float>(w);
  if (static_cast<double>(f) > w) f = std::nextafter(f, kEmpty);
  float& entry = values_[static_cast<std::size_t>(c) * bins_.size() + bin];
  if (f > entry) entry = f;
}

void CapabilityMap::AddBlock(const SampleBlock& block, int n) {
  for (int l = 0; l < n; ++l) {
    if (block.w[l] < 0.0) continue;
    Add(block.x[l], block.y[l], block.z[l], block.ax[l], block.ay[l], block.az[l], block.w[l]);
  }
}

void CapabilityMap::Merge(const CapabilityMap& other) {
  for (std::size_t k = 0; k < values_.size(); ++k) {
    values_[k] = std::max(values_[k], other.values_[k]);
  }
  dropped_ += other.dropped_;
}

ConeBins::ConeBins(const DirectionBins& bins, double tilt) : bins_(bins), tilt_(tilt) {
  if (!(tilt >= 0.0 && tilt < 0.5 * kPi)) {
    throw InputError("capability map: tilt: expected an angle in [0, 90) deg, found " +
                     FormatNumber(tilt * 180.0 / kPi) + " deg");
  }
  const int n = bins.size();
  begin_.reserve(static_cast<std::size_t>(n) + 1);
  for (int b = 0; b < n; ++b) {
    begin_.push_back(static_cast<std::uint32_t>(bin_.size()));
    for (int c = 0; c < n; ++c) {
      const double reach = tilt + bins.Radius(b) + bins.Radius(c);
      if (AngleBetween(bins.Center(b), bins.Center(c)) > reach) continue;
      bin_.push_back(static_cast<std::uint32_t>(c));
      cx_.push_back(static_cast<float>(bins.Center(c).x()));
      cy_.push_back(static_cast<float>(bins.Center(c).y()));
      cz_.push_back(static_cast<float>(bins.Center(c).z()));
      // Rounded down (float) and loosened by 1e-6: the test never misses a bin it touches.
      cos_limit_.push_back(static_cast<float>(std::cos(std::min(kPi, tilt + bins.Radius(c)))) -
                           1e-6f);
    }
  }
  begin_.push_back(static_cast<std::uint32_t>(bin_.size()));
}

float ConeBins::ConeMax(const float* values, const Eigen::Vector3d& axis_c) const {
  const int b = bins_.Bin(axis_c.x(), axis_c.y(), axis_c.z());
  const float x = static_cast<float>(axis_c.x());
  const float y = static_cast<float>(axis_c.y());
  const float z = static_cast<float>(axis_c.z());
  float best = kEmpty;
  for (std::uint32_t k = begin_[b]; k < begin_[b + 1]; ++k) {
    if (x * cx_[k] + y * cy_[k] + z * cz_[k] >= cos_limit_[k]) best = std::max(best, values[bin_[k]]);
  }
  return best;
}

double ConeBins::mean_candidates() const {
  return static_cast<double>(bin_.size()) / bins_.size();
}

double CapabilityAt(const CapabilityMap& map, const ConeBins& cone, Half half,
                    const Eigen::Vector3d& p_H, const Eigen::Vector3d& axis_H) {
  if (cone.bins().per_side() != map.bins().per_side()) {
    throw InputError("capability map: the cone was built for " +
                     std::to_string(cone.bins().size()) + " direction bins, the map has " +
                     std::to_string(map.bins().size()));
  }
  const long c = map.CellAt(half, std::hypot(p_H.x(), p_H.y()), p_H.z());
  if (c < 0) return -std::numeric_limits<double>::infinity();
  return cone.ConeMax(map.values(static_cast<std::size_t>(c)), CylindricalAxis(p_H, axis_H));
}

}  // namespace workcell::hpa
