#pragma once

// An axis-aligned box tree over a triangle mesh, for the arm check's capsules (collision.cc):
// FCL tests a capsule against each triangle it reaches with libccd's MPR (several microseconds a
// triangle), and a link passing close over a CAD part of tens of thousands of triangles reaches
// hundreds of them.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "workcell/placement/triangle_mesh.h"

namespace workcell::placement {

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

  int triangles() const { return static_cast<int>(triangles_.size()); }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, count = 0;  // a leaf's triangles in order_[first, first + count)
    int left = -1, right = -1; // children of an inner node
  };
  int Build(int first, int count);

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace workcell::placement
