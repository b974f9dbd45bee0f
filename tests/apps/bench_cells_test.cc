// The cheaper half of bench/cells/ against their ground truth (CELL/truth.json, an exhaustive
// grid by bench/grid_truth, the command in bench/cells/truth.sh): with every seed tried, place
// finds an executable placement where the grid found one, its objective within 2 % of the
// grid's best or better, and says not_executable where the grid found none. The other half's
// region meshes are checked without their search.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "apps/region_mesh_defects.h"
#include "apps/run_workcell.h"
#include "test_models.h"

namespace workcell {
namespace {

namespace fs = std::filesystem;
using test::RunWorkcell;
using test::ScratchDir;
using test::Slurp;

constexpr double kWithin = 0.02;  // the objective may fall this fraction short of the grid's best

class BenchCellTest : public ::testing::TestWithParam<const char*> {};

TEST_P(BenchCellTest, PlaceMatchesTheGridsGroundTruth) {
  const std::string cell = GetParam();
  // Under the sanitizers (each execution 80 times slower) the pocket alone, with its first seed.
  if (test::Sanitized() && cell != "pocket_kr16") GTEST_SKIP() << "run without the sanitizers";
  const fs::path dir = fs::path(WORKCELL_SOURCE_DIR) / "bench" / "cells" / cell;
  const nlohmann::json truth = nlohmann::json::parse(Slurp(dir / "truth.json"));
  const fs::path out = ScratchDir("bench_" + cell);
  for (int seed = 1; seed <= (test::Sanitized() ? 1 : 3); ++seed) {
    const fs::path run = out / ("seed" + std::to_string(seed));
    const test::RunResult r = RunWorkcell("place " + (dir / "scene.yaml").string() + " --seed " +
                                          std::to_string(seed) + " --quiet --out " + run.string());
    const nlohmann::json placed = nlohmann::json::parse(Slurp(run / "placement.json"));
    EXPECT_EQ(test::RegionMeshDefects(run / "cell.glb"), "") << cell << " seed " << seed;
    if (truth["executable"].get<int>() == 0) {
      EXPECT_EQ(r.exit_code, 1) << cell << " seed " << seed << ": " << r.out << r.err;
      EXPECT_EQ(placed["status"], "not_executable") << cell << " seed " << seed;
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << cell << " seed " << seed << ": " << r.out << r.err;
    ASSERT_EQ(placed["objective"], truth["objective"]);
    const double best = truth["best"].get<double>();
    EXPECT_GE(placed["value"].get<double>(), best * (1.0 - kWithin))
        << cell << " seed " << seed << ": the grid's best " << best;
    EXPECT_EQ(placed["execution"]["executable"], true) << cell << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Cells, BenchCellTest,
                         ::testing::Values("pocket_kr16", "pedestal_mh12", "unreachable_ur5",
                                           "weld_rack_500", "ur5_weld_bracket"));

// The region in cell.glb depends on the robot, its tool and the HPA settings alone: the cells
// not placed above are placed without execution (the door's generated mesh, door.stl, which a
// clone lacks, stood in for by the glue panel's), and each region half is closed with no
// zero-area triangle.
TEST(BenchCellsTest, TheOtherCellsRegionMeshesAreClosed) {
  if (test::Sanitized()) GTEST_SKIP() << "run without the sanitizers";
  const fs::path src = WORKCELL_SOURCE_DIR;
  for (const char* cell : {"cone_glue_irb2400", "glue_both_irb2400", "door_panel_kr16",
                           "door_pedestal_kr16", "weld_rack_5000"}) {
    const fs::path dir = src / "bench" / "cells" / cell;
    const fs::path out = ScratchDir(std::string("bench_region_") + cell);
    fs::path scene = dir / "scene.yaml";
    const bool door = Slurp(scene).find("door.stl") != std::string::npos;
    if (door && !fs::exists(src / "bench/cells/door_panel_kr16/door.stl")) {
      std::string text = Slurp(scene);
      const std::pair<std::string, std::string> moves[] = {
          {"../../../models/", (src / "models").string() + "/"}, {"../door_panel_kr16/", ""}};
      for (const auto& [from, to] : moves) {
        for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from)) {
          text.replace(at, from.size(), to);
        }
      }
      fs::copy_file(src / "bench/cells/door_panel_kr16/bead.csv", out / "bead.csv");
      fs::copy_file(src / "scenes/glue_panel/panel.stl", out / "door.stl");
      scene = out / "scene.yaml";
      std::ofstream(scene) << text;
    }
    const test::RunResult r = RunWorkcell(
        "place " + scene.string() + " --no-execution --quiet --out " + (out / "place").string());
    ASSERT_TRUE(fs::exists(out / "place" / "cell.glb")) << cell << ": " << r.out << r.err;
    EXPECT_EQ(test::RegionMeshDefects(out / "place" / "cell.glb"), "") << cell;
  }
}

}  // namespace
}  // namespace workcell
