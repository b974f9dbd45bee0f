#pragma once

#include <Eigen/Core>
#include <vector>

namespace workcell::placement {

/// A triangle mesh in its own frame (m).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, counter-clockwise outside
};

}  // namespace workcell::placement
