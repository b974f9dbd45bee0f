#include "workcell/placement/tessellation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace workcell::placement {
namespace {

constexpr double kPi = std::numbers::pi;

// Every undirected edge used by exactly two triangles, in opposite directions: a closed,
// consistently oriented surface.
bool ClosedAndOriented(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto back = directed.find({edge.second, edge.first});
    if (back == directed.end() || back->second != 1) return false;
  }
  return !directed.empty();
}

// Signed volume by the divergence theorem: positive when the triangles face outwards.
double Volume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  }
  return v;
}

TEST(TessellationTest, BoxesAndCylindersAreClosedAndFaceOutwards) {
  Shape box;
  box.kind = Shape::Kind::kBox;
  box.box_size = {0.4, 0.2, 0.1};
  const TriangleMesh b = ShapeMesh(box);
  EXPECT_EQ(b.triangles.size(), 12u);
  EXPECT_TRUE(ClosedAndOriented(b));
  EXPECT_NEAR(Volume(b), 0.4 * 0.2 * 0.1, 1e-15);

  Shape cylinder;
  cylinder.kind = Shape::Kind::kCylinder;
  cylinder.radius = 0.1;
  cylinder.height = 0.5;
  const TriangleMesh c = ShapeMesh(cylinder);
  EXPECT_TRUE(ClosedAndOriented(c));
  // A 48-gon prism: (n/2) r^2 sin(2 pi / n) h.
  EXPECT_NEAR(Volume(c), 24 * 0.01 * std::sin(2 * kPi / 48) * 0.5, 1e-12);
  EXPECT_TRUE(ShapeMesh(Shape()).triangles.empty());
}

// A capsule is closed, faces outwards, spans 2 r across and length + 2 r along z, and holds
// nearly the volume of its cylinder and sphere (inscribed: a little less); length 0 is a sphere.
TEST(TessellationTest, CapsulesAreClosedWithTheirRoundEnds) {
  for (const double length : {0.0, 0.3}) {
    const double r = 0.41;
    const TriangleMesh mesh = CapsuleMesh(r, length, 24);
    EXPECT_TRUE(ClosedAndOriented(mesh)) << length;
    Eigen::Vector3d lo = mesh.vertices[0], hi = mesh.vertices[0];
    for (const Eigen::Vector3d& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
      // Every vertex on the surface: r from the segment.
      const double z = std::clamp(v.z(), -0.5 * length, 0.5 * length);
      EXPECT_NEAR((v - Eigen::Vector3d(0, 0, z)).norm(), r, 1e-12);
    }
    EXPECT_NEAR(hi.x() - lo.x(), 2.0 * r, 1e-12);
    EXPECT_NEAR(hi.z() - lo.z(), length + 2.0 * r, 1e-12);
    const double exact = kPi * r * r * length + 4.0 / 3.0 * kPi * r * r * r;
    EXPECT_LT(Volume(mesh), exact);
    EXPECT_GT(Volume(mesh), 0.95 * exact) << length;
  }
}

TEST(TessellationTest, ConvexHullDropsInteriorPoints) {
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {1, 0},     {0.5, 0.5}, {1, 1},
                                               {0, 1}, {0.2, 0.8}, {1, 0}};
  const std::vector<Eigen::Vector2d> hull = ConvexHull(points);
  ASSERT_EQ(hull.size(), 4u);
  double area = 0.0;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d& a = hull[k];
    const Eigen::Vector2d& b = hull[(k + 1) % hull.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(area / 2, 1.0, 1e-15);  // counter-clockwise: positive
}

TEST(TessellationTest, PlacedBodiesArePosedInTheWorld) {
  Scene scene;
  Obstacle table;
  table.name = "table";
  table.shape.kind = Shape::Kind::kBox;
  table.shape.box_size = {1, 1, 1};
  table.X_AO.translation() = Eigen::Vector3d(2, 0, 0);
  scene.obstacles.push_back(table);
  PlacementResult result;
  const std::vector<PlacedBody> bodies = PlacedBodies(scene, result);
  ASSERT_EQ(bodies.size(), 1u);  // no footprint, no workpiece mesh
  EXPECT_EQ(bodies[0].name, "table");
  for (const Eigen::Vector3d& v : bodies[0].mesh_W.vertices)
    EXPECT_NEAR(std::abs(v.x() - 2), 0.5, 1e-15);
}

TEST(TessellationTest, RegionMeshSweepsEachLoopOverItsSector) {
  const Loops square = {{{0.5, 0.0}, {1.0, 0.0}, {1.0, 0.5}, {0.5, 0.5}}};
  const HpaRegion region(square, {}, -kPi / 2, kPi / 2);
  const TriangleMesh mesh = RegionMesh(region, Eigen::Isometry3d::Identity());
  // 180 degrees in 5-degree steps: 37 rings of 4 vertices, 36 x 4 quads, two caps of 2.
  EXPECT_EQ(mesh.vertices.size(), 37u * 4u);
  EXPECT_EQ(mesh.triangles.size(), 36u * 4u * 2u + 4u);
  EXPECT_TRUE(ClosedAndOriented(mesh));
  // The swept square: area 0.25 x 0.5 x centroid radius 0.75 x pi (Pappus), less the polygon's
  // chords.
  EXPECT_NEAR(Volume(mesh), 0.25 * 0.75 * kPi, 0.002);
  // Every vertex is a profile vertex turned to an azimuth within joint 1's range.
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector2d rz(std::hypot(v.x(), v.y()), v.z());
    double nearest = 1e9;
    for (const Eigen::Vector2d& p : square[0]) nearest = std::min(nearest, (p - rz).norm());
    EXPECT_LT(nearest, 1e-12) << v.transpose();
    EXPECT_LE(std::abs(std::atan2(v.y(), v.x())), kPi / 2 + 1e-12) << v.transpose();
  }
}

// The smallest triangle area of a mesh (m^2).
double SmallestArea(const TriangleMesh& mesh) {
  double smallest = 1e300;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    smallest =
        std::min(smallest, 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm());
  }
  return smallest;
}

TEST(TessellationTest, RegionMeshIsClosedForAFullTurnASectorAndALoopOnTheAxis) {
  // A non-convex loop (an L) touching the axis at r = 0, clockwise, and a convex one.
  const Loops l_shape = {{{0.0, 0.0}, {0.0, 0.6}, {0.2, 0.6}, {0.2, 0.2}, {0.7, 0.2}, {0.7, 0.0}}};
  const Loops back = {{{0.4, -0.5}, {0.9, -0.5}, {0.9, -0.2}}};
  const double kMinArea = 1e-9;  // m^2: no degenerate triangle
  for (const auto& [q_min, q_max] :
       {std::pair{-kPi, kPi}, std::pair{-2.9, 2.9}, std::pair{-1.0, 0.5}}) {
    const HpaRegion region(l_shape, back, q_min, q_max);
    const TriangleMesh mesh = RegionMesh(region, Eigen::Isometry3d::Identity());
    EXPECT_TRUE(ClosedAndOriented(mesh)) << q_min << " " << q_max;
    EXPECT_GT(SmallestArea(mesh), kMinArea) << q_min << " " << q_max;
    EXPECT_GT(Volume(mesh), 0.0);
  }
}

// Joint 1 over more than a turn (a UR's +-360 deg) with the back loops those of the front: the
// two halves are one solid, swept once (not every triangle twice, on vertices a viewer joins).
TEST(TessellationTest, RegionMeshOfTwoFullTurnsOfTheSameLoopsIsOneSurface) {
  const Loops loops = {{{0.4, -0.5}, {0.9, -0.5}, {0.9, -0.2}}};
  const TriangleMesh front_only =
      RegionMesh(HpaRegion(loops, {}, -2 * kPi, 2 * kPi), Eigen::Isometry3d::Identity());
  const TriangleMesh both =
      RegionMesh(HpaRegion(loops, loops, -2 * kPi, 2 * kPi), Eigen::Isometry3d::Identity());
  ASSERT_FALSE(front_only.triangles.empty());
  EXPECT_EQ(both.triangles.size(), front_only.triangles.size());
  EXPECT_TRUE(ClosedAndOriented(both));
  // Over less than a turn each half is its own sector, both swept.
  const TriangleMesh sectors =
      RegionMesh(HpaRegion(loops, loops, -2.9, 2.9), Eigen::Isometry3d::Identity());
  const TriangleMesh front_sector =
      RegionMesh(HpaRegion(loops, {}, -2.9, 2.9), Eigen::Isometry3d::Identity());
  EXPECT_GT(sectors.triangles.size(), front_sector.triangles.size());
}

// A profile that repeats a point to within round-off (as a smoothed boundary may, at its seam)
// and closes on its first point: the region drops the repeats, and its mesh has no ring of
// zero-area triangles.
TEST(TessellationTest, RegionMeshOfAProfileRepeatingAPointIsClosedWithoutZeroAreaTriangles) {
  const Loops repeating = {
      {{0.4, 0.0}, {0.9, 0.0}, {0.9, 1e-15}, {0.9, 0.5}, {0.4, 0.5}, {0.4, 0.0}}};
  for (const auto& [q_min, q_max] : {std::pair{-kPi, kPi}, std::pair{-1.0, 0.5}}) {
    const HpaRegion region(repeating, {}, q_min, q_max);
    const TriangleMesh mesh = RegionMesh(region, Eigen::Isometry3d::Identity());
    EXPECT_TRUE(ClosedAndOriented(mesh)) << q_min << " " << q_max;
    EXPECT_GT(SmallestArea(mesh), 1e-9) << q_min << " " << q_max;
  }
}

}  // namespace
}  // namespace workcell::placement
