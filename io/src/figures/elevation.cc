#include "elevation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "workcell/placement/tessellation.h"

namespace workcell::io {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr double kPi = std::numbers::pi;

double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The polygon's part where f >= 0, f linear (Sutherland-Hodgman against one half-space).
template <typename Vector, typename F>
std::vector<Vector> ClipPolygon(const std::vector<Vector>& polygon, F f) {
  std::vector<Vector> out;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vector& a = polygon[k];
    const Vector& b = polygon[(k + 1) % polygon.size()];
    const double fa = f(a), fb = f(b);
    if (fa >= 0.0) out.push_back(a);
    if ((fa >= 0.0) != (fb >= 0.0)) out.push_back(a + (b - a) * (fa / (fa - fb)));
  }
  return out;
}

}  // namespace

bool AzimuthWedge::full() const { return half_width >= kPi; }

bool AzimuthWedge::Contains(double x, double y) const {
  if (full() || (x == 0.0 && y == 0.0)) return true;
  const double d = std::remainder(std::atan2(y, x) - centre, 2 * kPi);
  return std::abs(d) <= half_width;
}

AzimuthWedge PathsWedge(const std::vector<Vector2d>& xy_H, double pad) {
  std::vector<double> a;
  for (const Vector2d& p : xy_H) {
    if (p.norm() > 1e-9) a.push_back(std::atan2(p.y(), p.x()));
  }
  if (a.empty()) return {0.0, pad};
  std::sort(a.begin(), a.end());
  // The wedge is the circle less its widest gap between consecutive azimuths.
  double gap = a.front() + 2 * kPi - a.back();
  double start = a.front();
  for (std::size_t k = 1; k < a.size(); ++k) {
    if (a[k] - a[k - 1] > gap) {
      gap = a[k] - a[k - 1];
      start = a[k];
    }
  }
  const double width = 2 * kPi - gap;
  return {std::remainder(start + width / 2, 2 * kPi), std::min(kPi, width / 2 + pad)};
}

AzimuthWedge OppositeWedge(const AzimuthWedge& wedge) {
  return {std::remainder(wedge.centre + kPi, 2 * kPi),
          std::max(0.0, std::min(wedge.half_width, kPi - wedge.half_width))};
}

std::vector<Vector2d> WedgeSilhouette(const std::vector<Vector3d>& v_H,
                                      const std::vector<Eigen::Vector3i>& triangles,
                                      const AzimuthWedge& wedge, bool holds_axis, int edge_steps) {
  // Pieces no wider than a quarter turn, each the meet of its two half-planes through the axis.
  const double width = 2 * std::min(wedge.half_width, kPi);
  const int pieces = std::max(1, static_cast<int>(std::ceil(width / (kPi / 2) - 1e-12)));
  std::vector<Vector2d> rz;
  double z_lo = INFINITY, z_hi = -INFINITY;
  for (int piece = 0; piece < pieces; ++piece) {
    const double a0 = wedge.centre - width / 2 + width * piece / pieces;
    const double a1 = wedge.centre - width / 2 + width * (piece + 1) / pieces;
    const Vector2d e0(std::cos(a0), std::sin(a0)), e1(std::cos(a1), std::sin(a1));
    for (const Eigen::Vector3i& t : triangles) {
      std::vector<Vector3d> polygon = {v_H[t[0]], v_H[t[1]], v_H[t[2]]};
      polygon = ClipPolygon(polygon, [&](const Vector3d& p) { return Cross(e0, p.head<2>()); });
      if (polygon.size() < 3) continue;
      polygon = ClipPolygon(polygon, [&](const Vector3d& p) { return Cross(p.head<2>(), e1); });
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        const Vector3d& a = polygon[k];
        const Vector3d& b = polygon[(k + 1) % polygon.size()];
        for (int s = 0; s < edge_steps; ++s) {
          const Vector3d p = a + (b - a) * (static_cast<double>(s) / edge_steps);
          rz.emplace_back(p.head<2>().norm(), p.z());
        }
        z_lo = std::min(z_lo, a.z());
        z_hi = std::max(z_hi, a.z());
      }
    }
  }
  if (holds_axis && z_lo <= z_hi) {
    rz.emplace_back(0.0, z_lo);
    rz.emplace_back(0.0, z_hi);
  }
  return rz.size() < 3 ? rz : placement::ConvexHull(rz);
}

std::vector<Vector2d> AboveHeight(const std::vector<Vector2d>& polygon, double z) {
  return ClipPolygon(polygon, [z](const Vector2d& p) { return p.y() - z; });
}

}  // namespace workcell::io
