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

// ---------------------------------------------------------------------------------------------
// The arm.

namespace {

// A segment with a radius in B: a capsule (a sphere when the ends coincide).
struct Segment {
  Eigen::Vector3d a, b;
  double radius = 0.0;
};

// Ends of link i's segment in B at the frames of `data`.
Segment LinkSegment(const robot::RobotModel& model, const robot::KinematicsData& data, int i) {
  Segment s;
  s.radius = model.links[i].radius;
  s.a = data.X_BJ[i].translation();
  const int n = model.num_joints();
  s.b = i + 1 < n ? Eigen::Vector3d(data.X_BJ[i + 1].translation())
                  : Eigen::Vector3d((data.X_BJ[n - 1] * model.X_NF).translation());
  return s;
}

// The capsule's pose: centred, z along the segment.
Eigen::Isometry3d CapsulePose(const Segment& s) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = 0.5 * (s.a + s.b);
  const Eigen::Vector3d d = s.b - s.a;
  if (d.norm() > 1e-12) {
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  }
  return X;
}

bool Hits(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

}  // namespace

struct ArmCollisionWorld::Impl {
  std::vector<Body> obstacles;  // in W
  Body workpiece;               // in W (posed once)
  Body tool;                    // in F (X_FS), posed per query
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double contact = 0.0;
};

ArmCollisionWorld::ArmCollisionWorld(const Scene& scene, const Eigen::Isometry3d& X_WB,
                                     const Eigen::Isometry3d& X_WP, double contact)
    : impl_(std::make_unique<Impl>()) {
  for (const Obstacle& obstacle : scene.obstacles) {
    impl_->obstacles.push_back(MakeBody(obstacle.name, obstacle.shape, obstacle.X_WO));
  }
  impl_->workpiece = MakeBody("workpiece", scene.workpiece_mesh, X_WP);
  impl_->tool = MakeBody("tool", scene.tool.shape, scene.tool.X_FS);
  impl_->X_WB = X_WB;
  impl_->contact = contact;
  // A model without links and a scene without a tool shape have nothing to check.
  has_links_ = !scene.robot.links.empty() || impl_->tool.object != nullptr;
}

ArmCollisionWorld::~ArmCollisionWorld() = default;

bool ArmCollisionWorld::empty() const {
  return !has_links_ || (impl_->obstacles.empty() && !impl_->workpiece.object);
}

ArmContact ArmCollisionWorld::Query(const robot::RobotModel& model,
                                    const robot::KinematicsData& data) const {
  ArmContact contact;
  // The tool against the obstacles (not the workpiece: its tip works on it).
  if (Body& tool = impl_->tool; tool.object) {
    const Eigen::Isometry3d X_BF = data.X_BJ[model.num_joints() - 1] * model.X_NF;
    tool.object->setTransform(fcl::Transform3d(impl_->X_WB * X_BF * tool.X_FrameBody));
    for (const Body& obstacle : impl_->obstacles) {
      if (obstacle.object && Hits(*tool.object, *obstacle.object)) return {"tool", obstacle.name};
    }
  }
  if (model.links.empty()) return contact;
  const Eigen::Vector3d p_BT = data.X_BT.translation();
  for (int i = 0; i < static_cast<int>(model.links.size()); ++i) {
    const Segment s = LinkSegment(model, data, i);
    if (s.radius <= 0.0) continue;
    const double length = (s.b - s.a).norm();
    auto make = [&](const Segment& seg) {
      const double l = (seg.b - seg.a).norm();
      std::shared_ptr<fcl::CollisionGeometryd> g;
      if (l > 1e-9) {
        g = std::make_shared<fcl::Capsuled>(seg.radius, l);
      } else {
        g = std::make_shared<fcl::Sphered>(seg.radius);
      }
      return fcl::CollisionObjectd(g, fcl::Transform3d(impl_->X_WB * CapsulePose(seg)));
    };
    const fcl::CollisionObjectd link = make(s);
    const std::string name = "link " + std::to_string(i + 1);
    for (const Body& obstacle : impl_->obstacles) {
      if (obstacle.object && Hits(link, *obstacle.object)) return {name, obstacle.name};
    }
    if (!impl_->workpiece.object) continue;
    // The part of the segment farther than contact + radius from the TCP.
    const double keep = impl_->contact + s.radius;
    Segment trimmed = s;
    auto distance_to_tcp = [&](const Eigen::Vector3d& p) { return (p - p_BT).norm(); };
    if (distance_to_tcp(s.a) < keep && distance_to_tcp(s.b) < keep) continue;
    if (length > 1e-9 && distance_to_tcp(s.b) < keep) {
      // Walk back from b along the segment to the sphere |p - p_T| = keep.
      const Eigen::Vector3d d = (s.a - s.b) / length;
      const Eigen::Vector3d m = s.b - p_BT;
      const double bq = m.dot(d), cq = m.squaredNorm() - keep * keep;
      const double t = -bq + std::sqrt(std::max(0.0, bq * bq - cq));
      trimmed.b = s.b + std::min(t, length) * d;
    } else if (length > 1e-9 && distance_to_tcp(s.a) < keep) {
      const Eigen::Vector3d d = (s.b - s.a) / length;
      const Eigen::Vector3d m = s.a - p_BT;
      const double bq = m.dot(d), cq = m.squaredNorm() - keep * keep;
      const double t = -bq + std::sqrt(std::max(0.0, bq * bq - cq));
      trimmed.a = s.a + std::min(t, length) * d;
    }
    const fcl::CollisionObjectd part = make(trimmed);
    if (Hits(part, *impl_->workpiece.object)) return {name, "workpiece"};
  }
  return contact;
}

}  // namespace workcell::placement
