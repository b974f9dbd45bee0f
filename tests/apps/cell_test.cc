// End-to-end tests of LoadCell's saved HPA (apps/cell.cc): a `hpa: {file: ...}` is matched to
// the scene's robot by its chain and tool, and keeps the performance map `max_index` needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/run_workcell.h"

namespace workcell {
namespace {

namespace fs = std::filesystem;

using test::Has;
using test::RunResult;
using test::Slurp;

class CellTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("workcell_cell_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static RunResult Run(const std::string& args) { return test::RunWorkcell(args); }
  // hpa.json (and its map) of `model` in dir_/name.
  static fs::path Hpa(const std::string& model, const std::string& name) {
    const fs::path out = dir_ / name;
    const RunResult r =
        Run("hpa " + model + " --samples 100000 --cell 0.02 --quiet --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out / "hpa.json";
  }
  // A scene of `model` reading `hpa`, the weld bracket's bead as its path.
  static fs::path Scene(const std::string& name, const std::string& model, const fs::path& hpa,
                        const std::string& objective = "max_margin") {
    const fs::path path = dir_ / (name + ".yaml");
    std::ofstream(path) << "robot:\n  model: " << model << "\n  base: {xyz: [0, 0, 0.45]}\n"
                        << "hpa: {file: " << hpa.string() << ", threshold: 0.5}\n"
                        << "workpiece:\n  paths: [{file: " << WORKCELL_SOURCE_DIR
                        << "/scenes/weld_bracket/bead.csv}]\n"
                        << "  pose: {xyz: [1.0, 0.1, 0.35], rpy: [0, 0, 30]}\n"
                        << "  bounds: {x: [0.6, 1.45], y: [-0.3, 0.3], yaw: [-180, 180]}\n"
                        << "placement: {vary: workpiece, objective: " << objective << "}\n";
    return path;
  }

  static fs::path dir_;
};
fs::path CellTest::dir_;

const std::string kKukaDh = std::string(WORKCELL_SOURCE_DIR) + "/models/kuka_kr16_2.yaml";
const std::string kMh12 = std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml";
const std::string kKukaUrdf =
    std::string(WORKCELL_SHARED_DIR) + "/data/robots/kuka_kr16_2/urdf/kr16_2.urdf";

TEST_F(CellTest, TheKukaUrdfsHpaServesTheKukaDhModel) {
  if (!fs::exists(kKukaUrdf)) GTEST_SKIP() << kKukaUrdf << " is absent";
  // Named 'kuka_kr16_2' and 'KUKA KR 16-2 (specification)': once refused by the name.
  const fs::path hpa = Hpa(kKukaUrdf, "kuka_urdf");
  EXPECT_TRUE(Has(Slurp(hpa), "\"format\": \"urdf\""));
  EXPECT_TRUE(Has(Slurp(hpa), "\"tip_link\": \"tool0\""));
  const RunResult r = Run("check " + Scene("kuka_dh", kKukaDh, hpa).string() + " --quiet --out " +
                          (dir_ / "check_kuka").string());
  EXPECT_NE(r.exit_code, 2) << r.err;
  EXPECT_FALSE(Has(r.err, "another chain")) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "check_kuka" / "check.json"));
}

TEST_F(CellTest, AnotherRobotOrToolIsRefusedSayingWhatDiffers) {
  const fs::path mh12 = Hpa("models/motoman_mh12.yaml", "mh12");
  const RunResult robot = Run("check " + Scene("kuka_mh12", kKukaDh, mh12).string() +
                              " --quiet --out " + (dir_ / "c1").string());
  EXPECT_EQ(robot.exit_code, 2) << robot.err;
  EXPECT_TRUE(Has(robot.err, "hpa.file: " + mh12.string() + " was computed for another chain"))
      << robot.err;
  EXPECT_TRUE(Has(robot.err,
                  "joint 2 axis position (m, in B at q = 0): [0.26, 0, 0.675] here, "
                  "[0.155, 0, 0] there"))
      << robot.err;
  // One line, however many things differ.
  EXPECT_EQ(std::count(robot.err.begin(), robot.err.end(), '\n'), 1) << robot.err;
  // The same robot with a tool: the reference point differs.
  const fs::path tool_model = dir_ / "mh12_with_a_tool_model.yaml";
  std::string text = Slurp(std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml");
  const std::string wrist_centre = "tool: {xyz: [0, 0, -100], rpy: [0, 0, 0]}";
  ASSERT_NE(text.find(wrist_centre), std::string::npos);
  text.replace(text.find(wrist_centre), wrist_centre.size(), "tool: {xyz: [0, 0, 200]}");
  std::ofstream(tool_model) << text;
  const RunResult tool = Run("check " + Scene("mh12_tool", tool_model.string(), mh12).string() +
                             " --quiet --out " + (dir_ / "c2").string());
  EXPECT_EQ(tool.exit_code, 2) << tool.err;
  EXPECT_TRUE(Has(tool.err, "reference point (TCP) at q = 0")) << tool.err;
  // The same robot as computed: accepted.
  const RunResult same = Run("check " + Scene("mh12", kMh12, mh12).string() + " --quiet --out " +
                             (dir_ / "c3").string());
  EXPECT_NE(same.exit_code, 2) << same.err;
}

// A scene's robot.tool and an HPA of the bare model: refused with a `workcell hpa` command that
// takes the tool (--tool, m and deg); the hpa.json that command writes serves the scene.
TEST_F(CellTest, TheMismatchMessagesCommandMakesTheHpaOfTheScenesTool) {
  const fs::path bare = Hpa(kMh12, "mh12_bare");
  auto with_tool = [&](const std::string& name, const fs::path& hpa) {
    const fs::path path = Scene(name, kMh12, hpa);
    std::string text = Slurp(path);
    const std::string base = "  base: {xyz: [0, 0, 0.45]}\n";
    text.replace(text.find(base), base.size(),
                 base + "  tool: {xyz: [0.02, 0, 0.35], rpy: [0, 30, 0]}\n");
    std::ofstream(path) << text;
    return path;
  };
  const RunResult refused = Run("check " + with_tool("mh12_torch", bare).string() +
                                " --quiet --no-execution --out " + (dir_ / "t1").string());
  ASSERT_EQ(refused.exit_code, 2) << refused.err;
  const std::string command = "workcell hpa " + kMh12 + " --tool 0.02,0,0.35,0,30,0)";
  ASSERT_TRUE(Has(refused.err, command)) << refused.err;
  const fs::path out = dir_ / "mh12_torch_hpa";
  const RunResult made = Run("hpa " + kMh12 +
                             " --tool 0.02,0,0.35,0,30,0 --samples 100000 "
                             "--cell 0.02 --quiet --out " +
                             out.string());
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const RunResult served =
      Run("check " + with_tool("mh12_torch_served", out / "hpa.json").string() +
          " --quiet --no-execution --out " + (dir_ / "t2").string());
  EXPECT_NE(served.exit_code, 2) << served.err;
  EXPECT_FALSE(Has(served.err, "another chain")) << served.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "t2" / "check.json"));
  // Not six numbers: refused, naming the flag.
  const RunResult five =
      Run("hpa " + kMh12 + " --tool 0,0,0.35,0,30 --quiet --out " + (dir_ / "five").string());
  EXPECT_EQ(five.exit_code, 2);
  EXPECT_TRUE(Has(five.err, "--tool: expected 6 numbers X,Y,Z,ROLL,PITCH,YAW (m, deg), found 5"))
      << five.err;
}

TEST_F(CellTest, MaxIndexWorksWithASavedHpaAndNeedsItsMap) {
  const fs::path hpa = Hpa("models/motoman_mh12.yaml", "mh12_map");
  const fs::path scene = Scene("mh12_max_index", kMh12, hpa, "max_index");
  const RunResult r = Run("place " + scene.string() + " --quiet --out " + (dir_ / "p1").string());
  EXPECT_NE(r.exit_code, 2) << r.err;
  const std::string placement = Slurp(dir_ / "p1" / "placement.json");
  EXPECT_TRUE(Has(placement, "\"objective\": \"max_index\"")) << placement;
  // Without hpa_map.bin beside it, the file says where the map should be.
  fs::remove(hpa.parent_path() / "hpa_map.bin");
  const RunResult missing =
      Run("place " + scene.string() + " --quiet --out " + (dir_ / "p2").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(Has(missing.err, "the performance map " +
                                   (hpa.parent_path() / "hpa_map.bin").string() + " is missing"))
      << missing.err;
}

// check.json's first "worst_margin" (the whole check's), in metres.
double WorstMargin(const std::string& json) {
  const std::string key = "\"worst_margin\": ";
  const std::size_t at = json.find(key);
  EXPECT_NE(at, std::string::npos) << json.substr(0, 400);
  return at == std::string::npos ? 0.0 : std::stod(json.substr(at + key.size()));
}

TEST_F(CellTest, TheProcessHpaIsTheRegionComputedOrSaved) {
  const auto scene = [&](const std::string& name, const std::string& hpa) {
    const fs::path path = dir_ / (name + ".yaml");
    std::ofstream(path) << "robot:\n  model: " << kMh12 << "\n  base: {xyz: [0, 0, 0.45]}\n"
                        << "hpa: " << hpa
                        << "\nworkpiece:\n  paths: [{file: " << WORKCELL_SOURCE_DIR
                        << "/scenes/weld_bracket/bead.csv}]\n"
                        << "  pose: {xyz: [1.0, 0.1, 0.35], rpy: [0, 0, 30]}\n";
    return path;
  };
  const auto margin = [&](const fs::path& path, const std::string& out) {
    const RunResult r =
        Run("check " + path.string() + " --quiet --no-execution --out " + (dir_ / out).string());
    EXPECT_NE(r.exit_code, 2) << r.err;
    return WorstMargin(Slurp(dir_ / out / "check.json"));
  };
  const std::string settings = "{samples: 500000, cell: 0.02, seed: 3, threshold: 0.5";
  const double plain = margin(scene("plain", settings + "}"), "plain");
  const fs::path process = scene("process", settings + ", tool_axis: [0, 0, -1], tilt: 10}");
  const double down = margin(process, "process");
  // The tool pointing down within 10 deg costs reach: the bead keeps a smaller margin.
  EXPECT_LT(down, plain - 0.02);
  EXPECT_TRUE(Has(Slurp(dir_ / "process" / "check.json"), "\"hpa.tool_axis\""));
  // The same process HPA computed by `workcell hpa` and read from its file: the same margin.
  const fs::path saved = dir_ / "process_hpa";
  const RunResult hpa = Run("hpa " + kMh12 +
                            " --samples 500000 --cell 0.02 --seed 3 --tool-axis "
                            "0,0,-1 --tilt 10 --quiet --out " +
                            saved.string());
  ASSERT_EQ(hpa.exit_code, 0) << hpa.err;
  const double from_file =
      margin(scene("process_file", "{file: " + (saved / "hpa.json").string() + ", threshold: 0.5}"),
             "process_file");
  EXPECT_NEAR(from_file, down, 1e-5);
}

// The "name" values of a check.json's paths, in order.
std::vector<std::string> PathNames(const std::string& json) {
  std::vector<std::string> names;
  const std::string key = "\"name\": \"";
  for (std::size_t at = json.find(key); at != std::string::npos; at = json.find(key, at + 1)) {
    const std::size_t begin = at + key.size();
    names.push_back(json.substr(begin, json.find('"', begin) - begin));
  }
  return names;
}

TEST_F(CellTest, ThePlacedSceneChecksWithTheOriginalsPathNames) {
  const fs::path out = dir_ / "placed";
  const RunResult place = Run("place scenes/weld_bracket/scene.yaml --quiet --out " + out.string());
  ASSERT_EQ(place.exit_code, 0) << place.err;
  const std::string placed = Slurp(out / "scene.placed.yaml");
  // The original's comments survive.
  EXPECT_TRUE(Has(placed, "# Welding the seams of a bracket")) << placed;
  const RunResult a = Run("check scenes/weld_bracket/scene.yaml --quiet --out " +
                          (dir_ / "check_original").string());
  const RunResult b = Run("check " + (out / "scene.placed.yaml").string() + " --quiet --out " +
                          (dir_ / "check_placed").string());
  ASSERT_NE(a.exit_code, 2) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;  // placed: every point inside
  const std::vector<std::string> original =
      PathNames(Slurp(dir_ / "check_original" / "check.json"));
  const std::vector<std::string> names = PathNames(Slurp(dir_ / "check_placed" / "check.json"));
  ASSERT_EQ(original.size(), 5u);  // part.obj's two seams, seams.dxf's two layers, bead.csv
  EXPECT_EQ(names, original);
  EXPECT_EQ(original.back(), "bead.csv");
}

// The held-out cell (tests/apps/held_out/): the position-only optimum does not execute, another
// placement does, and place's search with the capability map returns one that executes as its
// first candidate. The scene's own pose is always one more candidate (it executes here).
TEST_F(CellTest, PlaceWithTheCapabilityMapFindsAnExecutablePlacementFirst) {
  const std::string held_out = std::string(WORKCELL_SOURCE_DIR) + "/tests/apps/held_out";
  // The scene computes its HPA: place adds the capability map and searches with it.
  RunResult r = Run("place " + held_out + "/scene.yaml --candidates 1 --quiet --out " +
                    (dir_ / "held_out_map").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(Has(r.out, "the map passes every point")) << r.out;
  EXPECT_TRUE(Has(r.out, "executes every path (1 of 2 candidates executed to find it)")) << r.out;
  const std::string json = Slurp(dir_ / "held_out_map" / "placement.json");
  EXPECT_TRUE(Has(json, "\"executable\": true")) << json;
  EXPECT_TRUE(Has(json, "\"map_passes\": true")) << json;
  EXPECT_TRUE(Has(json, "\"name\": \"execution\",\n      \"evaluations\": 1")) << json;

  // The same HPA saved without a map: the position-only search.
  const fs::path plain = dir_ / "held_out_plain";
  r = Run("hpa models/motoman_mh12.yaml --samples 2000000 --quiet --out " + plain.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path scene = dir_ / "held_out_plain.yaml";
  {
    std::string text = Slurp(held_out + "/scene.yaml");
    text.replace(text.find("hpa: {threshold: 0.5, samples: 2000000}"),
                 std::string("hpa: {threshold: 0.5, samples: 2000000}").size(),
                 "hpa: {file: " + (plain / "hpa.json").string() + ", threshold: 0.5}");
    text.replace(text.find("../../../models"), std::string("../../../models").size(),
                 std::string(WORKCELL_SOURCE_DIR) + "/models");
    text.replace(text.find("{file: line.csv}"), std::string("{file: line.csv}").size(),
                 "{file: " + held_out + "/line.csv}");
    std::ofstream(scene) << text;
  }
  // Its optimum does not execute: the scene's own pose, executed after it, does ...
  r = Run("place " + scene.string() + " --candidates 1 --quiet --out " + (dir_ / "p1").string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(Has(r.out, "(2 of 2 candidates executed to find it)")) << r.out;
  EXPECT_TRUE(Has(Slurp(dir_ / "p1" / "placement.json"), "\"xyz\": [1, 0, 0.6]"));
  // ... another of its candidates does.
  r = Run("place " + scene.string() + " --quiet --out " + (dir_ / "p32").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_FALSE(Has(r.out, "(1 of 32 candidates")) << r.out;
  EXPECT_FALSE(Has(r.out, "orientation (capability map")) << r.out;

  // The same HPA saved with its map (hpa --map-cell 0.04, place's own): place reads the map
  // beside the hpa.json instead of building one, and its first candidate executes again.
  const fs::path mapped = dir_ / "held_out_mapped";
  r = Run("hpa models/motoman_mh12.yaml --samples 2000000 --map-cell 0.04 --quiet --out " +
          mapped.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path mapped_scene = dir_ / "held_out_mapped.yaml";
  {
    std::string text = Slurp(scene);
    const std::string from = (plain / "hpa.json").string();
    text.replace(text.find(from), from.size(), (mapped / "hpa.json").string());
    std::ofstream(mapped_scene) << text;
  }
  r = Run("place " + mapped_scene.string() + " --candidates 1 --quiet --out " +
          (dir_ / "p_mapped").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(Has(r.out, "orientation (capability map, 41 points)")) << r.out;
  EXPECT_TRUE(Has(r.out, "(1 of 2 candidates executed to find it)")) << r.out;
}

}  // namespace
}  // namespace workcell
