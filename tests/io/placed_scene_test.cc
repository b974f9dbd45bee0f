#include "workcell/io/placed_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "test_models.h"
#include "workcell/io/scene_file.h"
#include "workcell/robot/pose.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;
constexpr double kTol = 1e-8;  // the file's numbers: 9 decimals of m, 6 of deg

class PlacedSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("placed_scene_test_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    fs::create_directories(out_ / "deep" / "er");
  }
  void TearDown() override { fs::remove_all(out_); }
  fs::path out_;
};

TEST_F(PlacedSceneTest, ThePlacedPosesAreWrittenAndTheSceneLoadsFromItsNewFolder) {
  const placement::Scene scene = LoadScene(test::SourcePath("scenes/weld_bracket/scene.yaml"));
  placement::PlacementResult result;
  result.X_WP = robot::PoseFromXyzRpy({1.25, -0.3, 0.4}, {0, 0, 0.7});
  result.X_WB = robot::PoseFromXyzRpy({0.1, 0.2, 0.45}, {0, 0, -0.2});
  const fs::path dir = out_ / "deep" / "er";
  std::ofstream(dir / "scene.placed.yaml") << PlacedSceneYaml(scene, result, dir.string());
  const placement::Scene placed = LoadScene((dir / "scene.placed.yaml").string());
  EXPECT_TRUE(placed.X_WP.isApprox(result.X_WP, kTol));
  EXPECT_TRUE(placed.X_WB.isApprox(result.X_WB, kTol));
  // The same files, found through the rewritten relative paths, and named as the scene names.
  EXPECT_EQ(placed.model_path, scene.model_path);
  ASSERT_EQ(placed.paths.size(), scene.paths.size());
  for (std::size_t k = 0; k < placed.paths.size(); ++k) {
    EXPECT_EQ(placed.paths[k].points_P, scene.paths[k].points_P) << k;
  }
  EXPECT_EQ(placed.workpiece_mesh.mesh.triangles.size(),
            scene.workpiece_mesh.mesh.triangles.size());
}

TEST_F(PlacedSceneTest, AWorkpiecePoseAliasingTheBasesIsWrittenAsItsOwn) {
  // `pose: *p0` once came out as `pose: *1`: the placed pose written into the shared node.
  const std::string bead = test::SourcePath("scenes/weld_bracket/bead.csv");
  const std::string model = test::SourcePath("models/motoman_mh12.yaml");
  std::ofstream(out_ / "scene.yaml")
      << "robot: {model: '" << model << "', base: &p0 {xyz: [0, 0, 0.45], rpy: [0, 0, 0]}}\n"
      << "workpiece:\n  paths: [{file: \"" << bead << "\"}]\n  pose: *p0\n";
  const placement::Scene scene = LoadScene((out_ / "scene.yaml").string());
  placement::PlacementResult result;
  result.X_WB = scene.X_WB;
  result.X_WP = robot::PoseFromXyzRpy({1.1, 0.1, 0.4}, {0, 0, 0.5});
  const fs::path dir = out_ / "deep" / "er";
  const std::string text = PlacedSceneYaml(scene, result, dir.string());
  EXPECT_EQ(text.find('*'), std::string::npos) << text;
  std::ofstream(dir / "scene.placed.yaml") << text;
  const placement::Scene placed = LoadScene((dir / "scene.placed.yaml").string());
  EXPECT_TRUE(placed.X_WP.isApprox(result.X_WP, kTol)) << text;
  EXPECT_TRUE(placed.X_WB.isApprox(result.X_WB, kTol)) << text;
  EXPECT_EQ(placed.paths.size(), scene.paths.size()) << text;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A cell in a folder of its own: scene.yaml with comments, a bead and the model beside it.
fs::path WriteCell(const fs::path& dir, const std::string& pose_line) {
  fs::create_directories(dir / "paths");
  fs::copy_file(test::SourcePath("scenes/weld_bracket/bead.csv"), dir / "paths" / "bead.csv",
                fs::copy_options::overwrite_existing);
  fs::copy_file(test::SourcePath("models/motoman_mh12.yaml"), dir / "mh12.yaml",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "scene.yaml") << "# A cell of my own.\n"
                                       "units: {length: mm, angle: deg}   # millimetres here\n"
                                       "robot:\n"
                                       "  model: mh12.yaml\n"
                                       "  base: {xyz: [0, 0, 450], rpy: [0, 0, 0]}\n"
                                       "workpiece:\n"
                                       "  paths:\n"
                                       "    - {file: paths/bead.csv}   # the bead\n"
                                       "    - file: 'paths/bead.csv'\n"
                                    << pose_line
                                    << "  bounds: {x: [600, 1450], y: [-300, 300]}\n"
                                       "placement: {vary: workpiece}  # keep\n";
  return dir / "scene.yaml";
}

TEST_F(PlacedSceneTest, CommentsStayAndOnlyThePlacedPoseAndPathsChange) {
  const fs::path scene_path =
      WriteCell(out_ / "cell", "  pose: {xyz: [1000, 100, 350], rpy: [0, 0, 30]}  # start\n");
  const placement::Scene scene = LoadScene(scene_path.string());
  placement::PlacementResult result;
  result.X_WB = scene.X_WB;
  result.X_WP = robot::PoseFromXyzRpy({1.25, -0.3, 0.4}, {0, 0, 0.5});
  const fs::path dir = out_ / "cell" / "out";  // inside the cell: paths one folder up
  fs::create_directories(dir);
  const std::string text = PlacedSceneYaml(scene, result, dir.string());
  const std::string original = Slurp(scene_path);
  EXPECT_NE(text.find("# A cell of my own.\n"), std::string::npos) << text;
  EXPECT_NE(text.find("units: {length: mm, angle: deg}   # millimetres here\n"), std::string::npos);
  EXPECT_NE(text.find("placement: {vary: workpiece}  # keep\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  model: ../mh12.yaml\n"), std::string::npos) << text;
  EXPECT_NE(text.find("    - {file: ../paths/bead.csv, name: paths/bead.csv}   # the bead\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("    - file: ../paths/bead.csv\n      name: paths/bead.csv\n"),
            std::string::npos)
      << text;
  // The pose in the file's millimetres and degrees (0.5 rad = 28.647890 deg), its comment
  // kept; the base (not varied) as written.
  EXPECT_NE(text.find("  pose: {xyz: [1250, -300, 400], rpy: [0, 0, 28.64789]}  # start\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  base: {xyz: [0, 0, 450], rpy: [0, 0, 0]}\n"), std::string::npos);
  EXPECT_EQ(text.find("re-written by yaml-cpp"), std::string::npos) << text;
  std::ofstream(dir / "scene.placed.yaml") << text;
  const placement::Scene placed = LoadScene((dir / "scene.placed.yaml").string());
  EXPECT_TRUE(placed.X_WP.isApprox(result.X_WP, kTol));
  ASSERT_EQ(placed.paths.size(), scene.paths.size());
  for (std::size_t k = 0; k < placed.paths.size(); ++k) {
    EXPECT_EQ(placed.paths[k].name, scene.paths[k].name) << k;  // as the original names them
    EXPECT_EQ(placed.paths[k].points_P, scene.paths[k].points_P) << k;
  }
  EXPECT_EQ(original, Slurp(scene_path));  // the input is not touched
}

TEST_F(PlacedSceneTest, PathsClimbingToTheRootAreWrittenAbsolute) {
  // An output folder with nothing but / in common with the scene's (here: the sources and the
  // temporary folder) gets absolute paths, not ../../../.. up to the root.
  const placement::Scene scene = LoadScene(test::SourcePath("scenes/weld_bracket/scene.yaml"));
  placement::PlacementResult result;
  result.X_WP = scene.X_WP;
  result.X_WB = scene.X_WB;
  const fs::path dir = out_ / "deep" / "er";
  const std::string text = PlacedSceneYaml(scene, result, dir.string());
  if (fs::weakly_canonical(dir).begin()->string() == "/" &&
      *std::next(fs::weakly_canonical(dir).begin()) !=
          *std::next(fs::weakly_canonical(test::SourcePath("models")).begin())) {
    EXPECT_NE(text.find("  model: " + fs::weakly_canonical(scene.model_path).generic_string()),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("../"), std::string::npos) << text;
  }
  EXPECT_NE(text.find("# Welding the seams of a bracket"), std::string::npos) << text;
}

TEST_F(PlacedSceneTest, ABlockPoseIsRewrittenWholeAndStillLoads) {
  const fs::path scene_path =
      WriteCell(out_ / "block", "  pose:\n    xyz: [1000, 100, 350]\n    rpy: [0, 0, 30]\n");
  const placement::Scene scene = LoadScene(scene_path.string());
  placement::PlacementResult result;
  result.X_WB = scene.X_WB;
  result.X_WP = robot::PoseFromXyzRpy({1.1, 0.2, 0.3}, {0, 0, -0.4});
  const fs::path dir = out_ / "block" / "out";
  fs::create_directories(dir);
  const std::string text = PlacedSceneYaml(scene, result, dir.string());
  EXPECT_NE(text.find("re-written by yaml-cpp"), std::string::npos) << text;
  std::ofstream(dir / "scene.placed.yaml") << text;
  const placement::Scene placed = LoadScene((dir / "scene.placed.yaml").string());
  EXPECT_TRUE(placed.X_WP.isApprox(result.X_WP, kTol)) << text;
  ASSERT_EQ(placed.paths.size(), scene.paths.size());
  EXPECT_EQ(placed.paths[0].name, scene.paths[0].name);
}

}  // namespace
}  // namespace workcell::io
