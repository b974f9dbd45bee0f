#include "workcell/placement/support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "workcell/robot/pose.h"

namespace workcell::placement {
namespace {

const double kTol = 1e-12;
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Isometry3d Pose(double x, double y, double z, double roll = 0, double pitch = 0,
                       double yaw = 0) {
  return robot::PoseFromXyzRpy(Eigen::Vector3d(x, y, z), Eigen::Vector3d(roll, pitch, yaw));
}

// A 0.4 x 0.2 x 0.1 box part (its frame at its centre) on a 1.2 x 0.8 x 0.05 table whose top
// lies at z = 0.325.
Scene TableScene() {
  Scene scene;
  Obstacle table;
  table.name = "table";
  table.shape.kind = Shape::Kind::kBox;
  table.shape.box_size = Eigen::Vector3d(1.2, 0.8, 0.05);
  table.X_AO = Pose(1.0, 0.0, 0.3);
  scene.obstacles.push_back(table);
  scene.support = 0;
  scene.workpiece_mesh.kind = Shape::Kind::kBox;
  scene.workpiece_mesh.box_size = Eigen::Vector3d(0.4, 0.2, 0.1);
  scene.X_WP = Pose(1.0, 0.1, 0.9);
  return scene;
}

TEST(SupportTest, BoxTopFacePutsThePartsLowestPointsOnIt) {
  const Scene scene = TableScene();
  SupportGeometry g;
  std::string why;
  ASSERT_TRUE(SupportGeometry::Make(scene, &g, &why)) << why;
  EXPECT_EQ(g.name, "table");
  EXPECT_FALSE(g.disc);
  EXPECT_NEAR(g.top_z, 0.325, kTol);
  EXPECT_NEAR(g.part_bottom, -0.05, kTol);
  EXPECT_NEAR(g.SupportedZ(), 0.375, kTol);
  // The footprint is the part's bottom rectangle.
  ASSERT_EQ(g.footprint.size(), 4u);
  for (const Eigen::Vector2d& v : g.footprint) {
    EXPECT_NEAR(std::abs(v.x()), 0.2, kTol);
    EXPECT_NEAR(std::abs(v.y()), 0.1, kTol);
  }
  // At (1.0, 0.1), yaw 0: the nearest edge is the table's +y edge, 0.4 - 0.2 = 0.2 away.
  EXPECT_NEAR(g.FootprintInside(Pose(1.0, 0.1, 0.375)), 0.2, kTol);
  // Turned 90 deg about z: the part's 0.4 now runs along y: 0.4 - (0.1 + 0.2) = 0.1.
  EXPECT_NEAR(g.FootprintInside(Pose(1.0, 0.1, 0.375, 0, 0, 90 * kDeg)), 0.1, 1e-9);
  // Half over the +x edge (table to x = 1.6): a corner 0.1 beyond it.
  EXPECT_NEAR(g.FootprintInside(Pose(1.5, 0.0, 0.375)), -0.1, kTol);
  // A corner beyond the table's corner: its distance to the rectangle, (0.03, 0.04) away.
  EXPECT_NEAR(g.FootprintInside(Pose(1.6 - 0.2 + 0.03, 0.4 - 0.1 + 0.04, 0.375)), -0.05, 1e-9);
}

TEST(SupportTest, TiltedPartAndTurnedTable) {
  Scene scene = TableScene();
  // The part rolled 90 deg: its 0.2 edge now vertical, bottom 0.1 below its frame.
  scene.X_WP = Pose(1.0, 0.0, 0.9, 90 * kDeg, 0, 30 * kDeg);
  // The table turned 30 deg about z and one turned on its side (its y axis vertical).
  scene.obstacles[0].X_AO = Pose(1.0, 0.0, 0.3, 0, 0, 30 * kDeg);
  SupportGeometry g;
  ASSERT_TRUE(SupportGeometry::Make(scene, &g, nullptr));
  EXPECT_NEAR(g.part_bottom, -0.1, 1e-12);
  EXPECT_NEAR(g.SupportedZ(), 0.425, 1e-12);
  // Yaw does not change the lowest height.
  EXPECT_NEAR(g.FootprintInside(Pose(1.0, 0.0, 0.425, 90 * kDeg, 0, 30 * kDeg)), 0.4 - 0.05,
              1e-9);  // the footprint's 0.1 across along the table's 0.8
  scene.obstacles[0].X_AO = Pose(1.0, 0.0, 0.3, 90 * kDeg, 0, 0);
  ASSERT_TRUE(SupportGeometry::Make(scene, &g, nullptr));
  EXPECT_NEAR(g.top_z, 0.3 + 0.4, 1e-12);  // its 0.8 edge vertical
}

TEST(SupportTest, UprightCylinderHasADiscAndOneOnItsSideHasNoTopFace) {
  Scene scene = TableScene();
  Obstacle& stand = scene.obstacles[0];
  stand.shape = Shape();
  stand.shape.kind = Shape::Kind::kCylinder;
  stand.shape.radius = 0.5;
  stand.shape.height = 0.7;
  stand.X_AO = Pose(1.0, 0.0, 0.35);
  SupportGeometry g;
  ASSERT_TRUE(SupportGeometry::Make(scene, &g, nullptr));
  EXPECT_TRUE(g.disc);
  EXPECT_NEAR(g.top_z, 0.7, kTol);
  // The footprint's corner (0.2, 0.1) from (1.0, 0.1): sqrt(0.2^2 + 0.2^2) from the centre.
  EXPECT_NEAR(g.FootprintInside(Pose(1.0, 0.1, 0.75)), 0.5 - std::hypot(0.2, 0.2), kTol);
  stand.X_AO = Pose(1.0, 0.0, 0.35, 90 * kDeg, 0, 0);
  std::string why;
  EXPECT_FALSE(SupportGeometry::Make(scene, &g, &why));
  EXPECT_NE(why.find("'table' is a cylinder whose axis is not vertical (on its side): it has no "
                     "top face (a top face is a horizontal face at the top of the body"),
            std::string::npos)
      << why;
}

TEST(SupportTest, WhatCannotSupport) {
  std::string why;
  SupportGeometry g;
  Scene tilted = TableScene();
  tilted.obstacles[0].X_AO = Pose(1.0, 0.0, 0.3, 10 * kDeg, 0, 0);
  EXPECT_FALSE(SupportGeometry::Make(tilted, &g, &why));
  EXPECT_NE(why.find("is a box with no vertical edge: it has no top face"), std::string::npos)
      << why;
  Scene attached = TableScene();
  attached.obstacles[0].attach = Frame::kRobot;
  EXPECT_FALSE(SupportGeometry::Make(attached, &g, &why));
  EXPECT_NE(why.find("attached to the robot"), std::string::npos) << why;
  Scene shapeless = TableScene();
  shapeless.workpiece_mesh = Shape();
  EXPECT_FALSE(SupportGeometry::Make(shapeless, &g, &why));
  EXPECT_NE(why.find("give workpiece.mesh"), std::string::npos) << why;
  Scene inset = TableScene();
  inset.support_inset = 0.4;  // the table is 0.8 across
  EXPECT_FALSE(SupportGeometry::Make(inset, &g, &why));
  EXPECT_NE(why.find("leaves nothing of 'table''s top face"), std::string::npos) << why;
}

TEST(SupportTest, AdjustableFixtureRisesToThePartFromItsBottom) {
  Scene scene = TableScene();
  scene.workpiece_bounds.z = std::make_pair(0.5, 1.0);  // the part frame's z
  SupportGeometry g;
  ASSERT_TRUE(SupportGeometry::Make(scene, &g, nullptr));
  EXPECT_TRUE(g.adjustable);
  EXPECT_NEAR(g.bottom_z, 0.0, kTol);  // the floor
  // The part at z = 0.8: its bottom at 0.75, the riser from the floor to 0.75.
  const Obstacle riser = g.Placed(scene.obstacles[0], Pose(1.0, 0.1, 0.8));
  EXPECT_NEAR(riser.shape.box_size.z(), 0.75, kTol);
  EXPECT_NEAR(riser.X_AO.translation().z(), 0.375, kTol);
  EXPECT_NEAR(riser.shape.box_size.x(), 1.2, kTol);  // the table's outline
  const std::vector<Obstacle> placed = PlacedObstacles(scene, Pose(1.0, 0.1, 0.8));
  EXPECT_NEAR(placed[0].shape.box_size.z(), 0.75, kTol);
  // A bound that puts the part below the floor cannot be met by any riser.
  scene.workpiece_bounds.z = std::make_pair(0.02, 1.0);
  std::string why;
  EXPECT_FALSE(SupportGeometry::Make(scene, &g, &why));
  EXPECT_NE(why.find("below the floor under 'table'"), std::string::npos) << why;
  // The part's bottom on the floor itself (its frame 0.05 m above it): a riser of no height.
  scene.workpiece_bounds.z = std::make_pair(0.05, 1.0);
  EXPECT_TRUE(SupportGeometry::Make(scene, &g, &why)) << why;
}

TEST(SupportTest, PedestalGrowsTheFootprintFromTheFloorToTheBase) {
  Scene scene = TableScene();
  scene.footprint.kind = Shape::Kind::kCylinder;
  scene.footprint.radius = 0.3;
  scene.footprint.height = 0.45;
  scene.X_BFoot = Pose(0, 0, -0.225);  // its top at the base
  EXPECT_FALSE(HasPedestal(scene));
  scene.robot_bounds.z = std::make_pair(0.3, 1.2);
  ASSERT_TRUE(HasPedestal(scene));
  const auto [shape, X_BFoot] = PedestalAt(scene, Pose(0.2, 0, 0.9));
  EXPECT_NEAR(shape.height, 0.9, kTol);  // floor to base
  EXPECT_NEAR(X_BFoot.translation().z(), -0.45, kTol);
  EXPECT_NEAR(shape.radius, 0.3, kTol);
}

}  // namespace
}  // namespace workcell::placement
