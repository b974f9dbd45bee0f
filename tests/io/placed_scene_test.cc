#include "workcell/io/placed_scene.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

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
  EXPECT_EQ(placed.workpiece_mesh.mesh.triangles.size(), scene.workpiece_mesh.mesh.triangles.size());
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

}  // namespace
}  // namespace workcell::io
