#include "boundary.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include "workcell/hpa/grid.h"
#include "workcell/hpa/hpa.h"
#include "workcell/hpa/polygon.h"

namespace workcell::hpa {
namespace {

const double kTol = 1e-12;
const double kPi = std::numbers::pi;

// Flags the cells whose centres satisfy `inside`.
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
      const double r = r0 + (i + 0.5) * cell;
      const double z = z0 + (j + 0.5) * cell;
      o.flag[static_cast<std::size_t>(j) * n_r + i] = inside(r, z) ? 1 : 0;
    }
  }
  return o;
}

// The columns whose centres r0 + (i + 1/2) cell lie beyond or before a bound, solved for i.
int FirstColumnAbove(double bound, double cell, double r0) {  // least i with centre > bound
  return static_cast<int>(std::floor((bound - r0) / cell - 0.5)) + 1;
}
int LastColumnBelow(double bound, double cell, double r0) {  // greatest i with centre < bound
  return static_cast<int>(std::ceil((bound - r0) / cell - 0.5)) - 1;
}

// Fraction of a fine lattice over [r_lo, r_hi] x [z_lo, z_hi] where `polygon` and `inside`
// agree on membership, as intersection over union.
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

// The disc (r - 0.5)^2 + z^2 < 0.3^2 on a 1 m x 1 m lattice of 1 cm cells, z0 = -0.5.
const double kDiscR = 0.5, kDiscZ = 0.0, kDiscRadius = 0.3, kCell = 0.01;
bool InDisc(double r, double z) {
  return (r - kDiscR) * (r - kDiscR) + (z - kDiscZ) * (z - kDiscZ) < kDiscRadius * kDiscRadius;
}
Occupancy DiscOccupancy() { return MakeOccupancy(100, 100, kCell, 0.0, -0.5, InDisc); }

std::vector<RowExtent> Rows(const std::vector<std::pair<int, int>>& first_last, int row0 = 0) {
  std::vector<RowExtent> rows;
  for (std::size_t k = 0; k < first_last.size(); ++k) {
    rows.push_back({row0 + static_cast<int>(k), first_last[k].first, first_last[k].second});
  }
  return rows;
}

void ExpectSameRows(const std::vector<RowExtent>& actual, const std::vector<RowExtent>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < actual.size(); ++k) {
    EXPECT_EQ(actual[k].row, expected[k].row) << "k = " << k;
    EXPECT_EQ(actual[k].first, expected[k].first) << "row " << expected[k].row;
    EXPECT_EQ(actual[k].last, expected[k].last) << "row " << expected[k].row;
  }
}

TEST(SweepRowsTest, DiscRowsMatchTheChordEnds) {
  const Occupancy o = DiscOccupancy();
  // Row j (centre z) holds the cells whose centres lie in the open chord
  // (0.5 - w, 0.5 + w), w = sqrt(0.09 - z^2); rows with |z| >= 0.3 hold none.
  std::vector<RowExtent> expected;
  for (int j = 0; j < o.n_z; ++j) {
    const double z = -0.5 + (j + 0.5) * kCell;
    if (z * z >= kDiscRadius * kDiscRadius) continue;
    const double w = std::sqrt(kDiscRadius * kDiscRadius - z * z);
    const int first = FirstColumnAbove(kDiscR - w, kCell, 0.0);
    const int last = LastColumnBelow(kDiscR + w, kCell, 0.0);
    if (first > last) continue;
    expected.push_back({j, first, last});
  }
  // z centres -0.295 .. 0.295: rows 20 .. 79, symmetric about the middle.
  ASSERT_EQ(expected.size(), 60u);
  EXPECT_EQ(expected.front().row, 20);
  EXPECT_EQ(expected.back().row, 79);
  const std::vector<RowExtent> rows = SweepRows(o);
  ExpectSameRows(rows, expected);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const RowExtent& mirror = rows[rows.size() - 1 - k];
    EXPECT_EQ(rows[k].first, mirror.first);
    EXPECT_EQ(rows[k].first + rows[k].last, 99);  // symmetric about r = 0.5
  }
  // The widest rows: w = sqrt(0.09 - 0.005^2) = 0.29996, cells 20 .. 79.
  EXPECT_EQ(rows[29].first, 20);
  EXPECT_EQ(rows[29].last, 79);
}

TEST(SweepRowsTest, InteriorHolesAndEmptyOccupancy) {
  // A ring: the row sweep keeps only the outer cells, holes do not matter.
  Occupancy o = MakeOccupancy(10, 3, 1.0, 0.0, 0.0, [](double r, double) {
    return (r > 2.0 && r < 4.0) || (r > 6.0 && r < 8.0);  // columns 2, 3 and 6, 7
  });
  ExpectSameRows(SweepRows(o), Rows({{2, 7}, {2, 7}, {2, 7}}));
  // A single cell.
  o.flag.assign(o.flag.size(), 0);
  o.flag[1 * 10 + 9] = 1;
  ExpectSameRows(SweepRows(o), {{1, 9, 9}});
  o.flag.assign(o.flag.size(), 0);
  EXPECT_TRUE(SweepRows(o).empty());
}

// Two discs of radius 0.3 about z = -0.32 and z = +0.32: rows with centres -0.015 .. 0.015 are
// empty between them.
bool InTwoDiscs(double r, double z) {
  const double a = (r - 0.5) * (r - 0.5) + (z - 0.32) * (z - 0.32);
  const double b = (r - 0.5) * (r - 0.5) + (z + 0.32) * (z + 0.32);
  return a < 0.09 || b < 0.09;
}

TEST(SplitIntoRunsTest, AnEmptyRowSplitsTheRegionInTwo) {
  const Occupancy o = MakeOccupancy(100, 140, kCell, 0.0, -0.7, InTwoDiscs);
  const std::vector<RowExtent> rows = SweepRows(o);
  // Row j has centre z = -0.7 + (j + 0.5) / 100. Lower disc: z in (-0.62, -0.02), centres
  // -0.615 .. -0.025, rows 8 .. 67. Upper: centres 0.025 .. 0.615, rows 72 .. 131.
  const auto runs = SplitIntoRuns(rows);
  ASSERT_EQ(runs.size(), 2u);
  ASSERT_EQ(runs[0].size(), 60u);
  ASSERT_EQ(runs[1].size(), 60u);
  EXPECT_EQ(runs[0].front().row, 8);
  EXPECT_EQ(runs[0].back().row, 67);
  EXPECT_EQ(runs[1].front().row, 72);
  EXPECT_EQ(runs[1].back().row, 131);
  for (const auto& run : runs) {
    for (std::size_t k = 1; k < run.size(); ++k) EXPECT_EQ(run[k].row, run[k - 1].row + 1);
  }

  // Hand-built rows: a gap of one row splits, consecutive rows do not.
  const std::vector<RowExtent> hand = {{3, 1, 2}, {4, 1, 2}, {6, 0, 0}, {7, 0, 1}, {9, 5, 5}};
  const auto hand_runs = SplitIntoRuns(hand);
  ASSERT_EQ(hand_runs.size(), 3u);
  EXPECT_EQ(hand_runs[0].size(), 2u);
  EXPECT_EQ(hand_runs[1].size(), 2u);
  EXPECT_EQ(hand_runs[1].front().row, 6);
  EXPECT_EQ(hand_runs[2].size(), 1u);
  EXPECT_TRUE(SplitIntoRuns({}).empty());
}

TEST(ExtractLoopsTest, TwoSeparatedDiscsGiveTwoLoops) {
  const Occupancy o = MakeOccupancy(100, 140, kCell, 0.0, -0.7, InTwoDiscs);
  const std::vector<HpaLoop> loops = ExtractLoops(o, 20, LineFit::kTotalLeastSquares);
  ASSERT_EQ(loops.size(), 2u);
  const double disc_area = kPi * 0.09;
  for (const HpaLoop& loop : loops) {
    EXPECT_EQ(loop.lists, 20);
    EXPECT_EQ(loop.smoothed.size(), 20u);
    EXPECT_NEAR(loop.area_m2, std::abs(SignedArea(loop.smoothed)), kTol);
    EXPECT_NEAR(loop.area_m2, disc_area, 0.05 * disc_area);
  }
  // Largest first, and one loop per disc: all of one loop's rough points lie above z = 0 and
  // all of the other's below.
  EXPECT_GE(loops[0].area_m2, loops[1].area_m2);
  auto side = [](const HpaLoop& loop) {
    int above = 0, below = 0;
    for (const Eigen::Vector2d& p : loop.rough) (p.y() > 0.0 ? above : below)++;
    return above > 0 && below > 0 ? 0 : (above > 0 ? 1 : -1);
  };
  EXPECT_NE(side(loops[0]), 0);
  EXPECT_NE(side(loops[1]), 0);
  EXPECT_EQ(side(loops[0]) + side(loops[1]), 0);
  // An empty occupancy has no loops.
  Occupancy empty = o;
  empty.flag.assign(empty.flag.size(), 0);
  EXPECT_TRUE(ExtractLoops(empty, 20, LineFit::kTotalLeastSquares).empty());
}

// A rectangle, rows 0 .. 8, first = 10, last = 30.
std::vector<std::pair<int, int>> Rectangle() {
  return std::vector<std::pair<int, int>>(9, {10, 30});
}

TEST(CorrectNeighboursTest, ASpikeOnTheLeftIsCutBack) {
  auto shape = Rectangle();
  shape[4].first = 2;  // one row sticks out 8 cells to the left
  std::vector<RowExtent> run = Rows(shape, 40);
  CorrectNeighbours(&run);
  ExpectSameRows(run, Rows(Rectangle(), 40));
  // A spike to the right of the last cells too.
  shape = Rectangle();
  shape[2].second = 45;
  run = Rows(shape);
  CorrectNeighbours(&run);
  ExpectSameRows(run, Rows(Rectangle()));
}

TEST(CorrectNeighboursTest, AOneRowNotchIsFilled) {
  auto shape = Rectangle();
  shape[6].second = 20;  // a hollow of 10 cells on the right
  shape[3].first = 25;   // and one on the left
  std::vector<RowExtent> run = Rows(shape);
  CorrectNeighbours(&run);
  ExpectSameRows(run, Rows(Rectangle()));
}

TEST(CorrectNeighboursTest, NeighboursOfDifferentExtentGiveTheNearerOne) {
  // Spike: first 2 between neighbours 10 and 12 -> min = 10. Notch: last 20 between 30 and 28
  // -> min = 28. Outward spike of last: 40 between 30 and 33 -> max = 33.
  std::vector<RowExtent> run =
      Rows({{10, 30}, {2, 20}, {12, 28}, {12, 28}, {11, 40}, {13, 33}, {13, 33}});
  CorrectNeighbours(&run);
  ExpectSameRows(run, Rows({{10, 30}, {10, 28}, {12, 28}, {12, 28}, {12, 33}, {13, 33}, {13, 33}}));
}

TEST(CorrectNeighboursTest, MonotoneStaircaseAndPlateausAreUntouched) {
  const std::vector<RowExtent> staircase =
      Rows({{20, 30}, {18, 31}, {18, 33}, {15, 33}, {12, 36}, {11, 40}, {11, 40}, {7, 44}}, 5);
  std::vector<RowExtent> run = staircase;
  CorrectNeighbours(&run);
  ExpectSameRows(run, staircase);
  // An extreme only with respect to one neighbour (a step, not a spike) stays.
  const std::vector<RowExtent> step = Rows({{10, 30}, {5, 35}, {5, 35}, {10, 30}});
  run = step;
  CorrectNeighbours(&run);
  ExpectSameRows(run, step);
}

TEST(CorrectNeighboursTest, TheFirstAndLastRowsOfARunAreNeverChanged) {
  // The end rows stick out (and in), but have only one neighbour.
  const std::vector<RowExtent> shape = Rows({{2, 40}, {10, 30}, {10, 30}, {10, 30}, {25, 26}}, 7);
  std::vector<RowExtent> run = shape;
  CorrectNeighbours(&run);
  ExpectSameRows(run, shape);
  // Runs of one and two rows have no interior row.
  std::vector<RowExtent> one = Rows({{3, 9}});
  CorrectNeighbours(&one);
  ExpectSameRows(one, Rows({{3, 9}}));
  std::vector<RowExtent> two = Rows({{3, 9}, {0, 20}});
  CorrectNeighbours(&two);
  ExpectSameRows(two, Rows({{3, 9}, {0, 20}}));
  std::vector<RowExtent> none;
  CorrectNeighbours(&none);
  EXPECT_TRUE(none.empty());
}

TEST(CorrectNeighboursTest, NeighboursComeFromTheFirstSweep) {
  // A zigzag: each interior row is an extreme of its original neighbours. Reading the corrected
  // row 1 (now 5) instead, row 2 would no longer be a strict minimum and would stay at 5.
  std::vector<RowExtent> run = Rows({{5, 30}, {10, 30}, {5, 30}, {10, 30}, {5, 30}});
  CorrectNeighbours(&run);
  ExpectSameRows(run, Rows({{5, 30}, {5, 30}, {10, 30}, {5, 30}, {5, 30}}));
}

TEST(BoundaryPointArrayTest, FirstCellsUpThenLastCellsDown) {
  const Occupancy o = MakeOccupancy(10, 6, 0.5, 1.0, -2.0, [](double, double) { return false; });
  // Rows 2 .. 4; the top row is a single cell.
  const std::vector<RowExtent> run = {{2, 2, 5}, {3, 1, 6}, {4, 3, 3}};
  const std::vector<Eigen::Vector2d> points = BoundaryPointArray(run, o);
  // Centre of cell (i, j): (1 + (i + 0.5) 0.5, -2 + (j + 0.5) 0.5).
  const std::vector<Eigen::Vector2d> expected = {
      {2.25, -0.75}, {1.75, -0.25}, {2.75, 0.25},  // first cells, bottom to top
      {4.25, -0.25}, {3.75, -0.75},                // last cells, top to bottom (top row once)
  };
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR((points[k] - expected[k]).norm(), 0.0, kTol) << "k = " << k;
  }
}

TEST(BoundaryPointArrayTest, NoDuplicatesAndTheLoopIsNotClosedTwice) {
  const Occupancy o = MakeOccupancy(10, 6, 1.0, 0.0, 0.0, [](double, double) { return false; });
  // Bottom row a single cell: the loop would end where it starts, so the last point goes.
  const std::vector<Eigen::Vector2d> diamond =
      BoundaryPointArray({{0, 4, 4}, {1, 2, 6}, {2, 4, 4}}, o);
  const std::vector<Eigen::Vector2d> expected = {{4.5, 0.5}, {2.5, 1.5}, {4.5, 2.5}, {6.5, 1.5}};
  ASSERT_EQ(diamond.size(), expected.size());
  for (std::size_t k = 0; k < diamond.size(); ++k) {
    EXPECT_NEAR((diamond[k] - expected[k]).norm(), 0.0, kTol) << "k = " << k;
  }
  // Its area, by hand: a square with diagonals 4 and 2: 4 * 2 / 2 = 4, clockwise in (r, z).
  EXPECT_NEAR(SignedArea(diamond), -4.0, kTol);
  // One row: two points, or one for a single cell.
  EXPECT_EQ(BoundaryPointArray({{3, 1, 5}}, o).size(), 2u);
  EXPECT_EQ(BoundaryPointArray({{3, 5, 5}}, o).size(), 1u);
  // A column of single cells: up and straight back down, each point once.
  const auto column = BoundaryPointArray({{0, 2, 2}, {1, 2, 2}, {2, 2, 2}}, o);
  ASSERT_EQ(column.size(), 4u);  // (2,0) (2,1) (2,2) then (2,1); (2,0) is not repeated
  EXPECT_NEAR((column[3] - Eigen::Vector2d(2.5, 1.5)).norm(), 0.0, kTol);
}

TEST(BoundaryPointArrayTest, DiscBoundaryIsAClosedLoopCloseToTheDisc) {
  const Occupancy o = DiscOccupancy();
  const auto runs = SplitIntoRuns(SweepRows(o));
  ASSERT_EQ(runs.size(), 1u);
  std::vector<RowExtent> run = runs[0];
  CorrectNeighbours(&run);
  const std::vector<Eigen::Vector2d> points = BoundaryPointArray(run, o);
  // 60 rows, each with distinct first and last cells: 120 points.
  ASSERT_EQ(points.size(), 120u);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d& next = points[(k + 1) % points.size()];
    EXPECT_GT((next - points[k]).norm(), 0.0) << "k = " << k;  // no consecutive duplicates
    // Every point is the centre of a flagged cell, so inside the disc.
    const int i = static_cast<int>(std::floor(points[k].x() / kCell));
    const int j = static_cast<int>(std::floor((points[k].y() + 0.5) / kCell));
    EXPECT_TRUE(o.at(i, j)) << "k = " << k;
    EXPECT_TRUE(InDisc(points[k].x(), points[k].y()));
  }
  // First cells going up on the left (r < 0.5), then last cells coming down on the right.
  for (std::size_t k = 0; k < 60; ++k) {
    EXPECT_LT(points[k].x(), kDiscR);
    EXPECT_GT(points[60 + k].x(), kDiscR);
    if (k > 0) {
      EXPECT_GT(points[k].y(), points[k - 1].y());
      EXPECT_LT(points[60 + k].y(), points[59 + k].y());
    }
  }
  const double area = kPi * kDiscRadius * kDiscRadius;
  EXPECT_LT(SignedArea(points), 0.0);  // up on the left, down on the right: clockwise
  EXPECT_NEAR(std::abs(SignedArea(points)), area, 0.03 * area);
  const double iou = LatticeIoU(points, InDisc, 0.1, 0.9, -0.4, 0.4, 0.002);
  EXPECT_GE(iou, 0.97);
}

// The crescent: the disc of radius 0.4 about (0.6, 0) without the disc of radius 0.3 about
// (0.8, 0). Its concave bite opens to the right.
bool InCrescent(double r, double z) {
  const bool in_a = (r - 0.6) * (r - 0.6) + z * z < 0.16;
  const bool in_b = (r - 0.8) * (r - 0.8) + z * z < 0.09;
  return in_a && !in_b;
}

TEST(SweepRowsTest, CrescentRowSweepFillsTheBiteToTheRowConvexHull) {
  const Occupancy o = MakeOccupancy(110, 100, kCell, 0.0, -0.5, InCrescent);
  // Row by row the crescent is the chord (0.6 - a, 0.6 + a) of A, a = sqrt(0.16 - z^2), minus
  // the chord (0.8 - b, 0.8 + b) of B, b = sqrt(0.09 - z^2): a left piece (0.6 - a, 0.8 - b]
  // and, near the tips (a - b > 0.2), a right piece [0.8 + b, 0.6 + a). The row sweep keeps
  // only the outermost cells, so where both pieces exist the cells of B between them are
  // swallowed: the rough boundary is the row-convex hull of the crescent, not the crescent.
  std::vector<RowExtent> expected;
  int two_piece_rows = 0;
  for (int j = 0; j < o.n_z; ++j) {
    const double z = -0.5 + (j + 0.5) * kCell;
    if (z * z >= 0.16) continue;
    const double a = std::sqrt(0.16 - z * z);
    const int first = FirstColumnAbove(0.6 - a, kCell, 0.0);
    int last = LastColumnBelow(0.6 + a, kCell, 0.0);
    if (z * z < 0.09) {
      const double b = std::sqrt(0.09 - z * z);
      // Least column with centre >= 0.8 + b (the right piece's first cell).
      const int right_first = static_cast<int>(std::ceil((0.8 + b) / kCell - 0.5));
      if (right_first > last) {
        // No right piece: the last cell is the last one at or before B's left edge.
        last = std::min(last, static_cast<int>(std::floor((0.8 - b) / kCell - 0.5)));
      } else {
        ++two_piece_rows;
        // The bite: cells inside B between the two pieces are not flagged.
        const int bite = static_cast<int>(std::round(0.8 / kCell - 0.5));
        EXPECT_FALSE(o.at(std::min(bite, right_first - 1), j)) << "row " << j;
      }
    }
    if (first > last) continue;
    expected.push_back({j, first, last});
  }
  EXPECT_GT(two_piece_rows, 0);  // the test must see the bite being filled
  const std::vector<RowExtent> rows = SweepRows(o);
  ExpectSameRows(rows, expected);
  // At z = 0.005 (row 50) the row ends at B's left edge, 0.5; at the tips it reaches past B.
  EXPECT_EQ(rows[50 - rows.front().row].last, 49);
}

}  // namespace
}  // namespace workcell::hpa
