// The side view's geometry (io/src/figures/elevation.cc): the paths' wedge of azimuths, the wedge
// behind, and the parts of bodies within a wedge turned into the (r, z) plane.
#include "figures/elevation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "workcell/placement/tessellation.h"

namespace workcell::io {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kTol = 1e-12;
// A silhouette samples each edge at 64 points: its extreme r is within (edge / 64)^2 / r of the
// true one for these boxes.
constexpr double kSampledTol = 1e-4;

Vector2d At(double azimuth_deg, double r = 1.0) {
  return r * Vector2d(std::cos(azimuth_deg * kDeg), std::sin(azimuth_deg * kDeg));
}

struct Extent {
  double r_min = INFINITY, r_max = -INFINITY, z_min = INFINITY, z_max = -INFINITY;
};

Extent ExtentOf(const std::vector<Vector2d>& rz) {
  Extent e;
  for (const Vector2d& v : rz) {
    e.r_min = std::min(e.r_min, v.x());
    e.r_max = std::max(e.r_max, v.x());
    e.z_min = std::min(e.z_min, v.y());
    e.z_max = std::max(e.z_max, v.y());
  }
  return e;
}

// The box [lo, hi] as a closed triangle mesh.
placement::TriangleMesh Box(const Vector3d& lo, const Vector3d& hi) {
  placement::Shape shape;
  shape.kind = placement::Shape::Kind::kBox;
  shape.box_size = hi - lo;
  placement::TriangleMesh mesh = placement::ShapeMesh(shape);
  for (Vector3d& v : mesh.vertices) v += 0.5 * (lo + hi);
  return mesh;
}

TEST(ElevationTest, ThePathsWedgeIsTheNarrowestArcHoldingEveryAzimuthWidenedByThePad) {
  // Across the -180/180 seam and across 0; a point on the axis holds every azimuth.
  const AzimuthWedge across_zero = PathsWedge({At(350), At(20), At(10), {0.0, 0.0}}, 5 * kDeg);
  EXPECT_NEAR(across_zero.centre, 5 * kDeg, kTol);
  EXPECT_NEAR(across_zero.half_width, 20 * kDeg, kTol);
  const AzimuthWedge across_seam = PathsWedge({At(170), At(-170, 3.0)}, 0.0);
  EXPECT_NEAR(std::abs(across_seam.centre), kPi, kTol);
  EXPECT_NEAR(across_seam.half_width, 10 * kDeg, kTol);
  EXPECT_TRUE(across_seam.Contains(-1.0, 0.0));
  EXPECT_FALSE(across_seam.Contains(1.0, 0.0));
  // No point off the axis: the pad about azimuth 0. Points all round: the full turn.
  const AzimuthWedge none = PathsWedge({{0.0, 0.0}}, 5 * kDeg);
  EXPECT_EQ(none.centre, 0.0);
  EXPECT_NEAR(none.half_width, 5 * kDeg, kTol);
  std::vector<Vector2d> round;
  for (int k = 0; k < 36; ++k) round.push_back(At(10 * k));
  EXPECT_TRUE(PathsWedge(round, 6 * kDeg).full());
  // The largest gap, 110 deg from 90 to 200, is left out.
  const AzimuthWedge most = PathsWedge({At(0), At(90), At(200), At(300)}, 5 * kDeg);
  EXPECT_NEAR(most.centre, -35 * kDeg, kTol);
  EXPECT_NEAR(most.half_width, 130 * kDeg, kTol);
}

TEST(ElevationTest, TheWedgeBehindFacesItAcrossTheAxisWithoutOverlappingIt) {
  const AzimuthWedge narrow = OppositeWedge({10 * kDeg, 30 * kDeg});
  EXPECT_NEAR(narrow.centre, -170 * kDeg, kTol);
  EXPECT_NEAR(narrow.half_width, 30 * kDeg, kTol);
  const AzimuthWedge wide = OppositeWedge({0.0, 120 * kDeg});
  EXPECT_NEAR(wide.half_width, 60 * kDeg, kTol);
  EXPECT_EQ(OppositeWedge({0.0, kPi}).half_width, 0.0);
  EXPECT_EQ(OppositeWedge({0.0, kPi / 2}).half_width, kPi / 2);
}

TEST(ElevationTest, ABodysSilhouetteIsItsPartWithinTheWedge) {
  // A box 1 to 2 m out along x, 2 m wide: within +-10 deg the nearest point is its face at 1 m
  // and the farthest the far face's corners on the wedge's edges, 2 / cos(10 deg).
  const placement::TriangleMesh box = Box({1.0, -1.0, 0.0}, {2.0, 1.0, 0.5});
  const Extent near = ExtentOf(
      WedgeSilhouette(box.vertices, box.triangles, {0.0, 10 * kDeg}, /*holds_axis=*/false, 64));
  EXPECT_NEAR(near.r_min, 1.0, kSampledTol);
  EXPECT_NEAR(near.r_max, 2.0 / std::cos(10 * kDeg), kSampledTol);
  EXPECT_NEAR(near.z_min, 0.0, kTol);
  EXPECT_NEAR(near.z_max, 0.5, kTol);
  // The whole box within +-60 deg (three pieces of the wedge): its far corners, sqrt(5) m.
  const Extent whole =
      ExtentOf(WedgeSilhouette(box.vertices, box.triangles, {0.0, 60 * kDeg}, false, 64));
  EXPECT_NEAR(whole.r_max, std::sqrt(5.0), kSampledTol);
  // Facing away, nothing of it.
  EXPECT_LT(WedgeSilhouette(box.vertices, box.triangles, {kPi / 2, 20 * kDeg}, false, 8).size(),
            3u);
  EXPECT_LT(WedgeSilhouette(box.vertices, box.triangles, {kPi, 80 * kDeg}, false, 8).size(), 3u);
  // A pillar about the axis reaches r = 0 over its heights, and its radius on every side.
  const placement::TriangleMesh pillar = Box({-0.3, -0.3, 0.0}, {0.3, 0.3, 1.0});
  for (const double centre : {0.0, 2.0, -2.5}) {
    const Extent e =
        ExtentOf(WedgeSilhouette(pillar.vertices, pillar.triangles, {centre, 5 * kDeg}, true, 64));
    EXPECT_EQ(e.r_min, 0.0);
    EXPECT_GE(e.r_max, 0.3 - kTol);
    EXPECT_LE(e.r_max, 0.3 * std::sqrt(2.0) + kTol);
    EXPECT_NEAR(e.z_max, 1.0, kTol);
  }
}

TEST(ElevationTest, APolygonCutAtAHeightKeepsWhatIsAbove) {
  const std::vector<Vector2d> square = {{0, -1}, {2, -1}, {2, 1}, {0, 1}};
  const std::vector<Vector2d> above = AboveHeight(square, 0.0);
  const Extent e = ExtentOf(above);
  EXPECT_EQ(e.z_min, 0.0);
  EXPECT_EQ(e.z_max, 1.0);
  EXPECT_EQ(e.r_min, 0.0);
  EXPECT_EQ(e.r_max, 2.0);
  EXPECT_EQ(above.size(), 4u);
  EXPECT_TRUE(AboveHeight(square, 1.5).empty());
  EXPECT_EQ(AboveHeight(square, -INFINITY), square);
}

}  // namespace
}  // namespace workcell::io
