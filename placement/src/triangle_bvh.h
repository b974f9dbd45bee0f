#pragma once

// An axis-aligned box tree over a triangle mesh, for the arm check's capsules (collision.cc):
// FCL tests a capsule against each triangle it reaches with libccd's MPR (several microseconds a
// triangle), and a link passing close over a CAD part of tens of thousands of triangles reaches
// hundreds of them.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "workcell/placement/triangle_mesh.h"

namespace workcell::placement {

/// The point of triangle (a, b, c) nearest p, by the triangle's Voronoi regions (Ericson,
/// Real-Time Collision Detection, 5.1.5); a degenerate triangle's nearest corner or edge point.
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// The squared distance between segment p0-p1 and triangle (t0, t1, t2): zero where they cross,
/// else the least of the ends' distances to the triangle and the segment's to its three edges
/// (Ericson, Real-Time Collision Detection, 5.1.5 and 5.1.9).
double SegmentTriangleDistanceSquared(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                      const Eigen::Vector3d& t0, const Eigen::Vector3d& t1,
                                      const Eigen::Vector3d& t2);

/// A bounding-box tree over a mesh's triangles in the mesh's own frame, built once. The mesh is
/// copied; queries are const and thread-safe.
class TriangleBvh {
 public:
  explicit TriangleBvh(const TriangleMesh& mesh);

  /// Whether the capsule of segment a-b (in the mesh's frame, m) and `radius` (m) meets a
  /// triangle: some triangle lies within `radius` of the segment. Surfaces, not volumes: a
  /// capsule wholly inside a closed mesh meets nothing (as FCL's own test).
  bool Touches(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) const;

  /// The least of `exact(t)` over the triangles t (indices into the mesh's triangles), where
  /// `bound(centre, radius)` bounds `exact` from below over every triangle within the sphere
  /// (in the mesh's frame, m): nodes are opened nearest bound first, and none whose bound is
  /// not below the least found. Infinite for a mesh without triangles.
  template <class Bound, class Exact>
  double Least(Bound bound, Exact exact) const;

  /// Calls `visit(t)` for every triangle t in a node whose `bound(centre, radius)` (as in
  /// Least) does not exceed `limit`: a superset of the triangles whose bounded value does not,
  /// in no particular order.
  template <class Bound, class Visit>
  void ForEachNear(Bound bound, double limit, Visit visit) const;

  /// Whether `test(t)` holds for some triangle t in a node whose `bound(centre, radius)` (as in
  /// Least) does not exceed `limit`; stops at the first.
  template <class Bound, class Test>
  bool AnyNear(Bound bound, double limit, Test test) const;

  int triangles() const { return static_cast<int>(triangles_.size()); }
  const Eigen::Vector3d& vertex(int v) const { return vertices_[v]; }
  const Eigen::Vector3i& triangle(int t) const { return triangles_[t]; }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, count = 0;   // a leaf's triangles in order_[first, first + count)
    int left = -1, right = -1;  // children of an inner node
  };
  int Build(int first, int count);

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

template <class Bound, class Exact>
double TriangleBvh::Least(Bound bound, Exact exact) const {
  double least = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return least;
  auto node_bound = [&](const Node& node) {
    return bound(Eigen::Vector3d(0.5 * (node.lo + node.hi)), 0.5 * (node.hi - node.lo).norm());
  };
  // Depth first, the nearer child first; a node's bound is computed when it is pushed.
  std::pair<int, double> stack[64];
  int size = 0;
  stack[size++] = {0, node_bound(nodes_[0])};
  while (size > 0) {
    const auto [index, b] = stack[--size];
    if (!(b < least)) continue;
    const Node& node = nodes_[index];
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        least = std::min(least, exact(order_[k]));
      }
      continue;
    }
    const double bl = node_bound(nodes_[node.left]), br = node_bound(nodes_[node.right]);
    if (bl < br) {
      stack[size++] = {node.right, br};
      stack[size++] = {node.left, bl};
    } else {
      stack[size++] = {node.left, bl};
      stack[size++] = {node.right, br};
    }
  }
  return least;
}

template <class Bound, class Test>
bool TriangleBvh::AnyNear(Bound bound, double limit, Test test) const {
  if (nodes_.empty()) return false;
  int stack[64];
  int size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const Node& node = nodes_[stack[--size]];
    if (bound(Eigen::Vector3d(0.5 * (node.lo + node.hi)), 0.5 * (node.hi - node.lo).norm()) >
        limit) {
      continue;
    }
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        if (test(order_[k])) return true;
      }
      continue;
    }
    stack[size++] = node.left;
    stack[size++] = node.right;
  }
  return false;
}

template <class Bound, class Visit>
void TriangleBvh::ForEachNear(Bound bound, double limit, Visit visit) const {
  AnyNear(bound, limit, [&](int t) {
    visit(t);
    return false;
  });
}

}  // namespace workcell::placement
