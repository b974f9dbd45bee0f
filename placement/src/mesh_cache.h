#pragma once

// The collision structures of a mesh, built once per distinct mesh and shared. The search and
// every execution build collision worlds per candidate and thread, and each built FCL's model
// (an OBBRSS fit per node) and the box tree of every mesh anew: 10 to 20 ms for a CAD part of
// 25,000 triangles, a quarter of a door cell's `place`.
#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>

#include "triangle_bvh.h"
#include "workcell/placement/triangle_mesh.h"

namespace workcell::placement::internal {

/// FCL's bounding-volume model (OBBRSS) of `mesh`, in the mesh's frame; the same object for
/// every mesh of equal vertices and triangles while it is cached. Thread-safe. FCL writes a
/// geometry's local box when an object is made from it: make objects with MakeCollisionObject.
std::shared_ptr<fcl::CollisionGeometryd> SharedFclMesh(const TriangleMesh& mesh);

/// The box tree (TriangleBvh) of `mesh`, shared as SharedFclMesh's model. Thread-safe.
std::shared_ptr<const TriangleBvh> SharedTriangleBvh(const TriangleMesh& mesh);

/// An FCL object of `geometry` at X, made under the cache's lock (fcl::CollisionObject's
/// constructor recomputes the geometry's local box, which a shared model holds once).
std::unique_ptr<fcl::CollisionObjectd> MakeCollisionObject(
    const std::shared_ptr<fcl::CollisionGeometryd>& geometry, const Eigen::Isometry3d& X);

}  // namespace workcell::placement::internal
