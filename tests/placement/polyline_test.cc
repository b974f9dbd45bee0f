#include "workcell/placement/polyline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "workcell/common/input_error.h"

namespace workcell::placement {
namespace {

Polyline MakePolyline(std::vector<Eigen::Vector3d> points, bool closed) {
  Polyline polyline;
  polyline.name = "test";
  polyline.points_P = std::move(points);
  polyline.closed = closed;
  return polyline;
}

TEST(DensifyTest, HandComputedOpenPolyline) {
  // Segment lengths 1 and 0.5 at spacing 0.3: ceil(3.33) = 4 and ceil(1.67) = 2 pieces.
  const Polyline polyline = MakePolyline({{0, 0, 0}, {1, 0, 0}, {1, 0.5, 0}}, /*closed=*/false);
  const std::vector<Eigen::Vector3d> points = Densify(polyline, 0.3);
  const std::vector<Eigen::Vector3d> expected = {{0, 0, 0}, {0.25, 0, 0}, {0.5, 0, 0}, {0.75, 0, 0},
                                                 {1, 0, 0}, {1, 0.25, 0}, {1, 0.5, 0}};
  EXPECT_EQ(points, expected);
}

TEST(DensifyAxesTest, AxesFollowThePointsInterpolatedAndNormalised) {
  // The same subdivision as HandComputedOpenPolyline; the axis turns from -z to +x on the first
  // segment and stays +x on the second.
  Polyline polyline = MakePolyline({{0, 0, 0}, {1, 0, 0}, {1, 0.5, 0}}, /*closed=*/false);
  polyline.axes_P = {{0, 0, -1}, {1, 0, 0}, {1, 0, 0}};
  const std::vector<Eigen::Vector3d> axes = DensifyAxes(polyline, 0.3);
  ASSERT_EQ(axes.size(), Densify(polyline, 0.3).size());
  const double tol = 1e-15;
  EXPECT_LT((axes[0] - Eigen::Vector3d(0, 0, -1)).norm(), tol);
  EXPECT_LT((axes[2] - Eigen::Vector3d(1, 0, -1).normalized()).norm(), tol);  // half way
  EXPECT_LT((axes[1] - Eigen::Vector3d(0.25, 0, -0.75).normalized()).norm(), tol);
  for (std::size_t i = 4; i < axes.size(); ++i) EXPECT_EQ(axes[i], Eigen::Vector3d(1, 0, 0));
  polyline.axes_P.clear();
  EXPECT_TRUE(DensifyAxes(polyline, 0.3).empty());
}

TEST(DensifyAxesTest, ClosedPolylineInterpolatesTheClosingSegment) {
  Polyline polyline = MakePolyline({{0, 0, 0}, {1, 0, 0}}, /*closed=*/true);
  polyline.axes_P = {{0, 0, -1}, {0, 0, 1}};
  // Opposite axes: no mean direction half way, the nearer vertex's axis.
  const std::vector<Eigen::Vector3d> axes = DensifyAxes(polyline, 0.5);
  ASSERT_EQ(axes.size(), 4u);
  EXPECT_EQ(axes[1], Eigen::Vector3d(0, 0, 1));   // t = 0.5 of segment 1 -> the far vertex's
  EXPECT_EQ(axes[2], Eigen::Vector3d(0, 0, 1));   // vertex 2
  EXPECT_EQ(axes[3], Eigen::Vector3d(0, 0, -1));  // back towards vertex 1
}

TEST(DensifyTest, SpacingThatDividesTheSegmentExactly) {
  const Polyline polyline = MakePolyline({{0, 0, 0}, {0, 0, 1}}, false);
  const std::vector<Eigen::Vector3d> points = Densify(polyline, 0.25);
  ASSERT_EQ(points.size(), 5u);  // ceil(4) - 1 = 3 interior points
  EXPECT_EQ(points[2], Eigen::Vector3d(0, 0, 0.5));
}

TEST(DensifyTest, ClosedPolylineIncludesTheClosingSegmentOnce) {
  const Polyline square =
      MakePolyline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, /*closed=*/true);
  const std::vector<Eigen::Vector3d> points = Densify(square, 0.5);
  const std::vector<Eigen::Vector3d> expected = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {1, 0.5, 0},
                                                 {1, 1, 0}, {0.5, 1, 0}, {0, 1, 0}, {0, 0.5, 0}};
  EXPECT_EQ(points, expected);
  // A spacing longer than every side adds nothing and does not repeat the first vertex.
  EXPECT_EQ(Densify(square, 2.0), square.points_P);
}

TEST(DensifyTest, SpacingBoundHoldsAndVerticesStayInOrder) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  for (const bool closed : {false, true}) {
    std::vector<Eigen::Vector3d> vertices;
    for (int i = 0; i < 20; ++i) {
      vertices.emplace_back(coordinate(random), coordinate(random), coordinate(random));
    }
    const Polyline polyline = MakePolyline(vertices, closed);
    constexpr double kSpacing = 0.07;
    const std::vector<Eigen::Vector3d> points = Densify(polyline, kSpacing);
    const std::size_t n = points.size();
    for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      EXPECT_LE((points[(i + 1) % n] - points[i]).norm(), kSpacing * (1 + 1e-12)) << i;
    }
    // Every vertex appears once, in order; the open polyline ends on its last vertex.
    std::size_t next = 0;
    for (const Eigen::Vector3d& p : points) {
      if (next < vertices.size() && p == vertices[next]) ++next;
    }
    EXPECT_EQ(next, vertices.size());
    EXPECT_EQ(points.front(), vertices.front());
    EXPECT_EQ(points.back() == vertices.back(), !closed);
    // Each segment gets exactly ceil(L / spacing) - 1 interior points.
    std::size_t expected = vertices.size();
    for (std::size_t i = 0; i + 1 < vertices.size() + (closed ? 1 : 0); ++i) {
      const double length = (vertices[(i + 1) % vertices.size()] - vertices[i]).norm();
      expected += static_cast<std::size_t>(std::ceil(length / kSpacing)) - 1;
    }
    EXPECT_EQ(n, expected);
    EXPECT_EQ(DensifiedSize(polyline, kSpacing), n);
  }
}

TEST(DensifyTest, RepeatedVertexAndTinyPolylines) {
  EXPECT_EQ(Densify(MakePolyline({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}, false), 1.0).size(), 3u);
  EXPECT_EQ(Densify(MakePolyline({{1, 2, 3}}, false), 0.1).size(), 1u);
  EXPECT_TRUE(Densify(MakePolyline({}, true), 0.1).empty());
  EXPECT_EQ(DensifiedSize(MakePolyline({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}, false), 1.0), 3u);
  EXPECT_EQ(DensifiedSize(MakePolyline({{1, 2, 3}}, false), 0.1), 1u);
  EXPECT_EQ(DensifiedSize(MakePolyline({}, true), 0.1), 0u);
}

TEST(DensifyTest, NonPositiveSpacingThrows) {
  const Polyline polyline = MakePolyline({{0, 0, 0}, {1, 0, 0}}, false);
  EXPECT_THROW(Densify(polyline, 0.0), std::logic_error);
  EXPECT_THROW(Densify(polyline, -0.1), std::logic_error);
  EXPECT_THROW(Densify(polyline, std::numeric_limits<double>::quiet_NaN()), std::logic_error);
}

TEST(DensifyTest, ASegmentThatNeedsTooManyPointsIsBadInput) {
  const Polyline polyline = MakePolyline({{0, 0, 0}, {4e5, 0, 0}}, false);
  try {
    Densify(polyline, 0.001);
    FAIL() << "a 400 km segment at 1 mm was densified";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test: segment 1 is 400000 m long"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DensifiedSize(polyline, 0.001), InputError);
}

}  // namespace
}  // namespace workcell::placement
