// The only file that knows FCL.
#include "workcell/placement/collision.h"
#include "workcell/placement/tessellation.h"

#include <algorithm>
#include <cmath>
#include <optional>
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

// The part of `mesh` where n . p <= c (Sutherland-Hodgman per triangle, fans for the
// quadrilaterals a cut leaves). Open where it was cut: FCL tests surfaces, not volumes.
TriangleMesh ClipMesh(const TriangleMesh& mesh, const Eigen::Vector3d& n, double c) {
  TriangleMesh out;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    std::array<Eigen::Vector3d, 4> polygon;
    int size = 0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = mesh.vertices[t[k]];
      const Eigen::Vector3d& q = mesh.vertices[t[(k + 1) % 3]];
      const double sp = n.dot(p) - c, sq = n.dot(q) - c;
      if (sp <= 0.0) polygon[size++] = p;
      if ((sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0)) {
        polygon[size++] = p + (sp / (sp - sq)) * (q - p);
      }
    }
    for (int k = 1; k + 1 < size; ++k) {
      const int base = static_cast<int>(out.vertices.size());
      out.vertices.push_back(polygon[0]);
      out.vertices.push_back(polygon[k]);
      out.vertices.push_back(polygon[k + 1]);
      out.triangles.emplace_back(base, base + 1, base + 2);
    }
  }
  return out;
}


// What of a body fixed to the TCP may not touch the workpiece: the body in frame S (posed by
// X_AS in a frame A that also holds the TCP, X_AT) with the slab within `contact` behind the
// TCP along its z axis, and everything beyond, cut away. A box or cylinder with an axis along
// the TCP's z is shortened exactly; anything else is cut as triangles (a cylinder's
// circumscribed 32-gon).
Body TrimmedBody(const std::string& name, const Shape& shape, const Eigen::Isometry3d& X_AS,
                 const Eigen::Isometry3d& X_AT, double contact) {
  const Eigen::Isometry3d X_ST = X_AS.inverse() * X_AT;
  const Eigen::Vector3d n_S = X_ST.linear().col(2);                  // the TCP's z, in S
  const double c = n_S.dot(X_ST.translation()) - contact;           // keep n_S . p <= c
  constexpr double kParallel = 1e-9;
  auto shortened = [&](int axis, double half) -> std::optional<Body> {
    const double sigma = n_S[axis];
    if (std::abs(std::abs(sigma) - 1.0) > kParallel) return std::nullopt;
    // Along the axis t in [-half, half], kept where sigma t <= c.
    double lo = -half, hi = half;
    if (sigma > 0.0) hi = std::min(hi, c); else lo = std::max(lo, -c);
    if (!(hi > lo)) return MakeBody(name, Shape{}, Eigen::Isometry3d::Identity());
    Shape cut = shape;
    if (shape.kind == Shape::Kind::kBox) cut.box_size[axis] = hi - lo; else cut.height = hi - lo;
    Eigen::Isometry3d X_SC = Eigen::Isometry3d::Identity();
    X_SC.translation()[axis] = 0.5 * (lo + hi);
    return MakeBody(name, cut, X_AS * X_SC);
  };
  if (shape.kind == Shape::Kind::kCylinder) {
    if (auto body = shortened(2, 0.5 * shape.height)) return std::move(*body);
  } else if (shape.kind == Shape::Kind::kBox) {
    for (int axis = 0; axis < 3; ++axis) {
      if (auto body = shortened(axis, 0.5 * shape.box_size[axis])) return std::move(*body);
    }
  }
  Shape cut;
  cut.kind = Shape::Kind::kMesh;
  // A cylinder as its circumscribed 32-gon: the triangles hold the whole cylinder.
  cut.mesh = ClipMesh(ShapeMesh(shape, 32, /*circumscribed=*/true), n_S, c);
  if (cut.mesh.triangles.empty()) return MakeBody(name, Shape{}, Eigen::Isometry3d::Identity());
  return MakeBody(name, cut, X_AS);
}

}  // namespace

struct ArmCollisionWorld::Impl {
  std::vector<Body> obstacles;  // in W
  Body workpiece;               // in W (posed once)
  Body tool;                    // in F (X_FS), posed per query
  Body tool_near_part;          // the tool without its last `contact` (in F), against the workpiece
  // URDF robots: link i's collision meshes in J_i, and the last one's without the part within
  // `contact` of the TCP (the flange face of a robot without a tool), against the workpiece.
  std::vector<Body> links;
  Body last_link_near_part;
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
  impl_->tool_near_part =
      TrimmedBody("tool", scene.tool.shape, scene.tool.X_FS, scene.robot.X_FT, contact);
  const int n = static_cast<int>(scene.link_meshes.size());
  for (int i = 0; i < n; ++i) {
    Shape shape;
    if (!scene.link_meshes[i].triangles.empty()) {
      shape.kind = Shape::Kind::kMesh;
      shape.mesh = scene.link_meshes[i];
    }
    impl_->links.push_back(MakeBody("link " + std::to_string(i + 1), shape,
                                    Eigen::Isometry3d::Identity()));
    if (i + 1 == scene.robot.num_joints()) {
      // The TCP in the last joint's frame N: X_NF X_FT.
      impl_->last_link_near_part = TrimmedBody(impl_->links.back().name, shape,
                                               Eigen::Isometry3d::Identity(),
                                               scene.robot.X_NF * scene.robot.X_FT, contact);
    }
  }
  impl_->X_WB = X_WB;
  impl_->contact = contact;
  // A model without links and a scene without a tool shape have nothing to check.
  has_links_ = !scene.robot.links.empty() || n > 0 || impl_->tool.object != nullptr;
}

ArmCollisionWorld::~ArmCollisionWorld() = default;

bool ArmCollisionWorld::empty() const {
  return !has_links_ || (impl_->obstacles.empty() && !impl_->workpiece.object);
}

ArmContact ArmCollisionWorld::Query(const robot::RobotModel& model,
                                    const robot::KinematicsData& data) const {
  ArmContact contact;
  const Eigen::Isometry3d X_WF = impl_->X_WB * data.X_BJ[model.num_joints() - 1] * model.X_NF;
  // The tool against the obstacles, and but for its last `contact` (its tip works on the part)
  // against the workpiece.
  if (Body& tool = impl_->tool; tool.object) {
    tool.object->setTransform(fcl::Transform3d(X_WF * tool.X_FrameBody));
    for (const Body& obstacle : impl_->obstacles) {
      if (obstacle.object && Hits(*tool.object, *obstacle.object)) return {"tool", obstacle.name};
    }
    if (Body& near = impl_->tool_near_part; near.object && impl_->workpiece.object) {
      near.object->setTransform(fcl::Transform3d(X_WF * near.X_FrameBody));
      if (Hits(*near.object, *impl_->workpiece.object)) return {"tool", "workpiece"};
    }
  }
  // URDF robots: every moving link's meshes, posed by its joint frame.
  const int meshes = std::min(static_cast<int>(impl_->links.size()), model.num_joints());
  for (int i = 0; i < meshes; ++i) {
    Body& link = impl_->links[i];
    if (!link.object) continue;
    const fcl::Transform3d X_WJ(impl_->X_WB * data.X_BJ[i]);
    link.object->setTransform(X_WJ);
    for (const Body& obstacle : impl_->obstacles) {
      if (obstacle.object && Hits(*link.object, *obstacle.object)) return {link.name, obstacle.name};
    }
    if (!impl_->workpiece.object) continue;
    Body* near = &link;
    if (i + 1 == model.num_joints()) {
      near = &impl_->last_link_near_part;
      if (!near->object) continue;
      near->object->setTransform(X_WJ);
    }
    if (Hits(*near->object, *impl_->workpiece.object)) return {link.name, "workpiece"};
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
