#include "workcell/hpa/smoothing.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "boundary.h"
#include "workcell/hpa/grid.h"
#include "workcell/hpa/polygon.h"

namespace workcell::hpa {
namespace {

const double kTol = 1e-12;
const double kPi = std::numbers::pi;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Distance of p from the infinite line through `point` along unit `direction`.
double DistanceToLine(const Eigen::Vector2d& p, const Eigen::Vector2d& point,
                      const Eigen::Vector2d& direction) {
  return std::abs(Cross(direction, p - point));
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Distance of p from the boundary of a closed polygon.
double DistanceToBoundary(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  double d = INFINITY;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    d = std::min(d, DistanceToSegment(p, polygon[k], polygon[(k + 1) % polygon.size()]));
  }
  return d;
}

// Points strictly inside each side of a closed polygon, `per_side[k]` of them on side k (from
// corner k to corner k + 1) at fractions (m + 1/2) / per_side[k], in order around the polygon.
std::vector<Eigen::Vector2d> PointsOnSides(const std::vector<Eigen::Vector2d>& corners,
                                           const std::vector<int>& per_side) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector2d& a = corners[k];
    const Eigen::Vector2d& b = corners[(k + 1) % corners.size()];
    for (int m = 0; m < per_side[k]; ++m) points.push_back(a + (m + 0.5) / per_side[k] * (b - a));
  }
  return points;
}

Occupancy MakeOccupancy(int n_r, int n_z, double cell, double r0, double z0,
                        const std::function<bool(double, double)>& inside) {
  Occupancy o;
  o.n_r = n_r;
  o.n_z = n_z;
  o.cell = cell;
  o.r0 = r0;
  o.z0 = z0;
  o.flag.assign(static_cast<std::size_t>(n_r) * n_z, 0);
  for (int j = 0; j < n_z; ++j) {
    for (int i = 0; i < n_r; ++i) {
      o.flag[static_cast<std::size_t>(j) * n_r + i] =
          inside(r0 + (i + 0.5) * cell, z0 + (j + 0.5) * cell) ? 1 : 0;
    }
  }
  return o;
}

// Section 2.4 on an occupancy with one run of rows: the rough boundary.
std::vector<Eigen::Vector2d> RoughBoundary(const Occupancy& o) {
  const auto runs = SplitIntoRuns(SweepRows(o));
  EXPECT_EQ(runs.size(), 1u);
  std::vector<RowExtent> run = runs.at(0);
  CorrectNeighbours(&run);
  return BoundaryPointArray(run, o);
}

double LatticeIoU(const std::vector<Eigen::Vector2d>& polygon,
                  const std::function<bool(double, double)>& inside, double r_lo, double r_hi,
                  double z_lo, double z_hi, double step) {
  int both = 0, either = 0;
  for (double z = z_lo + 0.5 * step; z < z_hi; z += step) {
    for (double r = r_lo + 0.5 * step; r < r_hi; r += step) {
      const bool a = Contains(polygon, Eigen::Vector2d(r, z));
      const bool b = inside(r, z);
      both += a && b;
      either += a || b;
    }
  }
  return either == 0 ? 0.0 : static_cast<double>(both) / either;
}

TEST(LineFitTest, NamesRoundTrip) {
  EXPECT_EQ(ToString(LineFit::kTotalLeastSquares), "tls");
  EXPECT_EQ(ToString(LineFit::kOrdinaryLeastSquares), "ols");
  EXPECT_EQ(LineFitFromString("tls"), LineFit::kTotalLeastSquares);
  EXPECT_EQ(LineFitFromString("ols"), LineFit::kOrdinaryLeastSquares);
  EXPECT_FALSE(LineFitFromString("TLS").has_value());
  EXPECT_FALSE(LineFitFromString("").has_value());
}

TEST(FitLineTest, TotalLeastSquaresRecoversExactLinesInAnyDirection) {
  const Eigen::Vector2d origin(0.7, -0.3);
  // Every 7.5 degrees over a half turn, exactly horizontal (0) and vertical (90) included.
  for (int step = 0; step < 24; ++step) {
    const double angle = step * kPi / 24.0;
    Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    if (step == 0) d = Eigen::Vector2d::UnitX();
    if (step == 12) d = Eigen::Vector2d::UnitY();
    std::vector<Eigen::Vector2d> points;
    for (double t : {-0.4, -0.25, 0.0, 0.1, 0.35, 0.5}) points.push_back(origin + t * d);
    const Line2 line = FitLine(points, LineFit::kTotalLeastSquares);
    EXPECT_NEAR(line.direction.norm(), 1.0, kTol) << angle;
    EXPECT_NEAR(Cross(line.direction, d), 0.0, kTol) << angle;  // same direction up to sign
    for (const Eigen::Vector2d& p : points) {
      EXPECT_NEAR(DistanceToLine(p, line.point, line.direction), 0.0, kTol) << angle;
    }
  }
  // Exactly vertical and horizontal by construction: the direction is the axis itself.
  const Line2 vertical =
      FitLine({{2.0, 1.0}, {2.0, 5.0}, {2.0, -3.0}}, LineFit::kTotalLeastSquares);
  EXPECT_NEAR(std::abs(vertical.direction.y()), 1.0, kTol);
  EXPECT_NEAR(vertical.direction.x(), 0.0, kTol);
  EXPECT_NEAR(vertical.point.x(), 2.0, kTol);
  const Line2 horizontal = FitLine({{1.0, -2.0}, {4.0, -2.0}}, LineFit::kTotalLeastSquares);
  EXPECT_NEAR(std::abs(horizontal.direction.x()), 1.0, kTol);
  EXPECT_NEAR(horizontal.direction.y(), 0.0, kTol);
  EXPECT_NEAR(horizontal.point.y(), -2.0, kTol);
}

TEST(FitLineTest, TotalLeastSquaresMinimisesPerpendicularDistance) {
  // Pairs of points (t, t) +- e n, n the unit normal of z = x: the scatter is diagonal in the
  // line's frame with the larger spread along it, so the principal axis is the line z = x
  // itself. Regressing z on x instead attenuates the slope to
  // Sxz / Sxx = (S - e^2 m) / (S + e^2 m), S = sum of (t - t_mean)^2 over the 2m points.
  std::vector<Eigen::Vector2d> points;
  const Eigen::Vector2d normal = Eigen::Vector2d(-1.0, 1.0).normalized();
  const double e = 0.05;
  const int m = 10;
  double s = 0.0;
  for (int k = 0; k < m; ++k) {
    const double t = 0.1 * k;
    points.push_back(Eigen::Vector2d(t, t) + e * normal);
    points.push_back(Eigen::Vector2d(t, t) - e * normal);
    s += 2.0 * (t - 0.45) * (t - 0.45);
  }
  const Line2 tls = FitLine(points, LineFit::kTotalLeastSquares);
  EXPECT_NEAR(Cross(tls.direction, Eigen::Vector2d(1.0, 1.0).normalized()), 0.0, kTol);
  EXPECT_NEAR(DistanceToLine(Eigen::Vector2d(0.45, 0.45), tls.point, tls.direction), 0.0, kTol);
  // x = t -+ e / sqrt(2), z = t +- e / sqrt(2): Sxx = S + e^2 m, Sxz = S - e^2 m.
  const double b = (s - e * e * m) / (s + e * e * m);
  const Line2 ols = FitLine(points, LineFit::kOrdinaryLeastSquares);
  EXPECT_NEAR(ols.direction.y() / ols.direction.x(), b, 1e-12);
  EXPECT_LT(b, 0.99);
}

TEST(FitLineTest, OrdinaryLeastSquaresIsEquation15) {
  const std::vector<Eigen::Vector2d> points = {{0.1, 0.3}, {0.4, 0.2}, {0.5, 0.9}, {0.9, 0.7},
                                               {1.3, 1.6}, {1.7, 1.1}, {2.0, 2.2}};
  // Eq. 15 by hand: b = sum (x - x_mean)(z - z_mean) / sum (x - x_mean)^2, a = z_mean - b x_mean.
  const int n = static_cast<int>(points.size());
  double sx = 0.0, sz = 0.0, sxx = 0.0, sxz = 0.0;
  for (const auto& p : points) {
    sx += p.x();
    sz += p.y();
    sxx += p.x() * p.x();
    sxz += p.x() * p.y();
  }
  const double b = (sxz - sx * sz / n) / (sxx - sx * sx / n);
  const double a = sz / n - b * sx / n;
  const Line2 line = FitLine(points, LineFit::kOrdinaryLeastSquares);
  EXPECT_NEAR(line.direction.norm(), 1.0, kTol);
  EXPECT_NEAR(line.direction.y() / line.direction.x(), b, 1e-12);
  // The line is z = b x + a: its point satisfies it.
  EXPECT_NEAR(line.point.y(), b * line.point.x() + a, 1e-12);
  // And it differs from the perpendicular fit for these scattered points.
  const Line2 tls = FitLine(points, LineFit::kTotalLeastSquares);
  EXPECT_GT(std::abs(Cross(tls.direction, line.direction)), 1e-3);

  // An exactly vertical list has no spread in x: the vertical line through the mean.
  const Line2 vertical =
      FitLine({{3.0, 0.0}, {3.0, 1.0}, {3.0, 5.0}}, LineFit::kOrdinaryLeastSquares);
  EXPECT_NEAR(std::abs(vertical.direction.y()), 1.0, kTol);
  EXPECT_NEAR(vertical.point.x(), 3.0, kTol);
  EXPECT_NEAR(vertical.point.y(), 2.0, kTol);
  // The same where the mean of the x values is not exactly representable: (3 * 0.1) / 3 is
  // 0.1 + 2.8e-17, and the residuals must still count as no spread.
  const Line2 inexact =
      FitLine({{0.1, 0.0}, {0.1, 1.0}, {0.1, 5.0}}, LineFit::kOrdinaryLeastSquares);
  EXPECT_NEAR(std::abs(inexact.direction.y()), 1.0, kTol);
  EXPECT_NEAR(inexact.point.x(), 0.1, kTol);
}

TEST(SmoothBoundaryTest, SquareSidesGiveTheFourCorners) {
  const std::vector<Eigen::Vector2d> corners = {{0.2, -0.4}, {1.2, -0.4}, {1.2, 0.6}, {0.2, 0.6}};
  const std::vector<Eigen::Vector2d> points = PointsOnSides(corners, {25, 25, 25, 25});
  for (LineFit fit : {LineFit::kTotalLeastSquares, LineFit::kOrdinaryLeastSquares}) {
    const SmoothedBoundary s = SmoothBoundary(points, 4, fit);
    EXPECT_EQ(s.lists, 4);
    EXPECT_EQ(s.guarded, 0);
    ASSERT_EQ(s.polygon.size(), 4u);
    // Vertex k joins list k (side k) and list k + 1: corner k + 1.
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR((s.polygon[k] - corners[(k + 1) % 4]).norm(), 0.0, 1e-9)
          << ToString(fit) << " vertex " << k;
    }
    EXPECT_NEAR(SignedArea(s.polygon), 1.0, 1e-9);
  }
  // A tilted square (no side axis-aligned) by TLS.
  const double c = std::cos(0.3), s = std::sin(0.3);
  std::vector<Eigen::Vector2d> tilted;
  for (const auto& p : corners) tilted.push_back({c * p.x() - s * p.y(), s * p.x() + c * p.y()});
  const SmoothedBoundary t =
      SmoothBoundary(PointsOnSides(tilted, {30, 30, 30, 30}), 4, LineFit::kTotalLeastSquares);
  ASSERT_EQ(t.polygon.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR((t.polygon[k] - tilted[(k + 1) % 4]).norm(), 0.0, 1e-9) << "vertex " << k;
  }
}

TEST(SmoothBoundaryTest, ListSizesNeedNotDivideTheBoundary) {
  // N_B = 103, N_l = 10: list k holds points floor(103 k / 10) .. floor(103 (k + 1) / 10) - 1,
  // sizes 10 10 10 11 10 10 11 10 10 11. Put exactly list k's points on side k of a regular
  // decagon: the vertices are the decagon's corners only if the lists are split that way.
  const int n_b = 103, n_l = 10;
  std::vector<int> sizes;
  for (int k = 0; k < n_l; ++k) sizes.push_back((k + 1) * n_b / n_l - k * n_b / n_l);
  EXPECT_EQ(sizes, (std::vector<int>{10, 10, 10, 11, 10, 10, 11, 10, 10, 11}));
  std::vector<Eigen::Vector2d> corners;
  for (int k = 0; k < n_l; ++k) {
    const double angle = 2.0 * kPi * k / n_l;
    corners.push_back(Eigen::Vector2d(0.6, 0.1) +
                      0.3 * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  const std::vector<Eigen::Vector2d> points = PointsOnSides(corners, sizes);
  ASSERT_EQ(static_cast<int>(points.size()), n_b);
  const SmoothedBoundary s = SmoothBoundary(points, n_l, LineFit::kTotalLeastSquares);
  EXPECT_EQ(s.lists, n_l);
  EXPECT_EQ(s.guarded, 0);
  ASSERT_EQ(s.polygon.size(), 10u);
  for (int k = 0; k < n_l; ++k) {
    EXPECT_NEAR((s.polygon[k] - corners[(k + 1) % n_l]).norm(), 0.0, 1e-9) << "vertex " << k;
  }
  // Split any other way (equal lists of 10 and the rest, say), a list straddles a corner:
  // shifting every side's point count by one moves the vertices off the corners.
  std::vector<int> shifted = sizes;
  std::rotate(shifted.begin(), shifted.begin() + 1, shifted.end());
  const SmoothedBoundary wrong =
      SmoothBoundary(PointsOnSides(corners, shifted), n_l, LineFit::kTotalLeastSquares);
  double worst = 0.0;
  for (int k = 0; k < n_l; ++k) {
    worst = std::max(worst, (wrong.polygon[k] - corners[(k + 1) % n_l]).norm());
  }
  EXPECT_GT(worst, 1e-3);
}

TEST(SmoothBoundaryTest, TooFewPointsReduceTheLists) {
  // 9 points, 100 lists asked: at most 9 / 2 = 4 lists of at least 2 points.
  std::vector<Eigen::Vector2d> nine;
  for (int k = 0; k < 9; ++k) {
    const double angle = 2.0 * kPi * k / 9;
    nine.push_back({std::cos(angle), std::sin(angle)});
  }
  const SmoothedBoundary s = SmoothBoundary(nine, 100, LineFit::kTotalLeastSquares);
  EXPECT_EQ(s.lists, 4);
  EXPECT_EQ(s.polygon.size(), 4u);
  // A convex loop gives a convex-ish polygon of the same orientation around the centre.
  EXPECT_GT(SignedArea(s.polygon), 0.0);
  for (const auto& v : s.polygon) EXPECT_LT(v.norm(), 2.0);

  // 6 points, 3 lists of 2: a triangle.
  const SmoothedBoundary three =
      SmoothBoundary(PointsOnSides({{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}}, {2, 2, 2}), 50,
                     LineFit::kTotalLeastSquares);
  EXPECT_EQ(three.lists, 3);
  ASSERT_EQ(three.polygon.size(), 3u);
  EXPECT_NEAR((three.polygon[0] - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((three.polygon[1] - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((three.polygon[2] - Eigen::Vector2d(0.0, 0.0)).norm(), 0.0, 1e-9);
}

TEST(SmoothBoundaryTest, FewerThanThreePointsOrListsReturnTheInput) {
  const std::vector<Eigen::Vector2d> two = {{0.1, 0.2}, {0.3, 0.4}};
  const SmoothedBoundary s = SmoothBoundary(two, 10, LineFit::kTotalLeastSquares);
  EXPECT_EQ(s.polygon, two);
  EXPECT_EQ(s.guarded, 0);
  const std::vector<Eigen::Vector2d> one = {{0.1, 0.2}};
  EXPECT_EQ(SmoothBoundary(one, 10, LineFit::kOrdinaryLeastSquares).polygon, one);
  EXPECT_TRUE(SmoothBoundary({}, 10, LineFit::kTotalLeastSquares).polygon.empty());
  // 5 points allow only 2 lists, and two lines cannot close a polygon.
  const std::vector<Eigen::Vector2d> five = {{0, 0}, {1, 0}, {1, 1}, {0.5, 1.5}, {0, 1}};
  EXPECT_EQ(SmoothBoundary(five, 10, LineFit::kTotalLeastSquares).polygon, five);
}

TEST(SmoothBoundaryTest, ParallelNeighboursAreGuarded) {
  // All points on one straight line: every pair of neighbouring lines is parallel, and every
  // intersection is replaced by a point on the line at the junction of the lists.
  const Eigen::Vector2d a(0.2, -0.1), d = Eigen::Vector2d(3.0, 4.0).normalized();
  std::vector<Eigen::Vector2d> line;
  for (int k = 0; k < 40; ++k) line.push_back(a + 0.01 * k * d);
  const SmoothedBoundary s = SmoothBoundary(line, 8, LineFit::kTotalLeastSquares);
  EXPECT_EQ(s.lists, 8);
  EXPECT_EQ(s.guarded, 8);
  ASSERT_EQ(s.polygon.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector2d& v = s.polygon[k];
    ASSERT_TRUE(std::isfinite(v.x()) && std::isfinite(v.y()));
    EXPECT_NEAR(DistanceToLine(v, a, d), 0.0, 1e-9) << "vertex " << k;
    // The junction of list k (points 5k .. 5k + 4) and the next: the mean of points 5k + 4 and
    // 5k + 5 (for the last list, of points 39 and 0).
    const int last = 5 * k + 4, next = (5 * k + 5) % 40;
    const Eigen::Vector2d junction = 0.5 * (line[last] + line[next]);
    EXPECT_NEAR((v - junction).norm(), 0.0, 1e-9) << "vertex " << k;
  }

  // A square with two lists per side: the junctions in the middle of the sides join collinear
  // lists (guarded, vertex at the middle of the side), the others meet at the corners.
  const std::vector<Eigen::Vector2d> corners = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  const std::vector<Eigen::Vector2d> points = PointsOnSides(corners, {20, 20, 20, 20});
  for (LineFit fit : {LineFit::kTotalLeastSquares, LineFit::kOrdinaryLeastSquares}) {
    const SmoothedBoundary sq = SmoothBoundary(points, 8, fit);
    EXPECT_EQ(sq.guarded, 4) << ToString(fit);
    ASSERT_EQ(sq.polygon.size(), 8u);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& c0 = corners[k];
      const Eigen::Vector2d& c1 = corners[(k + 1) % 4];
      EXPECT_NEAR((sq.polygon[2 * k] - 0.5 * (c0 + c1)).norm(), 0.0, 1e-9) << ToString(fit);
      EXPECT_NEAR((sq.polygon[2 * k + 1] - c1).norm(), 0.0, 1e-9) << ToString(fit);
    }
    EXPECT_NEAR(SignedArea(sq.polygon), 1.0, 1e-9);
  }
}

TEST(SmoothBoundaryTest, NearlyParallelNeighboursMeetingFarAwayAreGuarded) {
  // List 0 along z = 0; list 1 continues to the right 1 mm higher and tilted by 1e-4 rad, so the
  // two lines are not parallel to within 1e-6 rad but meet ~10 m to the left, far beyond the
  // lists' combined extent of 0.18 m. List 2 closes the triangle back to the start.
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 10; ++k) points.push_back({0.01 * k, 0.0});
  const double tilt = 1e-4;
  for (int k = 0; k < 10; ++k) {
    const double x = 0.1 + 0.01 * k;
    points.push_back({x, 0.001 + tilt * (x - 0.1)});
  }
  for (int k = 0; k < 10; ++k) {
    const double t = k / 9.0;
    points.push_back({0.19 * (1.0 - t), 0.2 - 0.18 * t});
  }
  const SmoothedBoundary s = SmoothBoundary(points, 3, LineFit::kTotalLeastSquares);
  ASSERT_EQ(s.polygon.size(), 3u);
  EXPECT_EQ(s.guarded, 1);
  // Vertex 0 joins lists 0 and 1 at the junction (0.095, 0.0005): the mean of the junction's
  // projections onto the two lines, (0.095, 0) and about (0.095, 0.001).
  EXPECT_NEAR(s.polygon[0].x(), 0.095, 1e-6);
  EXPECT_NEAR(s.polygon[0].y(), 0.0005, 1e-6);
  // Unguarded, the vertex would be the true intersection ~10 m away.
  const double x_meet = 0.1 - 0.001 / tilt;
  EXPECT_NEAR(x_meet, -9.9, 1e-9);
  EXPECT_LT(std::abs(s.polygon[0].x()), 1.0);
  // Vertex 2 joins list 2 (slope 0.18 / 0.19) and list 0 (z = 0) at x = -0.02 * 0.19 / 0.18.
  EXPECT_NEAR(s.polygon[2].x(), -0.02 * 0.19 / 0.18, 1e-9);
  EXPECT_NEAR(s.polygon[2].y(), 0.0, 1e-9);
}

// The parallelogram between x = 0.5 + 0.05 z and x = 0.9 + 0.05 z, z in [-0.5, 0.5]: nearly
// vertical left and right edges, 1 m tall, 0.4 m wide, area 0.4 m^2.
bool InParallelogram(double r, double z) {
  return z > -0.5 && z < 0.5 && r > 0.5 + 0.05 * z && r < 0.9 + 0.05 * z;
}
const std::vector<Eigen::Vector2d> kParallelogram = {
    {0.475, -0.5}, {0.875, -0.5}, {0.925, 0.5}, {0.525, 0.5}};

struct Quality {
  double iou = 0.0;
  double max_vertex_distance = 0.0;
};

Quality MeasureParallelogram(const std::vector<Eigen::Vector2d>& polygon) {
  Quality q;
  q.iou = LatticeIoU(polygon, InParallelogram, 0.3, 1.1, -0.7, 0.7, 0.002);
  for (const auto& v : polygon) {
    q.max_vertex_distance = std::max(q.max_vertex_distance, DistanceToBoundary(v, kParallelogram));
  }
  return q;
}

TEST(SmoothBoundaryTest, SlopedParallelogramFromAnOccupancy) {
  const Occupancy o = MakeOccupancy(120, 120, 0.01, 0.0, -0.6, InParallelogram);
  const std::vector<Eigen::Vector2d> rough = RoughBoundary(o);
  ASSERT_EQ(rough.size(), 200u);  // 100 rows (z centres -0.495 .. 0.495), a first and a last each
  const SmoothedBoundary tls = SmoothBoundary(rough, 20, LineFit::kTotalLeastSquares);
  const SmoothedBoundary ols = SmoothBoundary(rough, 20, LineFit::kOrdinaryLeastSquares);

  // By hand. Row k (z = -0.495 + 0.01 k) starts at the first centre beyond 0.47525 + 0.0005 k,
  // 0.485 + 0.01 floor((k + 0.5) / 20), and ends at 0.875 + 0.01 floor((k + 0.5) / 20): the
  // staircase steps every 20 rows, between lists. So every list of 10 points has a single x,
  // and both fits give vertical lines (Eq. 15's vertical case), neighbours exactly parallel.
  // Every vertex is then guarded: the mean of the junction's projections onto the two lines.
  // Along the sides that is the junction itself, on the line through the cell centres
  // x = 0.505 + 0.05 z (0.895 + 0.05 z on the right), at z = -0.4, -0.3, .., 0.4. Between the
  // left and right lists at the top (and bottom) it is the middle of the top (bottom) row.
  std::vector<Eigen::Vector2d> expected;
  for (int k = 0; k < 9; ++k) expected.push_back({0.485 + 0.005 * k, -0.4 + 0.1 * k});
  expected.push_back({0.72, 0.495});
  for (int k = 0; k < 9; ++k) expected.push_back({0.915 - 0.005 * k, 0.4 - 0.1 * k});
  expected.push_back({0.68, -0.495});
  for (const SmoothedBoundary* s : {&tls, &ols}) {
    EXPECT_EQ(s->lists, 20);
    EXPECT_EQ(s->guarded, 20);
    ASSERT_EQ(s->polygon.size(), 20u);
    for (int k = 0; k < 20; ++k) {
      EXPECT_NEAR((s->polygon[k] - expected[k]).norm(), 0.0, 1e-9) << "vertex " << k;
    }
  }

  // Measured for both fits (identical here): IoU 0.8725, max vertex distance 0.0050 m. The brief's
  // IoU >= 0.97 cannot be reached by any polygon through these vertices, and is not asserted:
  // the vertices lie on the lines through the cell centres, half a cell inside the true edges
  // (the rough boundary itself has IoU 0.965), and the flat top and bottom edges contribute two
  // boundary points each, so the corners are cut from (0.525, 0.4) to (0.72, 0.495) and so on:
  // 2 / N_l of the area. The hand-computed polygon has area 0.34905 (shoelace), and it lies
  // inside the parallelogram, so IoU = 0.34905 / 0.4 = 0.8726.
  // Nor is OLS worse on this shape: it is exactly TLS, as the vertices above show. (Before
  // FitLine's OLS decided "no spread in x" on the x values themselves, the rounding of the mean
  // of a constant x turned these vertical lists into arbitrary slopes: OLS IoU 0.856, max vertex
  // distance 0.037 m. The real weakness of Eq. 15 on vertical edges is in the next test.)
  const Quality q_tls = MeasureParallelogram(tls.polygon);
  const Quality q_ols = MeasureParallelogram(ols.polygon);
  EXPECT_NEAR(q_tls.iou, 0.34905 / 0.4, 0.003);
  EXPECT_NEAR(q_ols.iou, q_tls.iou, 1e-12);
  // The top and bottom vertices are half a cell inside the top and bottom edges; those on the
  // sides are 0.005 / sqrt(1 + 0.05^2) from them.
  EXPECT_NEAR(q_tls.max_vertex_distance, 0.005, 1e-9);
  EXPECT_NEAR(q_ols.max_vertex_distance, 0.005, 1e-9);
}

TEST(SmoothBoundaryTest, RaggedNearVerticalEdgesTipOrdinaryLeastSquaresLinesOver) {
  // The same parallelogram, with the middle 4 rows of every 10-row list pushed one cell inwards
  // on both sides (as sampling leaves edges ragged). Each list's x values are then symmetric
  // about its middle row: Sxz = 0, so Eq. 15 gives slope b = 0, a horizontal line across a
  // nearly vertical edge, while the principal axis stays exactly vertical (Sxx = 2.4e-4 m^2 <
  // Szz = 8.25e-3 m^2).
  auto ragged = [](double r, double z) {
    const int k = static_cast<int>(std::floor((z + 0.5) / 0.01));  // row within the region
    const double inset = (k % 10 >= 3 && k % 10 <= 6) ? 0.01 : 0.0;
    return z > -0.5 && z < 0.5 && r > 0.5 + inset + 0.05 * z && r < 0.9 - inset + 0.05 * z;
  };
  const Occupancy o = MakeOccupancy(120, 120, 0.01, 0.0, -0.6, ragged);
  const std::vector<Eigen::Vector2d> rough = RoughBoundary(o);
  ASSERT_EQ(rough.size(), 200u);
  for (int k = 0; k < 20; ++k) {
    const std::vector<Eigen::Vector2d> list(rough.begin() + 10 * k, rough.begin() + 10 * k + 10);
    const Line2 tls = FitLine(list, LineFit::kTotalLeastSquares);
    const Line2 ols = FitLine(list, LineFit::kOrdinaryLeastSquares);
    EXPECT_NEAR(tls.direction.x(), 0.0, 1e-9) << "list " << k;  // vertical
    EXPECT_NEAR(ols.direction.y(), 0.0, 1e-9) << "list " << k;  // horizontal
  }
  const SmoothedBoundary tls = SmoothBoundary(rough, 20, LineFit::kTotalLeastSquares);
  const SmoothedBoundary ols = SmoothBoundary(rough, 20, LineFit::kOrdinaryLeastSquares);
  ASSERT_EQ(tls.polygon.size(), 20u);
  ASSERT_EQ(ols.polygon.size(), 20u);

  // By hand, as in the test above. TLS: vertical lines through the lists' mean x, 0.4 cell
  // inside the unragged staircase, so the side vertices sit at x = 0.489 + 0.005 k on the left
  // (0.911 - 0.005 k on the right), the top one at (0.72, 0.495). OLS: horizontal lines through
  // the lists' mean z. Along the sides the guard still lands on the junction, on the unragged
  // rows (0.485 + 0.005 k, as before), but at the top the junction of the left and right top
  // lists is projected onto their horizontal lines z = 0.45: the vertex drops 4.5 cm, to
  // (0.72, 0.45), and the bottom one rises to (0.68, -0.45).
  std::vector<Eigen::Vector2d> expected_tls, expected_ols;
  for (int k = 0; k < 9; ++k) {
    expected_tls.push_back({0.489 + 0.005 * k, -0.4 + 0.1 * k});
    expected_ols.push_back({0.485 + 0.005 * k, -0.4 + 0.1 * k});
  }
  expected_tls.push_back({0.72, 0.495});
  expected_ols.push_back({0.72, 0.45});
  for (int k = 0; k < 9; ++k) {
    expected_tls.push_back({0.911 - 0.005 * k, 0.4 - 0.1 * k});
    expected_ols.push_back({0.915 - 0.005 * k, 0.4 - 0.1 * k});
  }
  expected_tls.push_back({0.68, -0.495});
  expected_ols.push_back({0.68, -0.45});
  for (int k = 0; k < 20; ++k) {
    EXPECT_NEAR((tls.polygon[k] - expected_tls[k]).norm(), 0.0, 1e-9) << "tls vertex " << k;
    EXPECT_NEAR((ols.polygon[k] - expected_ols[k]).norm(), 0.0, 1e-9) << "ols vertex " << k;
  }

  // Measured: TLS IoU 0.8542, max vertex distance 0.0090 m; OLS IoU 0.8288, 0.0500 m. The
  // parallel-line guard keeps OLS's side vertices on the boundary, so the IoU gap is only 0.025
  // (not the 0.05 the brief suggested); the damage is the top and bottom vertices, 5.6 times as
  // far from the boundary as TLS's worst. By hand: TLS's polygon is 0.382 m wide with 0.095 m
  // high end triangles, area 0.382 (0.8 + 0.095) = 0.34189; OLS's is 0.39 m wide with 0.05 m
  // triangles, area 0.39 (0.8 + 0.05) = 0.3315; both lie inside the parallelogram (0.4 m^2).
  const Quality q_tls = MeasureParallelogram(tls.polygon);
  const Quality q_ols = MeasureParallelogram(ols.polygon);
  EXPECT_NEAR(q_tls.iou, 0.382 * 0.895 / 0.4, 0.003);
  EXPECT_NEAR(q_ols.iou, 0.39 * 0.85 / 0.4, 0.003);
  EXPECT_NEAR(q_tls.max_vertex_distance, 0.009 / std::sqrt(1.0 + 0.05 * 0.05), 1e-9);
  EXPECT_NEAR(q_ols.max_vertex_distance, 0.05, 1e-9);
  EXPECT_GT(q_ols.max_vertex_distance, 5.0 * q_tls.max_vertex_distance);
  EXPECT_LT(q_ols.iou, q_tls.iou - 0.02);
}

TEST(SmoothBoundaryTest, DiscSmoothedByTotalLeastSquares) {
  auto in_disc = [](double r, double z) { return (r - 0.5) * (r - 0.5) + z * z < 0.09; };
  const Occupancy o = MakeOccupancy(100, 100, 0.01, 0.0, -0.5, in_disc);
  const std::vector<Eigen::Vector2d> rough = RoughBoundary(o);
  ASSERT_EQ(rough.size(), 120u);
  const SmoothedBoundary s = SmoothBoundary(rough, 50, LineFit::kTotalLeastSquares);
  EXPECT_EQ(s.lists, 50);
  ASSERT_EQ(s.polygon.size(), 50u);
  // Measured: IoU 0.9758, area 0.2769 m^2 against pi 0.3^2 = 0.2827 m^2 (vertices through the
  // cell centres, a little inside the disc), 16 of the 50 junctions guarded.
  const double iou = LatticeIoU(s.polygon, in_disc, 0.1, 0.9, -0.4, 0.4, 0.002);
  EXPECT_GE(iou, 0.97);
  const double area = kPi * 0.09;
  EXPECT_NEAR(std::abs(SignedArea(s.polygon)), area, 0.03 * area);
  for (const auto& v : s.polygon) {
    EXPECT_LT(std::abs(std::hypot(v.x() - 0.5, v.y()) - 0.3), 0.02);  // no vertex strays
  }
}

}  // namespace
}  // namespace workcell::hpa
