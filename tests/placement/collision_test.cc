#include "workcell/placement/collision.h"

#include "workcell/io/mesh_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace workcell::placement {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// A workpiece mesh: the cube [-0.05, 0.05]^3 as an OBJ, an obstacle box 0.2 wide at x = 0.5 and
// a footprint cylinder of radius 0.1 at the base.
class CollisionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "workcell_collision_test";
    fs::create_directories(dir_);
    std::ofstream obj(dir_ / "cube.obj");
    for (int k = 0; k < 8; ++k) {
      obj << "v " << (k & 1 ? 0.05 : -0.05) << " " << (k & 2 ? 0.05 : -0.05) << " "
          << (k & 4 ? 0.05 : -0.05) << "\n";
    }
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    obj.close();
    scene_.workpiece_mesh.kind = Shape::Kind::kMesh;
    scene_.workpiece_mesh.mesh = io::LoadMesh((dir_ / "cube.obj").string(), 1.0);
    Obstacle box;
    box.name = "box";
    box.shape.kind = Shape::Kind::kBox;
    box.shape.box_size = Eigen::Vector3d(0.2, 0.2, 0.2);
    box.X_WO = At(0.5, 0, 0);
    scene_.obstacles.push_back(box);
    scene_.footprint.kind = Shape::Kind::kCylinder;
    scene_.footprint.radius = 0.1;
    scene_.footprint.height = 0.2;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  Scene scene_;
};

TEST_F(CollisionTest, DistancesBetweenSeparateBodies) {
  const CollisionWorld dut(scene_);
  EXPECT_FALSE(dut.empty());
  // Cube at x = 0, box from 0.4: 0.35 apart; footprint (radius 0.1) at x = -1: 0.85 from the
  // cube. The least is the cube and the box.
  const Clearance c = dut.Query(At(0, 0, 0), At(-1, 0, 0));
  EXPECT_NEAR(c.distance, 0.35, 1e-6);
  EXPECT_EQ(c.pair, "workpiece/box");
  // Footprint next to the box: 0.4 - (0.1 + 0.25) = 0.05.
  const Clearance f = dut.Query(At(0, 2, 0), At(0.25, 0, 0));
  EXPECT_NEAR(f.distance, 0.05, 1e-6);
  EXPECT_EQ(f.pair, "footprint/box");
  // Workpiece and footprint: cube at x = 0.3, cylinder at 0: 0.3 - 0.05 - 0.1.
  const Clearance w = dut.Query(At(0.3, 0, 0.5), At(0, 0, 0.5));
  EXPECT_NEAR(w.distance, 0.15, 1e-6);
  EXPECT_EQ(w.pair, "workpiece/footprint");
}

TEST_F(CollisionTest, OverlapIsNegative) {
  const CollisionWorld dut(scene_);
  const Clearance c = dut.Query(At(0.45, 0, 0), At(-1, 0, 0));
  EXPECT_LT(c.distance, 0.0);
  EXPECT_EQ(c.pair, "workpiece/box");
  const Clearance f = dut.Query(At(0, 2, 0), At(0.35, 0, 0));
  EXPECT_LT(f.distance, 0.0);
  EXPECT_EQ(f.pair, "footprint/box");
}

TEST_F(CollisionTest, NothingToCollide) {
  Scene empty;
  EXPECT_TRUE(CollisionWorld(empty).empty());
  Scene only_obstacles = scene_;
  only_obstacles.workpiece_mesh = Shape();
  only_obstacles.footprint = Shape();
  EXPECT_TRUE(CollisionWorld(only_obstacles).empty());
}

}  // namespace
}  // namespace workcell::placement
