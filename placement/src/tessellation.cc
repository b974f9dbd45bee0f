#include "workcell/placement/tessellation.h"
#include "workcell/placement/support.h"

#include "workcell/common/check.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace workcell::placement {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

}  // namespace

TriangleMesh ShapeMesh(const Shape& shape, int cylinder_sides, bool circumscribed) {
  TriangleMesh mesh;
  if (shape.kind == Shape::Kind::kBox) {
    const Eigen::Vector3d h = 0.5 * shape.box_size;
    for (int k = 0; k < 8; ++k) {
      mesh.vertices.emplace_back(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(),
                                 k & 4 ? h.z() : -h.z());
    }
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      mesh.triangles.emplace_back(q[0], q[1], q[2]);
      mesh.triangles.emplace_back(q[0], q[2], q[3]);
    }
  } else if (shape.kind == Shape::Kind::kCylinder) {
    const int n = cylinder_sides;
    WORKCELL_CHECK(n >= 3);
    const double r = circumscribed ? shape.radius / std::cos(kPi / n) : shape.radius;
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a),
                                   (side == 0 ? -0.5 : 0.5) * shape.height);
      }
    }
    mesh.vertices.emplace_back(0, 0, -0.5 * shape.height);
    mesh.vertices.emplace_back(0, 0, 0.5 * shape.height);
    for (int k = 0; k < n; ++k) {
      const int a = k, b = (k + 1) % n;
      mesh.triangles.emplace_back(a, b, n + b);
      mesh.triangles.emplace_back(a, n + b, n + a);
      mesh.triangles.emplace_back(2 * n, b, a);
      mesh.triangles.emplace_back(2 * n + 1, n + a, n + b);
    }
  } else if (shape.kind == Shape::Kind::kMesh) {
    mesh = shape.mesh;
  }
  return mesh;
}

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

std::vector<PlacedBody> PlacedBodies(const Scene& scene, const PlacementResult& result) {
  std::vector<PlacedBody> bodies;
  auto add = [&](const std::string& name, const Shape& shape, const Eigen::Isometry3d& X_W,
                 const char* colour) {
    if (shape.kind == Shape::Kind::kNone) return;
    TriangleMesh mesh = ShapeMesh(shape);
    for (Eigen::Vector3d& v : mesh.vertices) v = X_W * v;
    bodies.push_back({name, std::move(mesh), colour});
  };
  for (const Obstacle& o : PlacedObstacles(scene, result.X_WP)) {
    add(o.name, o.shape, o.PoseInWorld(result.X_WP, result.X_WB), "#8c8c8c");
  }
  const auto [footprint, X_BFoot] = PedestalAt(scene, result.X_WB);
  add("robot footprint", footprint, result.X_WB * X_BFoot, "#ff7f0e");
  add("workpiece", scene.workpiece_mesh, result.X_WP, "#9467bd");
  return bodies;
}

TriangleMesh RegionMesh(const HpaRegion& region, const Eigen::Isometry3d& X_WH) {
  TriangleMesh mesh;
  auto sweep = [&](const Loops& loops, const AzimuthSector& sector) {
    const double a0 = sector.full() ? -kPi : sector.begin();
    const double a1 = sector.full() ? kPi : sector.end();
    const int steps = std::max(8, static_cast<int>(std::ceil((a1 - a0) / (5 * kDeg))));
    for (const auto& loop : loops) {
      const int n = static_cast<int>(loop.size());
      if (n < 3) continue;
      const int base = static_cast<int>(mesh.vertices.size());
      for (int s = 0; s <= steps; ++s) {
        const double a = a0 + (a1 - a0) * s / steps;
        for (const auto& v : loop) {
          mesh.vertices.push_back(X_WH * Eigen::Vector3d(v.x() * std::cos(a), v.x() * std::sin(a),
                                                         v.y()));
        }
      }
      for (int s = 0; s < steps; ++s) {
        for (int k = 0; k < n; ++k) {
          const int i0 = base + s * n + k, i1 = base + s * n + (k + 1) % n;
          mesh.triangles.emplace_back(i0, i1, i1 + n);
          mesh.triangles.emplace_back(i0, i1 + n, i0 + n);
        }
      }
    }
  };
  sweep(region.front(), region.front_sector());
  sweep(region.back(), region.back_sector());
  return mesh;
}

}  // namespace workcell::placement
