#include "workcell/hpa/grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "workcell/common/input_error.h"

namespace workcell::hpa {
namespace {

const double kTol = 1e-12;
const double kInf = std::numeric_limits<double>::infinity();

// One sample of the fixed point sets used by the merge tests.
struct Sample {
  double x, y, z, w;
};

// A deterministic spread of points over and a little beyond a grid of reach 1 (some are
// dropped), with index values in [0, 1). Plain arithmetic, so the same on every platform.
std::vector<Sample> FixedSamples(int n) {
  std::vector<Sample> samples;
  std::uint64_t state = 12345;
  auto next = [&state]() {  // 64-bit LCG (Knuth's MMIX constants), top 53 bits as [0, 1)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int k = 0; k < n; ++k) {
    const double x = -1.1 + 2.2 * next();
    const double y = -0.5 + 1.0 * next();
    const double z = -1.1 + 2.2 * next();
    const double w = next();
    samples.push_back({x, y, z, w});
  }
  return samples;
}

void ExpectSameGrid(const PerformanceGrid& a, const PerformanceGrid& b) {
  ASSERT_EQ(a.n_r(), b.n_r());
  ASSERT_EQ(a.n_z(), b.n_z());
  EXPECT_EQ(a.dropped(), b.dropped());
  for (Half half : {Half::kFront, Half::kBack}) {
    for (int j = 0; j < a.n_z(); ++j) {
      for (int i = 0; i < a.n_r(); ++i) {
        EXPECT_EQ(a.count(half, i, j), b.count(half, i, j)) << i << ", " << j;
        // Exact equality, -infinity included: the maxima are the same doubles.
        EXPECT_EQ(a.max_index(half, i, j), b.max_index(half, i, j)) << i << ", " << j;
      }
    }
  }
}

TEST(PerformanceGridTest, GeometryCoversTheReachWithZ0AMultipleOfTheCell) {
  // reach / cell = 4.4: ceil gives 5 half rows, so z in [-1.25, 1.25) and r in [0, 1.5).
  const PerformanceGrid grid(0.25, 1.1);
  EXPECT_EQ(grid.cell(), 0.25);
  EXPECT_EQ(grid.n_r(), 6);
  EXPECT_EQ(grid.n_z(), 10);
  EXPECT_NEAR(grid.z0(), -1.25, kTol);
  const double rows_below_zero = -grid.z0() / grid.cell();
  EXPECT_NEAR(rows_below_zero, std::round(rows_below_zero), kTol);
  EXPECT_NEAR(grid.r_center(0), 0.125, kTol);
  EXPECT_NEAR(grid.r_center(5), 1.375, kTol);
  EXPECT_NEAR(grid.z_center(0), -1.125, kTol);
  EXPECT_NEAR(grid.z_center(4), -0.125, kTol);
  EXPECT_NEAR(grid.z_center(9), 1.125, kTol);
  // The lattice reaches past the reach on every side.
  EXPECT_GE(grid.n_r() * grid.cell(), 1.1);
  EXPECT_LE(grid.z0(), -1.1);
  EXPECT_GE(grid.z0() + grid.n_z() * grid.cell(), 1.1);

  // reach / cell an integer: 5 half rows, z0 = -1.
  const PerformanceGrid exact(0.2, 1.0);
  EXPECT_EQ(exact.n_r(), 6);
  EXPECT_EQ(exact.n_z(), 10);
  EXPECT_NEAR(exact.z0(), -1.0, kTol);
  EXPECT_EQ(exact.dropped(), 0u);
}

TEST(PerformanceGridTest, AddBinsRadiusAndHeightIntoTheHandComputedCell) {
  PerformanceGrid grid(0.2, 1.0);  // z0 = -1
  // r = sqrt(0.3^2 + 0.4^2) = 0.5 (Eq. 7): i = floor(0.5 / 0.2) = 2; z = 0.1: j = floor(1.1 / 0.2)
  // = 5.
  grid.Add(0.3, 0.4, 0.1, 0.25);
  EXPECT_EQ(grid.count(Half::kFront, 2, 5), 1u);
  EXPECT_EQ(grid.max_index(Half::kFront, 2, 5), 0.25);
  // The same radius in other directions lands in the same column.
  grid.Add(0.5, 0.0, 0.1, 0.5);
  grid.Add(0.0, -0.5, 0.1, 0.125);  // x = 0 belongs to the front half
  EXPECT_EQ(grid.count(Half::kFront, 2, 5), 3u);
  EXPECT_EQ(grid.max_index(Half::kFront, 2, 5), 0.5);
  EXPECT_EQ(grid.count(Half::kBack, 2, 5), 0u);
  // x < 0: the back half, same (r, z) cell.
  grid.Add(-0.3, -0.4, 0.1, 0.75);
  EXPECT_EQ(grid.count(Half::kBack, 2, 5), 1u);
  EXPECT_EQ(grid.max_index(Half::kBack, 2, 5), 0.75);
  EXPECT_EQ(grid.max_index(Half::kFront, 2, 5), 0.5);
  EXPECT_EQ(grid.folded_max_index(2, 5), 0.75);
  // Corners: r = 0.05 and z = -0.95 -> (0, 0); r = 1.1 and z = 0.95 -> (5, 9).
  grid.Add(0.03, 0.04, -0.95, 1.0);
  grid.Add(-0.66, 0.88, 0.95, 2.0);
  EXPECT_EQ(grid.count(Half::kFront, 0, 0), 1u);
  EXPECT_EQ(grid.count(Half::kBack, 5, 9), 1u);
  EXPECT_EQ(grid.max_index(Half::kBack, 5, 9), 2.0);
  // A negative z: -0.3 -> j = floor(0.7 / 0.2) = 3.
  grid.Add(0.1, 0.0, -0.3, 0.0);
  EXPECT_EQ(grid.count(Half::kFront, 0, 3), 1u);
  EXPECT_EQ(grid.max_index(Half::kFront, 0, 3), 0.0);
  EXPECT_EQ(grid.dropped(), 0u);

  // Every other cell is empty, with maximum -infinity.
  std::uint32_t total = 0;
  for (Half half : {Half::kFront, Half::kBack}) {
    for (int j = 0; j < grid.n_z(); ++j) {
      for (int i = 0; i < grid.n_r(); ++i) {
        total += grid.count(half, i, j);
        if (grid.count(half, i, j) == 0) {
          EXPECT_EQ(grid.max_index(half, i, j), -kInf) << i << ", " << j;
        }
      }
    }
  }
  EXPECT_EQ(total, 7u);
  EXPECT_EQ(grid.folded_max_index(3, 3), -kInf);
}

TEST(PerformanceGridTest, PointsOutsideTheLatticeAreDropped) {
  PerformanceGrid grid(0.2, 1.0);  // r in [0, 1.2), z in [-1, 1)
  grid.Add(1.3, 0.0, 0.0, 1.0);    // r beyond the last column
  grid.Add(0.0, -1.25, 0.0, 1.0);  // the same through y
  grid.Add(-0.9, 0.9, 0.0, 1.0);   // r = 1.27 in the back half
  grid.Add(0.5, 0.0, 1.05, 1.0);   // above the top row
  grid.Add(0.5, 0.0, -1.05, 1.0);  // below the bottom row
  EXPECT_EQ(grid.dropped(), 5u);
  // Just inside: r = 1.1 in the extra column, z = -1 on the lower edge of row 0.
  grid.Add(1.1, 0.0, 0.0, 1.0);
  grid.Add(0.5, 0.0, -1.0, 1.0);
  EXPECT_EQ(grid.dropped(), 5u);
  EXPECT_EQ(grid.count(Half::kFront, 5, 5), 1u);
  EXPECT_EQ(grid.count(Half::kFront, 2, 0), 1u);
  // Nothing dropped was binned anywhere.
  std::uint32_t total = 0;
  for (Half half : {Half::kFront, Half::kBack}) {
    for (int j = 0; j < grid.n_z(); ++j) {
      for (int i = 0; i < grid.n_r(); ++i) total += grid.count(half, i, j);
    }
  }
  EXPECT_EQ(total, 2u);
}

TEST(PerformanceGridTest, MergeSumsCountsAndTakesMaxima) {
  PerformanceGrid a(0.2, 1.0);
  PerformanceGrid b(0.2, 1.0);
  a.Add(0.5, 0.0, 0.1, 0.3);
  a.Add(0.5, 0.0, 0.1, 0.7);
  a.Add(5.0, 0.0, 0.0, 1.0);  // dropped
  b.Add(0.5, 0.0, 0.1, 0.5);
  b.Add(0.45, 0.0, 0.15, 0.6);
  b.Add(0.55, 0.0, 0.19, 0.1);
  b.Add(-0.5, 0.0, 0.1, 0.9);  // back half of the same (r, z) cell
  b.Add(0.0, 0.0, 9.0, 1.0);   // dropped
  b.Add(0.0, 0.0, -9.0, 1.0);  // dropped
  a.Merge(b);
  EXPECT_EQ(a.count(Half::kFront, 2, 5), 5u);
  EXPECT_EQ(a.max_index(Half::kFront, 2, 5), 0.7);
  EXPECT_EQ(a.count(Half::kBack, 2, 5), 1u);
  EXPECT_EQ(a.max_index(Half::kBack, 2, 5), 0.9);
  EXPECT_EQ(a.dropped(), 3u);
  EXPECT_EQ(a.max_index(Half::kFront, 0, 0), -kInf);
  // Merging into b the other way gives the same grid.
  PerformanceGrid b2(0.2, 1.0);
  b2.Add(0.5, 0.0, 0.1, 0.5);
  b2.Add(0.45, 0.0, 0.15, 0.6);
  b2.Add(0.55, 0.0, 0.19, 0.1);
  b2.Add(-0.5, 0.0, 0.1, 0.9);
  b2.Add(0.0, 0.0, 9.0, 1.0);
  b2.Add(0.0, 0.0, -9.0, 1.0);
  PerformanceGrid a2(0.2, 1.0);
  a2.Add(0.5, 0.0, 0.1, 0.3);
  a2.Add(0.5, 0.0, 0.1, 0.7);
  a2.Add(5.0, 0.0, 0.0, 1.0);
  b2.Merge(a2);
  ExpectSameGrid(a, b2);
}

TEST(PerformanceGridTest, MergeIsIndependentOfSplitAndOrder) {
  const std::vector<Sample> samples = FixedSamples(20000);
  const double cell = 0.1, reach = 1.0;

  PerformanceGrid one(cell, reach);
  for (const Sample& s : samples) one.Add(s.x, s.y, s.z, s.w);
  // Some points lie outside the lattice, and the binned ones add up to the rest.
  EXPECT_GT(one.dropped(), 0u);
  std::uint64_t binned = 0;
  for (Half half : {Half::kFront, Half::kBack}) {
    for (int j = 0; j < one.n_z(); ++j) {
      for (int i = 0; i < one.n_r(); ++i) binned += one.count(half, i, j);
    }
  }
  EXPECT_EQ(binned + one.dropped(), samples.size());

  // Two grids, alternate points, merged both ways.
  PerformanceGrid even(cell, reach), odd(cell, reach);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    (k % 2 == 0 ? even : odd).Add(s.x, s.y, s.z, s.w);
  }
  PerformanceGrid even_odd = even;
  even_odd.Merge(odd);
  PerformanceGrid odd_even = odd;
  odd_even.Merge(even);
  ExpectSameGrid(one, even_odd);
  ExpectSameGrid(one, odd_even);

  // Three grids, contiguous thirds, merged in every order and into an empty grid.
  std::vector<PerformanceGrid> thirds(3, PerformanceGrid(cell, reach));
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    thirds[3 * k / samples.size()].Add(s.x, s.y, s.z, s.w);
  }
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& order : orders) {
    PerformanceGrid merged = thirds[order[0]];
    merged.Merge(thirds[order[1]]);
    merged.Merge(thirds[order[2]]);
    ExpectSameGrid(one, merged);
  }
  PerformanceGrid nested(cell, reach);  // (t2 + t0) + (t1 + empty)
  PerformanceGrid left = thirds[2];
  left.Merge(thirds[0]);
  PerformanceGrid right = thirds[1];
  right.Merge(PerformanceGrid(cell, reach));
  nested.Merge(left);
  nested.Merge(right);
  ExpectSameGrid(one, nested);
}

TEST(PerformanceGridTest, AddPointsIsAddForEachPoint) {
  const std::vector<Sample> samples = FixedSamples(3000);
  std::vector<double> x, y, z, w;
  for (const Sample& s : samples) {
    x.push_back(s.x);
    y.push_back(s.y);
    z.push_back(s.z);
    w.push_back(s.w);
  }
  PerformanceGrid one_by_one(0.1, 1.0), batched(0.1, 1.0);
  for (const Sample& s : samples) one_by_one.Add(s.x, s.y, s.z, s.w);
  batched.AddPoints(x.data(), y.data(), z.data(), w.data(), static_cast<int>(samples.size()));
  EXPECT_GT(batched.dropped(), 0u);
  ExpectSameGrid(one_by_one, batched);
}

TEST(PerformanceGridTest, ThresholdFlagsCellsWhoseMaximumStrictlyExceedsH) {
  PerformanceGrid grid(0.2, 1.0);
  const double h = 0.6;
  grid.Add(0.3, 0.0, 0.1, 0.5);          // front (1, 5): 0.5, below h
  grid.Add(-0.3, 0.0, 0.1, 0.8);         // back (1, 5): 0.8, above h
  grid.Add(0.5, 0.0, -0.3, h);           // front (2, 3): exactly h, not flagged (Eq. 6 is strict)
  grid.Add(0.5, 0.0, -0.3, 0.1);         // ... with a smaller sample too
  grid.Add(0.9, 0.0, 0.5, 0.61);         // front (4, 7): above h
  grid.Add(0.9, 0.0, 0.5, 0.2);          // ... the maximum decides, not the last or the mean
  grid.Add(-0.1, 0.0, -0.9, 0.6000001);  // back (0, 0): just above h
  grid.Add(-0.1, 0.0, -0.7, 0.59);       // back (0, 1): just below h

  const Occupancy folded = Threshold(grid, h);
  const Occupancy front = Threshold(grid, h, ProfileSide::kFront);
  const Occupancy back = Threshold(grid, h, ProfileSide::kBack);
  for (const Occupancy* o : {&folded, &front, &back}) {
    EXPECT_EQ(o->n_r, grid.n_r());
    EXPECT_EQ(o->n_z, grid.n_z());
    EXPECT_EQ(o->cell, grid.cell());
    EXPECT_EQ(o->r0, 0.0);
    EXPECT_EQ(o->z0, grid.z0());
    ASSERT_EQ(o->flag.size(), static_cast<std::size_t>(grid.n_r() * grid.n_z()));
    EXPECT_NEAR(o->r_center(2), grid.r_center(2), kTol);
    EXPECT_NEAR(o->z_center(3), grid.z_center(3), kTol);
  }
  EXPECT_EQ(folded.num_flagged(), 3);
  EXPECT_TRUE(folded.at(1, 5));
  EXPECT_TRUE(folded.at(4, 7));
  EXPECT_TRUE(folded.at(0, 0));
  EXPECT_FALSE(folded.at(2, 3));
  EXPECT_FALSE(folded.at(0, 1));

  EXPECT_EQ(front.num_flagged(), 1);
  EXPECT_TRUE(front.at(4, 7));
  EXPECT_FALSE(front.at(1, 5));

  EXPECT_EQ(back.num_flagged(), 2);
  EXPECT_TRUE(back.at(1, 5));
  EXPECT_TRUE(back.at(0, 0));
  EXPECT_FALSE(back.at(4, 7));

  // Row-major layout: flag[j * n_r + i].
  EXPECT_EQ(folded.flag[7 * grid.n_r() + 4], 1);
  EXPECT_EQ(folded.flag[5 * grid.n_r() + 1], 1);
  EXPECT_EQ(folded.flag[1 * grid.n_r() + 5], 0);  // the transposed cell (5, 1) is empty

  // A threshold below every sample flags exactly the non-empty (r, z) cells: (1, 5), (2, 3),
  // (4, 7), (0, 0) and (0, 1). Empty cells (maximum -infinity) are never flagged, whatever h is.
  EXPECT_EQ(Threshold(grid, 0.0).num_flagged(), 5);
  EXPECT_EQ(Threshold(grid, -1e300).num_flagged(), 5);
  EXPECT_EQ(Threshold(grid, 0.0, ProfileSide::kFront).num_flagged(), 3);
  EXPECT_EQ(Threshold(grid, 0.0, ProfileSide::kBack).num_flagged(), 3);
  EXPECT_EQ(Threshold(grid, 0.8).num_flagged(), 0);
}

TEST(PerformanceGridTest, ConstructorRejectsBadCellsAndOversizedGrids) {
  EXPECT_THROW(PerformanceGrid(0.0, 1.0), InputError);
  EXPECT_THROW(PerformanceGrid(-0.01, 1.0), InputError);
  EXPECT_THROW(PerformanceGrid(std::nan(""), 1.0), InputError);
  EXPECT_THROW(PerformanceGrid(kInf, 1.0), InputError);
  EXPECT_THROW(PerformanceGrid(0.01, 0.0), InputError);
  EXPECT_THROW(PerformanceGrid(0.01, -1.0), InputError);
  // reach 1, cell 1e-4: 10001 columns x 20000 rows x 2 halves = 4.0e8 cells > 1e8.
  EXPECT_THROW(PerformanceGrid(1e-4, 1.0), InputError);
  // A cell so small the count would overflow an integer must still be rejected.
  EXPECT_THROW(PerformanceGrid(1e-12, 2.0), InputError);
  // reach 1, cell 1e-3: 1001 x 2000 x 2 = 4.0e6 cells, fine.
  EXPECT_NO_THROW(PerformanceGrid(1e-3, 1.0));
  // The message names the problem.
  try {
    PerformanceGrid(1e-4, 1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("100000000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace workcell::hpa
