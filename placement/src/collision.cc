// The only file that knows FCL.
#include "workcell/placement/collision.h"

#include <algorithm>
#include <limits>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <fcl/fcl.h>
#pragma GCC diagnostic pop


namespace workcell::placement {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

Geometry MakeGeometry(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::kBox:
      return std::make_shared<fcl::Boxd>(shape.box_size.x(), shape.box_size.y(),
                                         shape.box_size.z());
    case Shape::Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.radius, shape.height);
    case Shape::Kind::kMesh: {
      const TriangleMesh& mesh = shape.mesh;
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(mesh.triangles.size());
      for (const Eigen::Vector3i& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
      model->beginModel();
      model->addSubModel(vertices, triangles);
      model->endModel();
      return model;
    }
    case Shape::Kind::kNone:
      break;
  }
  return nullptr;
}

struct Body {
  std::string name;
  Geometry geometry;
  bool mesh = false;
  Eigen::Isometry3d X_FrameBody = Eigen::Isometry3d::Identity();  // pose in W, P or B
  std::unique_ptr<fcl::CollisionObjectd> object;
};

Body MakeBody(const std::string& name, const Shape& shape, const Eigen::Isometry3d& X) {
  Body body;
  body.name = name;
  body.geometry = MakeGeometry(shape);
  body.mesh = shape.kind == Shape::Kind::kMesh;
  body.X_FrameBody = X;
  if (body.geometry) {
    body.object = std::make_unique<fcl::CollisionObjectd>(body.geometry, fcl::Transform3d(X));
  }
  return body;
}

// Signed-ish distance of two posed bodies: the FCL distance when apart, minus the penetration
// depth (at least 1 mm) when they overlap.
double PairDistance(const Body& a, const Body& b) {
  fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  fcl::collide(a.object.get(), b.object.get(), request, result);
  if (result.isCollision()) {
    double depth = 0.0;
    if (result.numContacts() > 0) depth = result.getContact(0).penetration_depth;
    return -std::max(depth, 1e-3);
  }
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  fcl::distance(a.object.get(), b.object.get(), distance_request, distance_result);
  return std::max(0.0, distance_result.min_distance);
}

}  // namespace

struct CollisionWorld::Impl {
  std::vector<Body> obstacles;
  Body workpiece;  // in P
  Body footprint;  // in B
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  for (const Obstacle& obstacle : scene.obstacles) {
    impl_->obstacles.push_back(MakeBody(obstacle.name, obstacle.shape, obstacle.X_WO));
  }
  impl_->workpiece = MakeBody("workpiece", scene.workpiece_mesh, Eigen::Isometry3d::Identity());
  impl_->footprint = MakeBody("footprint", scene.footprint, scene.X_BFoot);
}

CollisionWorld::~CollisionWorld() = default;

bool CollisionWorld::empty() const {
  const bool workpiece = impl_->workpiece.object != nullptr;
  const bool footprint = impl_->footprint.object != nullptr;
  const bool obstacles = !impl_->obstacles.empty();
  return !((workpiece && (obstacles || footprint)) || (footprint && obstacles));
}

Clearance CollisionWorld::Query(const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WB) const {
  Clearance clearance;
  clearance.distance = std::numeric_limits<double>::infinity();
  Body& workpiece = impl_->workpiece;
  Body& footprint = impl_->footprint;
  if (workpiece.object) workpiece.object->setTransform(fcl::Transform3d(X_WP));
  if (footprint.object) footprint.object->setTransform(fcl::Transform3d(X_WB * footprint.X_FrameBody));
  auto consider = [&](const Body& a, const Body& b) {
    if (!a.object || !b.object) return;
    const double d = PairDistance(a, b);
    if (d < clearance.distance) {
      clearance.distance = d;
      clearance.pair = a.name + "/" + b.name;
    }
  };
  for (const Body& obstacle : impl_->obstacles) {
    consider(workpiece, obstacle);
    consider(footprint, obstacle);
  }
  consider(workpiece, footprint);
  return clearance;
}

}  // namespace workcell::placement
