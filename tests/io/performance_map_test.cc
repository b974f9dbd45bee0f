#include "performance_map.h"

#include <gtest/gtest.h>

#include <string>

#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

hpa::PerformanceGrid SmallGrid() {
  hpa::PerformanceGrid grid(0.1, 1.0);
  grid.Add(0.35, 0.0, 0.42, 0.25);
  grid.Add(0.36, 0.01, 0.43, 0.5);   // the same cell: count 2, max 0.5
  grid.Add(-0.5, 0.2, -0.9, 0.125);  // the back half
  return grid;
}

void ExpectError(const std::string& bytes, const std::string& what) {
  try {
    static_cast<void>(ParsePerformanceMap(bytes, "dir/hpa_map.bin"));
    ADD_FAILURE() << "expected InputError containing: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dir/hpa_map.bin: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(PerformanceMapTest, BytesReadBackIntoTheSameGrid) {
  const hpa::PerformanceGrid grid = SmallGrid();
  const std::string bytes = PerformanceMapBytes(grid);
  // The layout of the header: magic, cell, half_rows = ceil(1.0 / 0.1) = 10, n = 2 cells.
  EXPECT_EQ(bytes.substr(0, 8), "WCPMAP01");
  EXPECT_EQ(bytes.size(), 28u + 2u * 16u);
  const hpa::PerformanceGrid dut = ParsePerformanceMap(bytes, "m");
  EXPECT_EQ(dut.cell(), grid.cell());
  EXPECT_EQ(dut.n_r(), grid.n_r());
  EXPECT_EQ(dut.n_z(), grid.n_z());
  EXPECT_EQ(dut.z0(), grid.z0());
  ASSERT_EQ(dut.num_cells(), grid.num_cells());
  for (std::size_t c = 0; c < grid.num_cells(); ++c) {
    EXPECT_EQ(dut.count_at(c), grid.count_at(c));
    EXPECT_EQ(dut.max_index_at(c), grid.max_index_at(c));
  }
  EXPECT_EQ(dut.count(hpa::Half::kFront, 3, 14), 2u);  // r 0.35 -> i 3, z 0.42 -> j 10 + 4
  EXPECT_EQ(dut.max_index(hpa::Half::kFront, 3, 14), 0.5);
  EXPECT_EQ(PerformanceMapBytes(dut), bytes);
}

TEST(PerformanceMapTest, BrokenFilesAreNamed) {
  const std::string bytes = PerformanceMapBytes(SmallGrid());
  ExpectError("", "not a workcell performance map");
  ExpectError("WCPMAP02" + bytes.substr(8), "not a workcell performance map");
  ExpectError(bytes.substr(0, bytes.size() - 1), "(truncated?)");
  ExpectError(bytes + "x", "found 61");
  std::string swapped = bytes;  // the two entries in decreasing order
  swapped.replace(28, 16, bytes.substr(44, 16));
  swapped.replace(44, 16, bytes.substr(28, 16));
  ExpectError(swapped, "cell entry 2: expected an increasing index");
  std::string zero = bytes;
  zero.replace(32, 4, std::string(4, '\0'));
  ExpectError(zero, "cell entry 1: expected a count >= 1");
  std::string cell = bytes;
  cell.replace(8, 8, std::string(8, '\0'));
  ExpectError(cell, "expected a cell > 0 m");
}

TEST(PerformanceMapTest, ChecksumIsFnv1a) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(Fnv1a64Hex(""), "cbf29ce484222325");
  EXPECT_EQ(Fnv1a64Hex("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace workcell::io
