#include "workcell/placement/region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "workcell/hpa/polygon.h"

namespace workcell::placement {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool InsideLoops(const Loops& loops, const Eigen::Vector2d& rz) {
  bool inside = false;
  for (const auto& loop : loops) {
    if (loop.size() >= 3 && hpa::Contains(loop, rz)) inside = !inside;
  }
  return inside;
}

// The loops without zero-length edges (the smoothed profile may repeat a point to within
// round-off, which the revolved mesh would turn into a ring of zero-area triangles): a point
// within kSamePoint of the one before it, or the last of the first, is dropped, and a loop
// left with fewer than 3 points with it.
Loops WithoutRepeatedPoints(Loops loops) {
  constexpr double kSamePoint = 1e-9;  // m
  const auto same = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - b).norm() < kSamePoint;
  };
  Loops out;
  for (auto& loop : loops) {
    std::vector<Eigen::Vector2d> kept;
    for (const Eigen::Vector2d& p : loop) {
      if (kept.empty() || !same(p, kept.back())) kept.push_back(p);
    }
    while (kept.size() > 1 && same(kept.back(), kept.front())) kept.pop_back();
    if (kept.size() >= 3) out.push_back(std::move(kept));
  }
  return out;
}

}  // namespace

double SignedDistanceToLoops(const Loops& loops, const Eigen::Vector2d& rz) {
  double nearest = kInf;
  bool any = false;
  for (const auto& loop : loops) {
    const std::size_t n = loop.size();
    if (n < 3) continue;
    any = true;
    for (std::size_t k = 0; k < n; ++k) {
      nearest = std::min(nearest, SegmentDistance(rz, loop[k], loop[(k + 1) % n]));
    }
  }
  if (!any) return -kInf;
  return InsideLoops(loops, rz) ? nearest : -nearest;
}

AzimuthSector::AzimuthSector(double begin, double end)
    : begin_(begin), end_(end), full_(end - begin >= 2 * kPi - 1e-12), width_(end - begin) {
  e_begin_ = {std::cos(begin), std::sin(begin)};
  e_end_ = {std::cos(end), std::sin(end)};
}

bool AzimuthSector::Contains(double x, double y) const {
  if (full_ || (x == 0.0 && y == 0.0)) return true;
  const Eigen::Vector2d q(x, y);
  if (width_ <= kPi) return Cross(e_begin_, q) >= 0.0 && Cross(q, e_end_) >= 0.0;
  // Wider than a half turn: outside only within the complementary wedge (narrower than pi).
  return !(Cross(e_end_, q) > 0.0 && Cross(q, e_begin_) > 0.0);
}

double AzimuthSector::SignedDistance(double x, double y) const {
  if (full_) return kInf;
  const Eigen::Vector2d q(x, y);
  auto to_half_plane = [&](const Eigen::Vector2d& e) {
    return q.dot(e) >= 0.0 ? std::abs(Cross(e, q)) : q.norm();
  };
  const double d = std::min(to_half_plane(e_begin_), to_half_plane(e_end_));
  return Contains(x, y) ? d : -d;
}

HpaRegion::HpaRegion(Loops front, Loops back, double q1_min, double q1_max)
    : front_(WithoutRepeatedPoints(std::move(front))),
      back_(WithoutRepeatedPoints(std::move(back))),
      front_sector_(q1_min, q1_max),
      back_sector_(q1_min + kPi, q1_max + kPi) {}

bool HpaRegion::Contains(const Eigen::Vector3d& p_H) const {
  const Eigen::Vector2d rz(std::hypot(p_H.x(), p_H.y()), p_H.z());
  return (front_sector_.Contains(p_H.x(), p_H.y()) && InsideLoops(front_, rz)) ||
         (back_sector_.Contains(p_H.x(), p_H.y()) && InsideLoops(back_, rz));
}

double HpaRegion::SignedDistance(const Eigen::Vector3d& p_H) const {
  const Eigen::Vector2d rz(std::hypot(p_H.x(), p_H.y()), p_H.z());
  const double front =
      std::min(SignedDistanceToLoops(front_, rz), front_sector_.SignedDistance(p_H.x(), p_H.y()));
  const double back =
      std::min(SignedDistanceToLoops(back_, rz), back_sector_.SignedDistance(p_H.x(), p_H.y()));
  return std::max(front, back);
}

double MaxR(const Loops& loops) {
  double r = 0.0;
  for (const auto& loop : loops) {
    for (const auto& v : loop) r = std::max(r, v.x());
  }
  return r;
}

double HpaRegion::max_r() const { return std::max(MaxR(front_), MaxR(back_)); }

FastRegionDistance::Table FastRegionDistance::Build(const Loops& loops, const Loops& both,
                                                    double step, double margin) {
  Table table;
  if (loops.empty()) return table;  // no profile: the half is nowhere
  // Both halves' tables span the same box, so that either is exact wherever the other is.
  double r_max = -kInf, z_min = kInf, z_max = -kInf;
  for (const auto& loop : both) {
    for (const auto& v : loop) {
      r_max = std::max(r_max, v.x());
      z_min = std::min(z_min, v.y());
      z_max = std::max(z_max, v.y());
    }
  }
  table.empty = false;
  table.step = step;
  table.inv_step = 1.0 / step;
  table.r0 = 0.0;
  table.z0 = z_min - margin;
  table.n_r = static_cast<int>(std::ceil((r_max + margin) / step)) + 1;
  table.n_z = static_cast<int>(std::ceil((z_max + margin - table.z0) / step)) + 1;
  table.values.resize(static_cast<std::size_t>(table.n_r) * table.n_z);
  for (int j = 0; j < table.n_z; ++j) {
    for (int i = 0; i < table.n_r; ++i) {
      table.values[static_cast<std::size_t>(j) * table.n_r + i] = static_cast<float>(
          SignedDistanceToLoops(loops, {table.r0 + i * step, table.z0 + j * step}));
    }
  }
  return table;
}

double FastRegionDistance::Table::Lookup(double r, double z) const {
  if (empty) return -kInf;
  const double r_hi = r0 + (n_r - 1) * step, z_hi = z0 + (n_z - 1) * step;
  const double rc = std::clamp(r, r0, r_hi), zc = std::clamp(z, z0, z_hi);
  const double outside = std::hypot(r - rc, z - zc);
  const double fr = (rc - r0) * inv_step, fz = (zc - z0) * inv_step;
  const int i = std::min(static_cast<int>(fr), n_r - 2);
  const int j = std::min(static_cast<int>(fz), n_z - 2);
  const double tr = fr - i, tz = fz - j;
  const float* row0 = values.data() + static_cast<std::size_t>(j) * n_r + i;
  const float* row1 = row0 + n_r;
  const double bottom = row0[0] + tr * (row0[1] - row0[0]);
  const double top = row1[0] + tr * (row1[1] - row1[0]);
  return bottom + tz * (top - bottom) - outside;
}

namespace {

Loops Union(const Loops& a, const Loops& b) {
  Loops both = a;
  both.insert(both.end(), b.begin(), b.end());
  return both;
}

}  // namespace

FastRegionDistance::FastRegionDistance(const HpaRegion& region, double step, double margin)
    : front_(Build(region.front(), Union(region.front(), region.back()), step, margin)),
      back_(Build(region.back(), Union(region.front(), region.back()), step, margin)),
      front_sector_(region.front_sector()),
      back_sector_(region.back_sector()) {}

double FastRegionDistance::SignedDistance(const Eigen::Vector3d& p_H) const {
  const double r = std::sqrt(p_H.x() * p_H.x() + p_H.y() * p_H.y());
  const double front =
      std::min(front_.Lookup(r, p_H.z()), front_sector_.SignedDistance(p_H.x(), p_H.y()));
  const double back =
      std::min(back_.Lookup(r, p_H.z()), back_sector_.SignedDistance(p_H.x(), p_H.y()));
  return std::max(front, back);
}

}  // namespace workcell::placement
