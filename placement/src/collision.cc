// The only file that knows FCL.
#include "workcell/placement/collision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "link_segment.h"
#include "mesh_cache.h"
#include "triangle_bvh.h"
#include "workcell/placement/support.h"
#include "workcell/placement/tessellation.h"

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
    case Shape::Kind::kMesh:
      return internal::SharedFclMesh(shape.mesh);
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
  // A mesh's box tree for the arm's capsules (ArmCollisionWorld), in the mesh's frame.
  std::shared_ptr<const TriangleBvh> bvh;
};

Body MakeBody(const std::string& name, const Shape& shape, const Eigen::Isometry3d& X) {
  Body body;
  body.name = name;
  body.geometry = MakeGeometry(shape);
  body.mesh = shape.kind == Shape::Kind::kMesh;
  body.X_FrameBody = X;
  if (body.geometry) {
    body.object = body.mesh
                      ? internal::MakeCollisionObject(body.geometry, X)
                      : std::make_unique<fcl::CollisionObjectd>(body.geometry, fcl::Transform3d(X));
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
  // FCL's own GJK: libccd's (the default) put two boxes 0.34 m apart at 0.357 m.
  distance_request.gjk_solver_type = fcl::GST_INDEP;
  distance_request.distance_tolerance = 1e-9;  // m: GJK stops when it gains less
  fcl::DistanceResultd distance_result;
  fcl::distance(a.object.get(), b.object.get(), distance_request, distance_result);
  return std::max(0.0, distance_result.min_distance);
}

// A box in W that holds the body as posed: its local box turned by the pose (centre X c, half
// extents |R| h), tighter than FCL's own bounding sphere for a rotated object.
fcl::AABBd PosedBox(const fcl::CollisionObjectd& object) {
  const fcl::AABBd& local = object.collisionGeometry()->aabb_local;
  const fcl::Transform3d& X = object.getTransform();
  const fcl::Vector3d centre = X * local.center();
  const fcl::Vector3d half = X.linear().cwiseAbs() * (0.5 * (local.max_ - local.min_));
  return fcl::AABBd(centre - half, centre + half);
}

// Clearances nearest first, equal ones in the order found.
void SortNearestFirst(std::vector<Clearance>* clearances) {
  std::stable_sort(clearances->begin(), clearances->end(),
                   [](const Clearance& a, const Clearance& b) { return a.distance < b.distance; });
}

// Whether the spheres around two bodies' boxes, posed in their frame, meet.
bool SpheresMeet(const Body& a, const Body& b) {
  const auto sphere = [](const Body& body) {
    const fcl::AABBd& local = body.object->collisionGeometry()->aabb_local;
    return std::pair<Eigen::Vector3d, double>(body.X_FrameBody * local.center(),
                                              0.5 * (local.max_ - local.min_).norm());
  };
  const auto [centre_a, radius_a] = sphere(a);
  const auto [centre_b, radius_b] = sphere(b);
  return (centre_a - centre_b).norm() <= radius_a + radius_b;
}

// A lower bound of the signed distance of anything in box a to anything in box b: the boxes'
// gap, or minus infinity where they overlap (a penetration is not bounded by the boxes).
double GapBound(const fcl::AABBd& a, const fcl::AABBd& b) {
  const fcl::Vector3d gap =
      (a.min_ - b.max_).cwiseMax(b.min_ - a.max_).cwiseMax(fcl::Vector3d::Zero());
  const double d = gap.norm();
  return d > 0.0 ? d : -std::numeric_limits<double>::infinity();
}

// Evaluates candidates whose exact values are bounded below by `bounds` when only the least
// value is wanted: the one of least bound first, then, in the order of their bounds, those
// whose bound does not exceed the least value found. `evaluate(c)` evaluates candidate c and
// returns the least value so far.
template <class Evaluate>
void LeastFirst(const std::vector<double>& bounds, Evaluate evaluate) {
  if (bounds.empty()) return;
  const int first =
      static_cast<int>(std::min_element(bounds.begin(), bounds.end()) - bounds.begin());
  double least = evaluate(first);
  std::vector<int> rest;
  for (int c = 0; c < static_cast<int>(bounds.size()); ++c) {
    if (c != first && bounds[c] <= least) rest.push_back(c);
  }
  std::stable_sort(rest.begin(), rest.end(), [&](int a, int b) { return bounds[a] < bounds[b]; });
  for (const int c : rest) {
    if (bounds[c] > least) break;
    least = evaluate(c);
  }
}

}  // namespace

namespace {

// Signed distance of p to a centred box of half extents h (negative inside).
double BoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Signed distance of p to a centred cylinder about z (negative inside).
double CylinderDistance(const Eigen::Vector3d& p, double radius, double height) {
  const Eigen::Vector2d q(p.head<2>().norm() - radius, std::abs(p.z()) - 0.5 * height);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

}  // namespace

struct CollisionWorld::Impl {
  struct Entry {
    Body body;
    Frame frame = Frame::kWorld;
    Shape::Kind kind = Shape::Kind::kNone;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box half extents
    double radius = 0.0, height = 0.0;               // cylinder
    fcl::AABBd box;                                  // in W, as posed by Pose()
    // Signed distance of a point in the body's frame to a box or cylinder (negative inside).
    double Signed(const Eigen::Vector3d& p) const {
      return kind == Shape::Kind::kBox ? BoxDistance(p, half) : CylinderDistance(p, radius, height);
    }
  };

  // The distance between a mesh (with its box tree) and a box or cylinder that do not overlap:
  // FCL's own leaf test (GJK, triangle against shape) on the triangles a branch and bound
  // leaves, bounded below by the shape's exact distance to each node's sphere. (FCL's traversal
  // bounds the shape by its bounding box, loose by a cylinder's corners: on a CAD part of tens of
  // thousands of triangles it ran GJK on thousands of them per query.)
  static double MeshShapeDistance(const Entry& mesh, const Entry& shape) {
    const Eigen::Isometry3d X_WM(mesh.body.object->getTransform().matrix());
    const Eigen::Isometry3d X_WS(shape.body.object->getTransform().matrix());
    const Eigen::Isometry3d X_SM = X_WS.inverse() * X_WM, X_MS = X_SM.inverse();
    fcl::detail::GJKSolver_indep<double> solver;
    solver.gjk_tolerance = 1e-9;  // m, as PairDistance's request
    const TriangleBvh& bvh = *mesh.body.bvh;
    const fcl::Transform3d tf(X_MS);
    auto bound = [&](const Eigen::Vector3d& centre_M, double r) {
      return shape.Signed(X_SM * centre_M) - r;
    };
    auto exact = [&](int t) {
      const Eigen::Vector3i& tri = bvh.triangle(t);
      double d = 0.0;
      const bool apart = shape.kind == Shape::Kind::kBox
                             ? solver.shapeTriangleDistance(
                                   static_cast<const fcl::Boxd&>(*shape.body.geometry), tf,
                                   bvh.vertex(tri[0]), bvh.vertex(tri[1]), bvh.vertex(tri[2]), &d)
                             : solver.shapeTriangleDistance(
                                   static_cast<const fcl::Cylinderd&>(*shape.body.geometry), tf,
                                   bvh.vertex(tri[0]), bvh.vertex(tri[1]), bvh.vertex(tri[2]), &d);
      return apart ? std::max(0.0, d) : 0.0;
    };
    return bvh.Least(bound, exact);
  }

  // PairDistance, with a mesh against a box or cylinder by MeshShapeDistance once FCL has said
  // they do not overlap.
  static double Distance(const Entry& a, const Entry& b) {
    const auto primitive = [](const Entry& e) {
      return e.kind == Shape::Kind::kBox || e.kind == Shape::Kind::kCylinder;
    };
    const Entry* mesh = a.body.bvh ? &a : b.body.bvh ? &b : nullptr;
    const Entry* shape = mesh == &a ? &b : &a;
    if (mesh == nullptr || !primitive(*shape)) return PairDistance(a.body, b.body);
    fcl::CollisionRequestd request(1, true);
    fcl::CollisionResultd result;
    fcl::collide(a.body.object.get(), b.body.object.get(), request, result);
    if (result.isCollision()) return PairDistance(a.body, b.body);
    return MeshShapeDistance(*mesh, *shape);
  }
  struct Pair {
    int a, b;
    bool moving;
    // Two obstacles in one frame, the cell's own furniture: they may touch (a column on its
    // base plate), so only an overlap counts (FurnitureOverlap), never the clearance.
    bool furniture = false;
  };
  // The workpiece, the footprint, then the obstacles in scene order (so that pairs read
  // "workpiece/table", "footprint/fence", "workpiece/footprint").
  std::vector<Entry> bodies;
  static constexpr int kFirstObstacle = 2;
  int obstacles = 0;
  std::vector<Pair> pairs;
  std::vector<int> moving_pairs, fixed_pairs;  // indices into pairs, furniture left out
  // Per obstacle: whether path points are checked against it, and whether that pair moves.
  std::vector<bool> point_checked, point_moving;
  std::unique_ptr<fcl::CollisionObjectd> probe;  // a tiny sphere, for points against meshes
  bool has_points = false;                       // the scene has paths
  // Bodies whose shape follows the poses: a support of adjustable height (its riser) and a
  // footprint on a pedestal of adjustable height (support.h), rebuilt per query.
  const Scene* scene = nullptr;
  std::optional<SupportGeometry> riser;
  bool pedestal = false;

  void Rebuild(int k, const std::string& name, const Shape& shape, const Eigen::Isometry3d& X) {
    Entry& e = bodies[k];
    e.body = MakeBody(name, shape, X);
    if (e.body.object && shape.kind == Shape::Kind::kMesh) {
      e.body.bvh = internal::SharedTriangleBvh(shape.mesh);
    }
    e.half = 0.5 * shape.box_size;
    e.radius = shape.radius;
    e.height = shape.height;
  }

  void Pose(const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WB) {
    if (riser) {
      const Obstacle placed = riser->Placed(scene->obstacles[scene->support], X_WP);
      Rebuild(kFirstObstacle + scene->support, placed.name, placed.shape, placed.X_AO);
    }
    if (pedestal) {
      const auto [shape, X_BFoot] = PedestalAt(*scene, X_WB);
      Rebuild(1, std::string(kFootprintBody), shape, X_BFoot);
    }
    for (Entry& e : bodies) {
      if (!e.body.object) continue;
      const Eigen::Isometry3d X = e.frame == Frame::kWorkpiece ? X_WP * e.body.X_FrameBody
                                  : e.frame == Frame::kRobot   ? X_WB * e.body.X_FrameBody
                                                               : e.body.X_FrameBody;
      e.body.object->setTransform(fcl::Transform3d(X));
      e.box = PosedBox(*e.body.object);
    }
  }

  // The least distance over the moving or the fixed pairs, as posed by Pose(). The pairs are
  // evaluated in the order of their boxes' gaps, and none whose gap exceeds the least distance
  // found is evaluated: the same least distance (and, of equal ones, the first pair in pair
  // order) as evaluating every pair, with a few exact queries among many obstacles.
  Clearance Least(bool moving) const {
    std::vector<int> candidates;
    std::vector<double> bounds;
    for (const int i : moving ? moving_pairs : fixed_pairs) {
      candidates.push_back(i);
      bounds.push_back(GapBound(bodies[pairs[i].a].box, bodies[pairs[i].b].box));
    }
    Clearance least{std::numeric_limits<double>::infinity(), "", -1};
    int least_pair = -1;
    LeastFirst(bounds, [&](int c) {
      const int i = candidates[c];
      const double d = Distance(bodies[pairs[i].a], bodies[pairs[i].b]);
      if (d < least.distance || (d == least.distance && i < least_pair)) {
        least = OfPair(pairs[i], d);
        least_pair = i;
      }
      return least.distance;
    });
    return least;
  }

  // How far two pieces of furniture overlap, as posed by Pose(): FCL's penetration depth where
  // it exceeds kFurnitureTolerance (two primitives that merely touch report a depth of about 0),
  // at least 1 mm where a mesh is involved (FCL gives meshes no depth: their surfaces cross);
  // 0 when they do not overlap.
  double FurnitureOverlap(const Pair& p) const {
    constexpr double kFurnitureTolerance = 1e-3;  // m
    const Entry& a = bodies[p.a];
    const Entry& b = bodies[p.b];
    if (GapBound(a.box, b.box) > 0.0) return 0.0;
    fcl::CollisionRequestd request(1, true);
    fcl::CollisionResultd result;
    fcl::collide(a.body.object.get(), b.body.object.get(), request, result);
    if (!result.isCollision()) return 0.0;
    const double depth = result.numContacts() > 0 ? result.getContact(0).penetration_depth : 0.0;
    if (a.kind == Shape::Kind::kMesh || b.kind == Shape::Kind::kMesh) return std::max(depth, 1e-3);
    return depth > kFurnitureTolerance ? depth : 0.0;
  }

  Clearance OfPair(const Pair& p) const { return OfPair(p, Distance(bodies[p.a], bodies[p.b])); }
  Clearance OfPair(const Pair& p, double distance) const {
    return {distance, bodies[p.a].body.name + "/" + bodies[p.b].body.name, -1};
  }

  // The pair as posed, when it fails: furniture that overlaps (its depth negated), else closer
  // than `clearance` (a pair whose boxes stand `clearance` apart cannot be closer).
  std::optional<Clearance> PairViolation(const Pair& p, double clearance) const {
    if (p.furniture) {
      const double depth = FurnitureOverlap(p);
      if (depth > 0.0) return OfPair(p, -depth);
      return std::nullopt;
    }
    if (GapBound(bodies[p.a].box, bodies[p.b].box) >= clearance) {
      return std::nullopt;
    }
    if (Clearance c = OfPair(p); c.distance < clearance) return c;
    return std::nullopt;
  }

  // A box in W around the points p_P as placed by X_WP.
  static fcl::AABBd PointsBox(const std::vector<Eigen::Vector3d>& points_P,
                              const Eigen::Isometry3d& X_WP) {
    fcl::AABBd box;
    if (points_P.empty()) return box;
    box = fcl::AABBd(X_WP * points_P[0]);
    for (const Eigen::Vector3d& p : points_P) box += fcl::Vector3d(X_WP * p);
    return box;
  }

  // Signed distance of a point in W to obstacle k as posed by Pose().
  double PointDistance(const Eigen::Vector3d& p_W, int k) const {
    const Entry& e = bodies[k];
    const fcl::Transform3d& X_WO = e.body.object->getTransform();
    const Eigen::Vector3d p_O = X_WO.inverse() * p_W;
    if (e.kind == Shape::Kind::kBox) return BoxDistance(p_O, e.half);
    if (e.kind == Shape::Kind::kCylinder) return CylinderDistance(p_O, e.radius, e.height);
    probe->setTransform(fcl::Transform3d(Eigen::Translation3d(p_W)));
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(probe.get(), e.body.object.get(), request, result);
    return std::max(0.0, result.min_distance);
  }
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  const bool part_varies = scene.placement.vary != Vary::kBase;
  const bool base_varies = scene.placement.vary != Vary::kWorkpiece;
  const auto varies = [&](Frame f) {
    return f == Frame::kWorkpiece ? part_varies : f == Frame::kRobot ? base_varies : false;
  };
  auto add = [&](const std::string& name, const Shape& shape, Frame frame,
                 const Eigen::Isometry3d& X) {
    impl_->bodies.emplace_back().frame = frame;
    impl_->bodies.back().kind = shape.kind;
    impl_->Rebuild(static_cast<int>(impl_->bodies.size()) - 1, name, shape, X);
  };
  add(std::string(kWorkpieceBody), scene.workpiece_mesh, Frame::kWorkpiece,
      Eigen::Isometry3d::Identity());
  add(std::string(kFootprintBody), scene.footprint, Frame::kRobot, scene.X_BFoot);
  for (const Obstacle& obstacle : scene.obstacles) {
    add(obstacle.name, obstacle.shape, obstacle.attach, obstacle.X_AO);
  }
  impl_->obstacles = static_cast<int>(scene.obstacles.size());
  const int n = static_cast<int>(impl_->bodies.size());
  constexpr int workpiece = 0, footprint = 1, first = Impl::kFirstObstacle;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const Impl::Entry& A = impl_->bodies[a];
      const Impl::Entry& B = impl_->bodies[b];
      if (!A.body.object || !B.body.object) continue;
      // Two obstacles in one frame: the cell's own furniture, checked for overlap only.
      if (a >= first && A.frame == B.frame) {
        // Only where their bounding spheres meet (in any pose of the frame, as they move
        // together): a rack of 5,000 boxes would else hold 12.5 million pairs.
        if (!SpheresMeet(A.body, B.body)) continue;
        if (!scene.ContactAllowed(A.body.name, B.body.name)) {
          impl_->pairs.push_back({a, b, /*moving=*/false, /*furniture=*/true});
        }
        continue;
      }
      // A body and what it is attached to.
      if ((a == workpiece && B.frame == Frame::kWorkpiece) ||
          (a == footprint && B.frame == Frame::kRobot)) {
        continue;
      }
      if (scene.ContactAllowed(A.body.name, B.body.name)) continue;
      // P and B vary independently, so one varied frame against any other moves the pair.
      const bool moving = A.frame != B.frame && (varies(A.frame) || varies(B.frame));
      impl_->pairs.push_back({a, b, moving});
    }
  }
  for (int i = 0; i < static_cast<int>(impl_->pairs.size()); ++i) {
    const Impl::Pair& p = impl_->pairs[i];
    if (!p.furniture) (p.moving ? impl_->moving_pairs : impl_->fixed_pairs).push_back(i);
  }
  for (int k = first; k < n; ++k) {
    const Impl::Entry& e = impl_->bodies[k];
    impl_->point_checked.push_back(e.body.object != nullptr &&
                                   !scene.ContactAllowed(kPathsBody, e.body.name));
    impl_->point_moving.push_back(e.frame != Frame::kWorkpiece && (part_varies || varies(e.frame)));
  }
  impl_->probe = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(1e-9));
  impl_->has_points = !scene.paths.empty();
  impl_->scene = &scene;
  if (scene.support >= 0 && scene.workpiece_bounds.z) {
    SupportGeometry g;
    if (SupportGeometry::Make(scene, &g, nullptr) && g.adjustable) impl_->riser = std::move(g);
  }
  impl_->pedestal = HasPedestal(scene) && scene.footprint.kind != Shape::Kind::kNone;
}

CollisionWorld::~CollisionWorld() = default;

bool CollisionWorld::empty() const {
  for (const Impl::Pair& p : impl_->pairs) {
    if (p.moving && !p.furniture) return false;
  }
  for (int k = 0; k < impl_->obstacles && impl_->has_points; ++k) {
    if (impl_->point_checked[k] && impl_->point_moving[k]) return false;
  }
  return true;
}

Clearance CollisionWorld::Query(const Eigen::Isometry3d& X_WP,
                                const Eigen::Isometry3d& X_WB) const {
  impl_->Pose(X_WP, X_WB);
  return impl_->Least(/*moving=*/true);
}

Clearance CollisionWorld::QueryFixed(const Eigen::Isometry3d& X_WP,
                                     const Eigen::Isometry3d& X_WB) const {
  impl_->Pose(X_WP, X_WB);
  return impl_->Least(/*moving=*/false);
}

std::vector<Clearance> CollisionWorld::Violations(const Eigen::Isometry3d& X_WP,
                                                  const Eigen::Isometry3d& X_WB,
                                                  double clearance) const {
  std::vector<Clearance> out;
  impl_->Pose(X_WP, X_WB);
  for (const Impl::Pair& p : impl_->pairs) {
    if (std::optional<Clearance> c = impl_->PairViolation(p, clearance)) out.push_back(*c);
  }
  SortNearestFirst(&out);
  return out;
}

std::vector<Clearance> CollisionWorld::FixedViolations(const std::vector<Eigen::Vector3d>& points_P,
                                                       const Eigen::Isometry3d& X_WP,
                                                       const Eigen::Isometry3d& X_WB,
                                                       double clearance) const {
  std::vector<Clearance> out;
  impl_->Pose(X_WP, X_WB);
  for (const Impl::Pair& p : impl_->pairs) {
    if (p.moving) continue;
    if (std::optional<Clearance> c = impl_->PairViolation(p, clearance)) out.push_back(*c);
  }
  // Path points against the obstacles no variable moves relative to the part: per obstacle,
  // its nearest point.
  for (int k = 0; k < impl_->obstacles; ++k) {
    if (!impl_->point_checked[k] || impl_->point_moving[k]) continue;
    Clearance nearest{std::numeric_limits<double>::infinity(), "", -1};
    for (std::size_t i = 0; i < points_P.size(); ++i) {
      const double d = impl_->PointDistance(X_WP * points_P[i], Impl::kFirstObstacle + k);
      if (d < nearest.distance) {
        nearest = {
            d, std::string(kPathsBody) + "/" + impl_->bodies[Impl::kFirstObstacle + k].body.name,
            static_cast<int>(i)};
      }
    }
    if (nearest.distance < clearance) out.push_back(nearest);
  }
  SortNearestFirst(&out);
  return out;
}

Clearance CollisionWorld::QueryPoints(const std::vector<Eigen::Vector3d>& points_P,
                                      const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WB,
                                      bool moving) const {
  Clearance least{std::numeric_limits<double>::infinity(), "", -1};
  if (points_P.empty()) return least;
  impl_->Pose(X_WP, X_WB);
  // Obstacles in the order of their boxes' gaps to the points' box, as in Impl::Least: the
  // same least distance and, of equal ones, the first obstacle and point.
  const fcl::AABBd points_box = Impl::PointsBox(points_P, X_WP);
  std::vector<int> candidates;
  std::vector<double> bounds;
  for (int k = 0; k < impl_->obstacles; ++k) {
    if (!impl_->point_checked[k] || impl_->point_moving[k] != moving) continue;
    candidates.push_back(k);
    bounds.push_back(GapBound(points_box, impl_->bodies[Impl::kFirstObstacle + k].box));
  }
  int least_k = -1;
  LeastFirst(bounds, [&](int c) {
    const int k = candidates[c];
    for (std::size_t i = 0; i < points_P.size(); ++i) {
      const double d = impl_->PointDistance(X_WP * points_P[i], Impl::kFirstObstacle + k);
      if (d < least.distance || (d == least.distance && k < least_k)) {
        least = {d,
                 std::string(kPathsBody) + "/" + impl_->bodies[Impl::kFirstObstacle + k].body.name,
                 static_cast<int>(i)};
        least_k = k;
      }
    }
    return least.distance;
  });
  return least;
}

std::vector<Clearance> CollisionWorld::PointViolations(const std::vector<Eigen::Vector3d>& points_P,
                                                       const Eigen::Isometry3d& X_WP,
                                                       const Eigen::Isometry3d& X_WB,
                                                       double clearance) const {
  std::vector<Clearance> out;
  if (points_P.empty()) return out;
  impl_->Pose(X_WP, X_WB);
  // Only an obstacle whose box comes within `clearance` of the points' box can be nearer.
  const fcl::AABBd points_box = Impl::PointsBox(points_P, X_WP);
  std::vector<int> near;
  for (int k = 0; k < impl_->obstacles; ++k) {
    if (!impl_->point_checked[k]) continue;
    if (GapBound(points_box, impl_->bodies[Impl::kFirstObstacle + k].box) < clearance) {
      near.push_back(k);
    }
  }
  for (std::size_t i = 0; i < points_P.size(); ++i) {
    Clearance nearest{std::numeric_limits<double>::infinity(), "", static_cast<int>(i)};
    for (const int k : near) {
      const double d = impl_->PointDistance(X_WP * points_P[i], Impl::kFirstObstacle + k);
      if (d < nearest.distance) {
        nearest.distance = d;
        nearest.pair =
            std::string(kPathsBody) + "/" + impl_->bodies[Impl::kFirstObstacle + k].body.name;
      }
    }
    if (nearest.distance < clearance) out.push_back(nearest);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The arm.

namespace {

// A box in W around the object: its geometry's bounding sphere moved by the pose (as FCL's own
// CollisionObject::computeAABB for a rotated object), so that it holds whatever the rotation.
fcl::AABBd WorldBox(const fcl::CollisionObjectd& object) {
  const fcl::CollisionGeometryd& geometry = *object.collisionGeometry();
  const fcl::Vector3d centre = object.getTransform() * geometry.aabb_center;
  const fcl::Vector3d radius = fcl::Vector3d::Constant(geometry.aabb_radius);
  return fcl::AABBd(centre - radius, centre + radius);
}

// Whether a box or cylinder touches a mesh with its box tree: FCL's own leaf test (libccd's
// GJK, triangle against shape, both posed in W as FCL's traversal poses them) on the triangles
// of the nodes whose sphere the shape's exact signed distance does not put outside it. (FCL's
// shape-against-mesh query fits a box around the shape, a covariance and an eigen-decomposition,
// on every call: on a wide cone's refinement most of an execution's time.)
template <class ShapeT, class SignedDistance>
bool ShapeTouchesMesh(const ShapeT& shape, const fcl::Transform3d& X_WS,
                      const fcl::CollisionObjectd& mesh, const TriangleBvh& bvh,
                      const SignedDistance& signed_S) {
  const fcl::Transform3d& X_WM = mesh.getTransform();
  const Eigen::Isometry3d X_SM(Eigen::Isometry3d(X_WS.matrix()).inverse() *
                               Eigen::Isometry3d(X_WM.matrix()));
  fcl::detail::GJKSolver_libccd<double> solver;
  constexpr double kSlack = 1e-6;  // m: nodes this near are opened (GJK's own tolerance)
  return bvh.AnyNear(
      [&](const Eigen::Vector3d& centre_M, double r) { return signed_S(X_SM * centre_M) - r; },
      kSlack,
      [&](int t) {
        const Eigen::Vector3i& tri = bvh.triangle(t);
        return solver.shapeTriangleIntersect(shape, X_WS, bvh.vertex(tri[0]), bvh.vertex(tri[1]),
                                             bvh.vertex(tri[2]), X_WM);
      });
}

bool Hits(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b,
          const TriangleBvh* b_bvh = nullptr) {
  // The cheap bound first: FCL's shape-against-mesh query fits a box around the shape's
  // vertices (a covariance and an eigen-decomposition) on every call.
  if (!WorldBox(a).overlap(WorldBox(b))) return false;
  if (b_bvh != nullptr) {
    const fcl::CollisionGeometryd& g = *a.collisionGeometry();
    if (g.getNodeType() == fcl::GEOM_BOX) {
      const auto& box = static_cast<const fcl::Boxd&>(g);
      const Eigen::Vector3d half = 0.5 * box.side;
      return ShapeTouchesMesh(box, a.getTransform(), b, *b_bvh,
                              [&](const Eigen::Vector3d& p) { return BoxDistance(p, half); });
    }
    if (g.getNodeType() == fcl::GEOM_CYLINDER) {
      const auto& cylinder = static_cast<const fcl::Cylinderd&>(g);
      return ShapeTouchesMesh(cylinder, a.getTransform(), b, *b_bvh, [&](const Eigen::Vector3d& p) {
        return CylinderDistance(p, cylinder.radius, cylinder.lz);
      });
    }
  }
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
  const Eigen::Vector3d n_S = X_ST.linear().col(2);        // the TCP's z, in S
  const double c = n_S.dot(X_ST.translation()) - contact;  // keep n_S . p <= c
  constexpr double kParallel = 1e-9;
  auto shortened = [&](int axis, double half) -> std::optional<Body> {
    const double sigma = n_S[axis];
    if (std::abs(std::abs(sigma) - 1.0) > kParallel) return std::nullopt;
    // Along the axis t in [-half, half], kept where sigma t <= c.
    double lo = -half, hi = half;
    if (sigma > 0.0)
      hi = std::min(hi, c);
    else
      lo = std::max(lo, -c);
    if (!(hi > lo)) return MakeBody(name, Shape{}, Eigen::Isometry3d::Identity());
    Shape cut = shape;
    if (shape.kind == Shape::Kind::kBox)
      cut.box_size[axis] = hi - lo;
    else
      cut.height = hi - lo;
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
  // The obstacles in FCL's dynamic AABB tree (each object's user data its index), so that a
  // body is tested against those whose boxes it meets, not against every obstacle.
  fcl::DynamicAABBTreeCollisionManagerd tree;
  mutable std::vector<int> near;  // scratch of Candidates()

  // The obstacles, in scene order, whose boxes meet `body`'s as posed (a superset of those it
  // touches: the boxes hold the shapes whatever their rotation).
  const std::vector<int>& Candidates(fcl::CollisionObjectd& body) const {
    near.clear();
    body.computeAABB();
    // FCL leaves a new object's user data uninitialised: the query is told apart by address.
    struct Collect {
      const fcl::CollisionObjectd* query;
      std::vector<int>* out;
    } collect{&body, &near};
    auto callback = [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
      const auto* c = static_cast<const Collect*>(data);
      const fcl::CollisionObjectd* obstacle = a == c->query ? b : a;
      c->out->push_back(*static_cast<const int*>(obstacle->getUserData()));
      return false;  // every candidate
    };
    tree.collide(&body, &collect, callback);
    std::sort(near.begin(), near.end());
    return near;
  }
  // The first obstacle in scene order that `body` touches, or null. A capsule (`capsule_W`: the
  // same body as its segment in W) is tested against a mesh obstacle by the mesh's box tree.
  const Body* FirstHit(fcl::CollisionObjectd& body, const Segment* capsule_W = nullptr) const {
    for (const int k : Candidates(body)) {
      const Body& o = obstacles[k];
      if (capsule_W && o.bvh ? CapsuleTouches(*capsule_W, o) : Hits(body, *o.object)) return &o;
    }
    return nullptr;
  }
  // Whether the capsule (in W) meets the triangles of `mesh` (a body in W with a box tree).
  static bool CapsuleTouches(const Segment& s_W, const Body& mesh) {
    const Eigen::Isometry3d X_MW = mesh.X_FrameBody.inverse();
    return mesh.bvh->Touches(X_MW * s_W.a, X_MW * s_W.b, s_W.radius);
  }
  std::vector<int> indices;  // the user data of the tree's objects
  Body workpiece;            // in W (posed once)
  Body tool;                 // in F (X_FS), posed per query
  Body tool_near_part;       // the tool without its last `contact` (in F), against the workpiece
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
  // Box trees of the meshes the link capsules (DH models) are tested against.
  const bool capsules = !scene.robot.links.empty();
  auto tree_of = [capsules](Body& body, const Shape& shape) {
    if (capsules && body.object && shape.kind == Shape::Kind::kMesh) {
      body.bvh = internal::SharedTriangleBvh(shape.mesh);
    }
  };
  for (const Obstacle& obstacle : PlacedObstacles(scene, X_WP)) {
    impl_->obstacles.push_back(
        MakeBody(obstacle.name, obstacle.shape, obstacle.PoseInWorld(X_WP, X_WB)));
    tree_of(impl_->obstacles.back(), obstacle.shape);
  }
  impl_->indices.resize(impl_->obstacles.size());
  std::vector<fcl::CollisionObjectd*> objects;
  for (std::size_t k = 0; k < impl_->obstacles.size(); ++k) {
    impl_->indices[k] = static_cast<int>(k);
    if (fcl::CollisionObjectd* o = impl_->obstacles[k].object.get()) {
      o->setUserData(&impl_->indices[k]);
      objects.push_back(o);
    }
  }
  impl_->tree.registerObjects(objects);
  impl_->tree.setup();
  impl_->workpiece = MakeBody(std::string(kWorkpieceBody), scene.workpiece_mesh, X_WP);
  tree_of(impl_->workpiece, scene.workpiece_mesh);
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
    impl_->links.push_back(
        MakeBody("link " + std::to_string(i + 1), shape, Eigen::Isometry3d::Identity()));
    if (i + 1 == scene.robot.num_joints()) {
      // The TCP in the last joint's frame N: X_NF X_FT.
      impl_->last_link_near_part =
          TrimmedBody(impl_->links.back().name, shape, Eigen::Isometry3d::Identity(),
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
                                    const robot::KinematicsData& data, Parts parts) const {
  ArmContact contact;
  const Eigen::Isometry3d X_WF = impl_->X_WB * data.X_BJ[model.num_joints() - 1] * model.X_NF;
  // The tool against the obstacles, and but for its last `contact` (its tip works on the part)
  // against the workpiece.
  if (Body& tool = impl_->tool; tool.object && parts != Parts::kLinks) {
    tool.object->setTransform(fcl::Transform3d(X_WF * tool.X_FrameBody));
    if (const Body* obstacle = impl_->FirstHit(*tool.object)) return {"tool", obstacle->name};
    if (Body& near = impl_->tool_near_part; near.object && impl_->workpiece.object) {
      near.object->setTransform(fcl::Transform3d(X_WF * near.X_FrameBody));
      if (Hits(*near.object, *impl_->workpiece.object, impl_->workpiece.bvh.get())) {
        return {"tool", "workpiece"};
      }
    }
  }
  if (parts == Parts::kTool) return contact;
  // URDF robots: every moving link's meshes, posed by its joint frame.
  const int meshes = std::min(static_cast<int>(impl_->links.size()), model.num_joints());
  for (int i = 0; i < meshes; ++i) {
    Body& link = impl_->links[i];
    if (!link.object) continue;
    const fcl::Transform3d X_WJ(impl_->X_WB * data.X_BJ[i]);
    link.object->setTransform(X_WJ);
    if (const Body* obstacle = impl_->FirstHit(*link.object)) return {link.name, obstacle->name};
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
    fcl::CollisionObjectd link = make(s);
    const std::string name = "link " + std::to_string(i + 1);
    const auto in_world = [&](const Segment& seg) {
      return Segment{impl_->X_WB * seg.a, impl_->X_WB * seg.b, seg.radius};
    };
    const Segment s_W = in_world(s);
    if (const Body* obstacle = impl_->FirstHit(link, &s_W)) return {name, obstacle->name};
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
    if (impl_->workpiece.bvh) {
      if (Impl::CapsuleTouches(in_world(trimmed), impl_->workpiece)) return {name, "workpiece"};
      continue;
    }
    const fcl::CollisionObjectd part = make(trimmed);
    if (Hits(part, *impl_->workpiece.object)) return {name, "workpiece"};
  }
  return contact;
}

}  // namespace workcell::placement
