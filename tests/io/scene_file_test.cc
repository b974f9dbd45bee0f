#include "workcell/io/scene_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>

#include "mesh_file.h"
#include "workcell/common/input_error.h"
#include "workcell/io/model_file.h"
#include "workcell/robot/kinematics.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;
const double kTol = 1e-12;

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("workcell_scene_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "parts");
    Write("parts/bead.csv", "x,y,z\n0,0,0\n100,0,0\n100,50,0\n");
    Write("parts/part.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nf 1 2 3\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  // A valid scene in millimetres and degrees, with `extra` appended at the top level.
  std::string SceneText(const std::string& robot_extra = "", const std::string& extra = "") {
    return "units: {length: mm, angle: deg}\n"
           "robot:\n"
           "  model: " +
           std::string(WORKCELL_SOURCE_DIR) +
           "/models/motoman_mh12.yaml\n"
           "  base: {xyz: [100, 200, 450], rpy: [0, 0, 90]}\n"
           "  footprint: {cylinder: {radius: 300, height: 450}, xyz: [0, 0, -225]}\n" +
           robot_extra +
           "hpa: {threshold: 0.6, samples: 1000, cell: 20, lists: 50, seed: 3}\n"
           "workpiece:\n"
           "  mesh: parts/part.obj\n"
           "  paths:\n"
           "    - {file: parts/bead.csv}\n"
           "  pose: {xyz: [1000, 0, 200], rpy: [0, 0, 30]}\n"
           "  bounds: {x: [400, 1600], yaw: [-180, 180]}\n"
           "obstacles:\n"
           "  - {name: table, box: [1200, 800, 50], pose: {xyz: [1000, 0, 100]}}\n"
           "  - {name: post, cylinder: {radius: 50, height: 1000}}\n"
           "placement: {vary: both, margin: 20, clearance: 5, objective: min_displacement}\n" +
           extra;
  }
  std::string Load(const std::string& text) {
    Write("scene.yaml", text);
    try {
      LoadScene((dir_ / "scene.yaml").string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

// Every key and file is checked before a mesh is read: an unreadable (here: garbage) mesh is
// not what a scene with a mistyped key or a missing hpa.file is told first.
TEST_F(SceneTest, KeysAndFilesAreCheckedBeforeAnyMeshIsRead) {
  Write("parts/garbage.stl", "solid nothing\nthis is not a mesh\n");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = SceneText();
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const std::string garbage_obstacle =
      "  - {name: post, cylinder: {radius: 50, height: 1000}}\n"
      "  - {name: junk, mesh: parts/garbage.stl}\n";
  const std::string post = "  - {name: post, cylinder: {radius: 50, height: 1000}}\n";
  // The garbage mesh alone is refused, naming its key: it is read.
  const std::string alone = Load(with(post, garbage_obstacle));
  EXPECT_NE(alone.find("obstacles[2].mesh"), std::string::npos) << alone;
  // A mistyped key of the last section read is named instead.
  std::string typo = with(post, garbage_obstacle);
  typo.replace(typo.find("clearance: 5"), 12, "clearence: 5");
  const std::string key = Load(typo);
  EXPECT_NE(key.find("clearence"), std::string::npos) << key;
  EXPECT_EQ(key.find("obstacles[2].mesh"), std::string::npos) << key;
  // And a missing hpa.file.
  std::string missing = with(post, garbage_obstacle);
  const std::string hpa = "hpa: {threshold: 0.6, samples: 1000, cell: 20, lists: 50, seed: 3}\n";
  missing.replace(missing.find(hpa), hpa.size(), "hpa: {file: nowhere/hpa.json}\n");
  const std::string file = Load(missing);
  EXPECT_NE(file.find("hpa.file"), std::string::npos) << file;
  EXPECT_NE(file.find("nowhere/hpa.json"), std::string::npos) << file;
  EXPECT_EQ(file.find("obstacles[2].mesh"), std::string::npos) << file;
  // A path file that does not parse is read with the meshes: a mistyped key is named first.
  Write("parts/garbage.csv", "x,y,z\n1,2\n");
  std::string bad_path = with("parts/bead.csv", "parts/garbage.csv");
  const std::string path_alone = Load(bad_path);
  EXPECT_NE(path_alone.find("workpiece.paths[0].file"), std::string::npos) << path_alone;
  bad_path.replace(bad_path.find("clearance: 5"), 12, "clearence: 5");
  const std::string path_key = Load(bad_path);
  EXPECT_NE(path_key.find("clearence"), std::string::npos) << path_key;
  EXPECT_EQ(path_key.find("garbage.csv"), std::string::npos) << path_key;
}

TEST_F(SceneTest, ReadsEverySectionInSiUnits) {
  Write("scene.yaml", SceneText());
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  EXPECT_EQ(s.robot.name, "Motoman MH12 (paper, Table 1)");
  EXPECT_LT((s.X_WB.translation() - Eigen::Vector3d(0.1, 0.2, 0.45)).norm(), kTol);
  EXPECT_LT((s.X_WB.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), kTol);
  EXPECT_EQ(s.footprint.kind, placement::Shape::Kind::kCylinder);
  EXPECT_NEAR(s.footprint.radius, 0.3, kTol);
  EXPECT_NEAR(s.X_BFoot.translation().z(), -0.225, kTol);
  EXPECT_EQ(s.hpa.threshold, 0.6);
  EXPECT_EQ(s.hpa.options.samples, 1000);
  EXPECT_NEAR(s.hpa.options.cell, 0.02, kTol);
  EXPECT_EQ(s.hpa.options.lists, 50);
  EXPECT_EQ(s.hpa.options.seed, 3u);
  ASSERT_EQ(s.paths.size(), 1u);
  EXPECT_EQ(s.paths[0].name, "parts/bead.csv");
  ASSERT_EQ(s.paths[0].points_P.size(), 3u);
  EXPECT_LT((s.paths[0].points_P[2] - Eigen::Vector3d(0.1, 0.05, 0)).norm(), kTol);
  EXPECT_EQ(s.workpiece_mesh.kind, placement::Shape::Kind::kMesh);
  EXPECT_EQ(s.workpiece_mesh.mesh_file, (dir_ / "parts/part.obj").lexically_normal().string());
  EXPECT_NEAR(s.X_WP.translation().x(), 1.0, kTol);
  EXPECT_NEAR(std::atan2(s.X_WP.linear()(1, 0), s.X_WP.linear()(0, 0)), 30 * kDeg, kTol);
  ASSERT_TRUE(s.workpiece_bounds.x.has_value());
  EXPECT_NEAR(s.workpiece_bounds.x->first, 0.4, kTol);
  EXPECT_NEAR(s.workpiece_bounds.yaw->second, 180 * kDeg, kTol);
  EXPECT_FALSE(s.workpiece_bounds.y.has_value());
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].name, "table");
  EXPECT_NEAR(s.obstacles[0].shape.box_size.x(), 1.2, kTol);
  EXPECT_EQ(s.obstacles[1].shape.kind, placement::Shape::Kind::kCylinder);
  EXPECT_EQ(s.placement.vary, placement::Vary::kBoth);
  EXPECT_NEAR(s.placement.margin, 0.02, kTol);
  EXPECT_EQ(s.placement.objective, placement::Objective::kMinDisplacement);
}

TEST_F(SceneTest, DefaultsWhenOptionalSectionsAreAbsent) {
  Write("minimal.yaml",
        "robot: {model: " + std::string(WORKCELL_SOURCE_DIR) +
            "/models/puma560.yaml}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n");
  const placement::Scene s = LoadScene((dir_ / "minimal.yaml").string());
  EXPECT_EQ(s.hpa.threshold, 0.5);
  EXPECT_TRUE(s.hpa.file.empty());
  EXPECT_TRUE(s.X_WB.isApprox(Eigen::Isometry3d::Identity()));
  // Metres by default: the CSV's 100 is 100 m.
  EXPECT_NEAR(s.paths[0].points_P[1].x(), 100.0, kTol);
  EXPECT_EQ(s.placement.vary, placement::Vary::kWorkpiece);
  EXPECT_TRUE(s.obstacles.empty());
}

// robot.tool replaces the model's tool (the MH12 model's leads back to the wrist centre): X_FT
// is the TCP in the flange F, the shape is posed in F, `contact` is in millimetres.
TEST_F(SceneTest, RobotToolIsTheTcpInTheFlange) {
  Write("scene.yaml",
        SceneText("  tool: {xyz: [0, 0, 350], rpy: [0, 0, 90], contact: 8,\n"
                  "         shape: {cylinder: {radius: 20, height: 350}, xyz: [0, 0, 175]}}\n"));
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  EXPECT_TRUE(s.tool.given);
  EXPECT_LT((s.robot.X_FT.translation() - Eigen::Vector3d(0, 0, 0.35)).norm(), kTol);
  EXPECT_LT((s.robot.X_FT.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(),
            kTol);
  EXPECT_EQ(s.tool.shape.kind, placement::Shape::Kind::kCylinder);
  EXPECT_NEAR(s.tool.shape.radius, 0.02, kTol);
  EXPECT_NEAR(s.tool.X_FS.translation().z(), 0.175, kTol);
  EXPECT_NEAR(s.tool.contact, 0.008, kTol);
  // The TCP is 350 mm out of the flange face, which is 100 mm beyond the wrist centre.
  robot::KinematicsData data;
  robot::JointVector q = robot::JointVector::Zero(6);
  robot::ForwardKinematics(s.robot, q, &data);
  EXPECT_NEAR((data.X_BT.translation() - data.X_BJ[5].translation()).norm(), 0.45, kTol);

  // Without robot.tool the model's own tool stays: the MH12's wrist centre, contact 5 mm.
  Write("plain.yaml", SceneText());
  const placement::Scene plain = LoadScene((dir_ / "plain.yaml").string());
  EXPECT_FALSE(plain.tool.given);
  EXPECT_NEAR(plain.tool.contact, 0.005, kTol);
  EXPECT_TRUE((plain.robot.X_NF * plain.robot.X_FT).translation() == Eigen::Vector3d::Zero());
}

TEST_F(SceneTest, BadToolsNameTheKey) {
  const std::pair<std::string, std::string> cases[] = {
      {"  tool: {xyz: [0, 0, 30000]}\n", "robot.tool.xyz: expected a TCP within 20 m"},
      {"  tool: {xyz: [0, 0, 100], contact: -1}\n", "robot.tool.contact: expected a length"},
      {"  tool: {xyz: [0, 0, 100], length: 3}\n", "robot.tool.length: unknown key"},
      {"  tool: {shape: {cylinder: {radius: 20}}}\n", "robot.tool.shape.cylinder.height"},
      {"  tool: {shape: {mesh: nope.stl}}\n", "robot.tool.shape.mesh: cannot open mesh file"},
      {"  tool: {shape: {xyz: [0, 0, 1]}}\n", "robot.tool.shape: expected exactly one of box"},
  };
  for (const auto& [robot_extra, words] : cases) {
    const std::string message = Load(SceneText(robot_extra));
    EXPECT_NE(message.find(words), std::string::npos) << robot_extra << " gave: " << message;
    EXPECT_NE(message.find("scene.yaml"), std::string::npos) << message;
  }
}

TEST_F(SceneTest, BadScenesNameTheKeyAndWhatWasFound) {
  struct Case {
    std::string text;
    std::vector<std::string> message;
  };
  const std::string model = std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml";
  const Case cases[] = {
      {SceneText("", "colour: red\n"), {"colour: unknown key", "expected one of"}},
      {SceneText("  speed: 3\n"), {"robot.speed: unknown key"}},
      {"workpiece: {paths: [{file: parts/bead.csv}]}\n", {"robot: missing required key"}},
      {"robot: {model: nope.yaml}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n",
       {"nope.yaml: cannot open model file"}},
      {"robot: {model: " + model + "}\nworkpiece: {paths: [{file: missing.csv}]}\n",
       {"workpiece.paths[0].file", "cannot open path file", "missing.csv"}},
      {"robot: {model: " + model + "}\nworkpiece: {paths: []}\n",
       {"workpiece.paths: expected a non-empty list"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}], "
           "pose: {xyz: [1e9, 0, 0]}}\n",
       {"workpiece.pose.xyz: expected a length within 1000 m, found 1000000000 m"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}], "
           "bounds: {x: [-1, 5000]}}\n",
       {"workpiece.bounds.x: expected a length within 1000 m, found 5000 m"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "obstacles: [{name: wall, box: [1, 1e7, 1]}]\n",
       {"obstacles[0].box: expected a length within 1000 m"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "placement: {vary: base, vary: workpiece}\n",
       {"placement.vary: duplicate key"}},
      {"robot: {model: " + model +
           ", base: {xyz: [0, 0]}}\nworkpiece: {paths: [{file: "
           "parts/bead.csv}]}\n",
       {"robot.base.xyz: expected a list of 3 numbers, found a list of 2"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}], bounds: "
           "{x: [2, 1]}}\n",
       {"workpiece.bounds.x", "min <= max"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "obstacles: [{box: [1, 1, 1], cylinder: {radius: 1, height: 1}}]\n",
       {"obstacles[0]: expected exactly one of box, cylinder, mesh, found 2"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "obstacles: [{box: [1, -1, 1]}]\n",
       {"obstacles[0].box: expected three edge lengths > 0"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "placement: {vary: table}\n",
       {"placement.vary: expected workpiece, base or both (or a list of workpiece and base), found "
        "'table'"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "placement: {objective: fastest}\n",
       {"placement.objective"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "hpa: {file: hpa.json, samples: 100}\n",
       {"hpa.samples: applies to a computed HPA"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "hpa: {cell: -1}\n",
       {"hpa.cell: expected a length > 0"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "hpa: {samples: 2.5}\n",
       {"hpa.samples: expected a whole number"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n"
           "hpa: {threshold: 1.5}\n",
       {"hpa:", "fraction of index_max"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {paths: [{file: parts/bead.csv}], pose: "
           "{xyz: [0, 0, .nan]}}\n",
       {"workpiece.pose.xyz[2]: expected a finite number"}},
      {"robot: {model: " + model +
           "}\nworkpiece: {mesh: nope.stl, paths: [{file: "
           "parts/bead.csv}]}\n",
       {"workpiece.mesh: cannot open mesh file"}},
      {"[1, 2]\n", {"expected a mapping"}},
  };
  for (const Case& c : cases) {
    const std::string message = Load(c.text);
    ASSERT_FALSE(message.empty()) << c.text;
    EXPECT_NE(message.find((dir_ / "scene.yaml").string()), std::string::npos) << message;
    for (const std::string& part : c.message) {
      EXPECT_NE(message.find(part), std::string::npos)
          << "missing '" << part << "' in: " << message;
    }
  }
}

// workpiece.support, attach, allowed_contacts and placement.vary as a list (issue 12).
TEST_F(SceneTest, SupportsAttachmentsAllowedContactsAndVaryAsAList) {
  const std::string model = std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml";
  const std::string head =
      "units: {length: mm, angle: deg}\n"
      "robot: {model: " +
      model +
      "}\n"
      "workpiece:\n"
      "  mesh: parts/part.obj\n"
      "  paths: [{file: parts/bead.csv}]\n"
      "  pose: {xyz: [1000, 0, 125]}\n";
  const std::string obstacles =
      "obstacles:\n"
      "  - {name: table, box: [1200, 800, 50], pose: {xyz: [1000, 0, 100]}}\n"
      "  - {name: clamp, box: [20, 20, 40], attach: workpiece, pose: {xyz: [50, 0, 20]}}\n"
      "  - {name: cabinet, box: [400, 400, 800], attach: robot, pose: {xyz: [-500, 0, 0]}}\n"
      "  - {name: post, cylinder: {radius: 50, height: 1000}, pose: {xyz: [0, 1000, 500]}}\n";
  Write("scene.yaml", head + "  support: table\n  support_inset: 10\n" + obstacles +
                          "allowed_contacts: [[clamp, table], [paths, post]]\n"
                          "placement: {vary: [workpiece, base]}\n");
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  EXPECT_EQ(s.support, 0);
  EXPECT_NEAR(s.support_inset, 0.01, kTol);
  EXPECT_EQ(s.obstacles[1].attach, placement::Frame::kWorkpiece);
  EXPECT_EQ(s.obstacles[2].attach, placement::Frame::kRobot);
  EXPECT_EQ(s.obstacles[3].attach, placement::Frame::kWorld);
  EXPECT_NEAR(s.obstacles[1].X_AO.translation().x(), 0.05, kTol);
  ASSERT_EQ(s.allowed_contacts.size(), 2u);
  EXPECT_TRUE(s.ContactAllowed("table", "clamp"));
  EXPECT_TRUE(s.ContactAllowed("post", "paths"));
  EXPECT_TRUE(s.ContactAllowed("workpiece", "table"));  // the part and its support
  EXPECT_FALSE(s.ContactAllowed("workpiece", "post"));
  EXPECT_EQ(s.placement.vary, placement::Vary::kBoth);
  // Attached obstacles are posed by their frame.
  const Eigen::Isometry3d X_WP = Eigen::Isometry3d(Eigen::Translation3d(1, 2, 3));
  EXPECT_TRUE(s.obstacles[1]
                  .PoseInWorld(X_WP, Eigen::Isometry3d::Identity())
                  .translation()
                  .isApprox(Eigen::Vector3d(1.05, 2, 3.02), kTol));
  for (const auto& [vary, expected] :
       {std::pair<std::string, placement::Vary>{"[workpiece]", placement::Vary::kWorkpiece},
        {"[base]", placement::Vary::kBase},
        {"[base, workpiece]", placement::Vary::kBoth}}) {
    Write("scene.yaml", head + obstacles + "placement: {vary: " + vary + "}\n");
    EXPECT_EQ(LoadScene((dir_ / "scene.yaml").string()).placement.vary, expected) << vary;
  }

  struct Case {
    std::string text;
    std::vector<std::string> message;
  };
  const Case cases[] = {
      {head + "  support: bench\n" + obstacles,
       {"scene.yaml:7: workpiece.support: expected the name of an obstacle, found 'bench' "
        "(obstacles: table, clamp, cabinet, post)"}},
      {head + "  support: roller\n" + obstacles +
           "  - {name: roller, cylinder: {radius: 50, height: 1000}, pose: {rpy: [90, 0, 0]}}\n",
       {"scene.yaml:7: workpiece.support: 'roller' is a cylinder whose axis is not vertical (on "
        "its "
        "side): it has no top face (a top face is a horizontal face at the top of the body"}},
      {head + "  support: clamp\n" + obstacles,
       {"workpiece.support: 'clamp' is attached to the workpiece: a support stands in the world"}},
      {head + "  support_inset: 5\n" + obstacles,
       {"workpiece.support_inset: applies to workpiece.support, which is not given"}},
      {head + "  support: table\n  bounds: {z: [-100, 500]}\n" + obstacles,
       {"workpiece.support: workpiece.bounds.z from -0.1", "below the floor under 'table'"}},
      {"units: {length: mm, angle: deg}\nrobot: {model: " + model +
           ", bounds: {z: [300, 900]}}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n",
       {"robot.bounds.z: a pedestal of adjustable height is the footprint grown from the floor "
        "to the base: expected robot.footprint a box or a cylinder with a vertical axis, found "
        "none"}},
      {"units: {length: mm, angle: deg}\nrobot: {model: " + model +
           ", footprint: {box: [500, 500, 450]}, bounds: {z: [-100, 900]}}\n"
           "workpiece: {paths: [{file: parts/bead.csv}]}\n",
       {"robot.bounds.z: expected heights at or above the floor (z = 0), found a minimum of -0.1 "
        "m"}},
      {head + obstacles + "  - {name: fixture, box: [1, 1, 1], attach: part}\n",
       {"obstacles[4].attach: expected workpiece (posed in the part frame, moving with the part), "
        "robot (posed in the base frame, moving with the base) or world, found 'part'"}},
      {head + obstacles + "  - {name: table, box: [1, 1, 1]}\n",
       {"obstacles[4].name: expected a name of its own, found 'table', which an earlier obstacle "
        "has"}},
      {head + obstacles + "  - {name: paths, box: [1, 1, 1]}\n",
       {"obstacles[4].name: 'paths' names the path points in allowed contacts and reports"}},
      {head + obstacles + "allowed_contacts: [[clamp, bench]]\n",
       {"scene.yaml:12: allowed_contacts[0][1]: expected a body of the scene (workpiece, "
        "footprint, paths or an obstacle: table, clamp, cabinet, post), found 'bench'"}},
      {head + obstacles + "allowed_contacts: [[clamp, table, post]]\n",
       {"allowed_contacts[0]: expected a pair [A, B] of body names, found a list of 3"}},
      {head + obstacles + "allowed_contacts: [[table, table]]\n",
       {"allowed_contacts[0]: expected two different bodies, found 'table' twice"}},
      {head + obstacles + "placement: {vary: [workpiece, robot]}\n",
       {"placement.vary[1]: expected workpiece or base, found 'robot'"}},
      {head + obstacles + "placement: {vary: [base, base]}\n",
       {"placement.vary[1]: expected each of workpiece and base at most once, found 'base' twice"}},
      {head + obstacles + "placement: {vary: []}\n",
       {"placement.vary: expected [workpiece], [base] or [workpiece, base], found []"}},
  };
  for (const Case& c : cases) {
    const std::string message = Load(c.text);
    for (const std::string& part : c.message) {
      EXPECT_NE(message.find(part), std::string::npos)
          << "missing '" << part << "' in: " << message;
    }
  }
}

// Per-file units and scale (CAD exports in millimetres in a scene in metres), and a box part.
TEST_F(SceneTest, PerFileUnitsAndScaleAndABoxWorkpiece) {
  const std::string model = std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml";
  const std::string head = "units: {length: m, angle: deg}\nrobot: {model: " + model + "}\n";
  // parts/bead.csv and parts/part.obj are in millimetres (100 = 0.1 m).
  Write("scene.yaml", head +
                          "workpiece:\n"
                          "  mesh: {file: parts/part.obj, units: mm}\n"
                          "  paths: [{file: parts/bead.csv, units: mm}, "
                          "{file: parts/bead.csv, scale: 0.0254}]\n"
                          "obstacles: [{name: jig, mesh: {file: parts/part.obj, scale: 0.01}}]\n");
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  ASSERT_EQ(s.paths.size(), 2u);
  EXPECT_NEAR(s.paths[0].points_P[1].x(), 0.1, kTol);
  EXPECT_NEAR(s.paths[1].points_P[1].x(), 2.54, kTol);
  EXPECT_NEAR(s.workpiece_mesh.mesh.vertices[1].x(), 0.1, kTol);
  EXPECT_NEAR(s.obstacles[0].shape.mesh.vertices[1].x(), 1.0, kTol);
  Write("scene.yaml", head +
                          "workpiece: {box: [0.4, 0.2, 0.1], paths: [{file: parts/bead.csv, "
                          "units: mm, tool_axis: normal}]}\n");
  const placement::Scene box = LoadScene((dir_ / "scene.yaml").string());
  EXPECT_EQ(box.workpiece_mesh.kind, placement::Shape::Kind::kBox);
  EXPECT_NEAR(box.workpiece_mesh.box_size.y(), 0.2, kTol);

  struct Case {
    std::string text;
    std::string message;
  };
  const Case cases[] = {
      {head + "workpiece: {paths: [{file: parts/bead.csv, units: ft}]}\n",
       "workpiece.paths[0].units: expected one of m, cm, mm, in, found 'ft'"},
      {head + "workpiece: {paths: [{file: parts/bead.csv, units: mm, scale: 0.001}]}\n",
       "workpiece.paths[0].scale: expected units or scale, not both"},
      {head + "workpiece: {paths: [{file: parts/bead.csv, scale: 0}]}\n",
       "workpiece.paths[0].scale: expected metres per file unit, > 0 and <= 1000, found '0'"},
      {head + "workpiece: {mesh: {units: mm}, paths: [{file: parts/bead.csv}]}\n",
       "workpiece.mesh.file: missing required key"},
      {head + "workpiece: {mesh: {file: parts/none.obj}, paths: [{file: parts/bead.csv}]}\n",
       "workpiece.mesh.file: cannot open mesh file"},
      {head +
           "workpiece: {box: [1, 1, 1], mesh: parts/part.obj, paths: [{file: parts/bead.csv}]}\n",
       "workpiece: expected exactly one of box, cylinder, mesh, found 2"},
  };
  for (const Case& c : cases) {
    const std::string message = Load(c.text);
    EXPECT_NE(message.find(c.message), std::string::npos)
        << "missing '" << c.message << "' in: " << message;
  }
}

TEST_F(SceneTest, ErrorsCarryTheLine) {
  const std::string message = Load(SceneText("", "colour: red\n"));
  // "colour" is the scene's last line.
  const std::string text = SceneText();
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  EXPECT_NE(message.find("scene.yaml:" + std::to_string(lines) + ":"), std::string::npos)
      << message;
}

// The scene text with its one path entry replaced by `entry` (a flow mapping's inner keys).
std::string WithPathEntry(std::string text, const std::string& entry) {
  const std::string from = "    - {file: parts/bead.csv}\n";
  text.replace(text.find(from), from.size(), "    - {file: parts/bead.csv" + entry + "}\n");
  return text;
}

TEST_F(SceneTest, ProcessDefaultsAndPerPathOverridesInSiUnits) {
  Write("scene.yaml", WithPathEntry(SceneText("",
                                              "process: {tool_axis: [0, 0, -2], tilt: 15, "
                                              "spin: [-30, 30], min_index: 0.4, "
                                              "max_joint_step: 10, travel_angle: 5}\n"),
                                    ", tool_axis: normal, tilt: 5, spin: free"));
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  EXPECT_EQ(s.process.tool_axis.kind, placement::ToolAxis::Kind::kDirection);
  EXPECT_LT((s.process.tool_axis.direction_P - Eigen::Vector3d(0, 0, -1)).norm(), kTol);
  EXPECT_NEAR(s.process.tilt, 15 * kDeg, kTol);
  ASSERT_TRUE(s.process.spin.has_value());
  EXPECT_NEAR(s.process.spin->first, -30 * kDeg, kTol);
  EXPECT_NEAR(s.process.spin->second, 30 * kDeg, kTol);
  EXPECT_EQ(s.process.min_index, 0.4);
  EXPECT_NEAR(s.process.max_joint_step, 10 * kDeg, kTol);
  EXPECT_NEAR(s.process.travel_angle, 5 * kDeg, kTol);
  ASSERT_EQ(s.path_process.size(), s.paths.size());
  const placement::ProcessSettings& p = s.path_process[0];
  EXPECT_EQ(p.tool_axis.kind, placement::ToolAxis::Kind::kNormal);
  EXPECT_NEAR(p.tilt, 5 * kDeg, kTol);
  EXPECT_FALSE(p.spin.has_value());
  EXPECT_EQ(p.min_index, 0.4);  // inherited
  EXPECT_NEAR(p.max_joint_step, 10 * kDeg, kTol);
}

TEST_F(SceneTest, NoProcessMeansNoOrientationAndTheDefaults) {
  Write("scene.yaml", SceneText());
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  ASSERT_EQ(s.path_process.size(), 1u);
  EXPECT_EQ(s.path_process[0].tool_axis.kind, placement::ToolAxis::Kind::kNone);
  EXPECT_EQ(s.path_process[0].tilt, 0.0);
  EXPECT_FALSE(s.path_process[0].spin.has_value());
  EXPECT_FALSE(s.path_process[0].min_index.has_value());
  EXPECT_NEAR(s.path_process[0].max_joint_step, 20 * kDeg, kTol);
}

TEST_F(SceneTest, CsvRowsWithAnAxisGiveUnitAxesPerPoint) {
  Write("parts/bead.csv", "0,0,0,0,0,-5\n100,0,0,1,0,-1\n");
  Write("scene.yaml", SceneText());
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  ASSERT_EQ(s.paths[0].axes_P.size(), 2u);
  EXPECT_LT((s.paths[0].axes_P[0] - Eigen::Vector3d(0, 0, -1)).norm(), kTol);
  EXPECT_LT((s.paths[0].axes_P[1] - Eigen::Vector3d(1, 0, -1).normalized()).norm(), kTol);
  EXPECT_LT((s.paths[0].points_P[1] - Eigen::Vector3d(0.1, 0, 0)).norm(),
            kTol);  // mm, axes unit-free
}

TEST_F(SceneTest, BadProcessValuesNameTheKeyAndLine) {
  struct Case {
    std::string process, entry;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"process: {tool_axis: [0, 0, 0]}\n", "", {"scene.yaml:17", "process.tool_axis", "non-zero"}},
      {"process: {tool_axis: up}\n", "", {"process.tool_axis", "normal", "'up'"}},
      {"process: {tilt: -1}\n", "", {"process.tilt", ">= 0 and < 90", "-1"}},
      {"process: {tilt: 90}\n", "", {"process.tilt", "< 90"}},
      {"process: {spin: [30, -30]}\n", "", {"process.spin", "min <= max"}},
      {"process: {spin: fixed}\n", "", {"process.spin", "free or [min, max]", "'fixed'"}},
      {"process: {max_joint_step: 0}\n", "", {"process.max_joint_step", "> 0"}},
      {"process: {min_index: 1.5}\n", "", {"process.min_index", "[0, 1]"}},
      {"process: {travel_angle: 95}\n", "", {"process.travel_angle", "-90 and 90"}},
      {"process: {tool_axis: [0, 0, -1], speed: 3}\n", "", {"process.speed", "unknown key"}},
      {"", ", tilt: -5", {"scene.yaml:10", "workpiece.paths[0].tilt", ">= 0"}},
      {"", ", max_joint_step: -1", {"workpiece.paths[0].max_joint_step", "> 0"}},
      {"", ", colour: red", {"workpiece.paths[0].colour", "unknown key", "tool_axis"}},
  };
  for (const Case& c : cases) {
    const std::string error = Load(WithPathEntry(SceneText("", c.process), c.entry));
    for (const std::string& word : c.words) {
      EXPECT_NE(error.find(word), std::string::npos) << c.process << c.entry << ": " << error;
    }
  }
}

TEST_F(SceneTest, NormalNeedsTheWorkpieceMesh) {
  std::string text = SceneText("", "process: {tool_axis: normal}\n");
  text.erase(text.find("  mesh: parts/part.obj\n"), std::string("  mesh: parts/part.obj\n").size());
  const std::string error = Load(text);
  EXPECT_NE(error.find("process.tool_axis"), std::string::npos) << error;
  EXPECT_NE(error.find("workpiece.mesh"), std::string::npos) << error;
  std::string entry = WithPathEntry(SceneText(), ", tool_axis: normal");
  entry.erase(entry.find("  mesh: parts/part.obj\n"),
              std::string("  mesh: parts/part.obj\n").size());
  const std::string per_path = Load(entry);
  EXPECT_NE(per_path.find("workpiece.paths[0].tool_axis"), std::string::npos) << per_path;
}

TEST_F(SceneTest, UrdfRobotBringsItsLinkMeshesDhRobotNone) {
  Write("scene.yaml", SceneText());
  EXPECT_TRUE(LoadScene((dir_ / "scene.yaml").string()).link_meshes.empty());
  const std::string urdf = WORKCELL_SHARED_DIR "/data/robots/kuka_kr16_2/urdf/kr16_2.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << urdf << " is absent: the URDFs are read from ../shared";
  Write("urdf.yaml",
        "robot: {model: " + urdf + "}\nworkpiece: {paths: [{file: parts/bead.csv}]}\n");
  const placement::Scene scene = LoadScene((dir_ / "urdf.yaml").string());
  ASSERT_EQ(scene.link_meshes.size(), 6u);
  ASSERT_EQ(scene.robot.link_meshes.size(), 6u);
  const double kTol = 1e-12;
  for (std::size_t i = 0; i < 6; ++i) {
    SCOPED_TRACE("link " + std::to_string(i + 1));
    // The files read on their own and posed by X_LM (scale 1 in this URDF): the same vertices.
    std::vector<Eigen::Vector3d> expected;
    for (const robot::LinkMesh& mesh : scene.robot.link_meshes[i]) {
      for (const Eigen::Vector3d& v : LoadMesh(mesh.file, 1.0).vertices) {
        expected.push_back(mesh.X_LM * v.cwiseProduct(mesh.scale));
      }
    }
    ASSERT_FALSE(expected.empty());
    ASSERT_EQ(scene.link_meshes[i].vertices.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_LT((scene.link_meshes[i].vertices[k] - expected[k]).norm(), kTol);
    }
    EXPECT_FALSE(scene.link_meshes[i].triangles.empty());
  }
}

TEST_F(SceneTest, UnreadableLinkMeshNamesTheFileAndTheJoint) {
  // A two-link URDF whose moving link's collision mesh is no mesh.
  Write("junk.stl", "this is not a mesh\n");
  Write(
      "arm.urdf",
      "<robot name='arm'><link name='base'/>"
      "<link name='arm'><collision><geometry><mesh filename='junk.stl'/></geometry></collision>"
      "</link><joint name='j1' type='revolute'><parent link='base'/><child link='arm'/>"
      "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>\n");
  // LoadLinkMeshes is what the scene loader calls; here straight on the one-joint model.
  const robot::RobotModel model = LoadRobotModel((dir_ / "arm.urdf").string());
  ASSERT_EQ(model.link_meshes.size(), 1u);
  try {
    LoadLinkMeshes(model);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("arm.urdf"), std::string::npos) << message;
    EXPECT_NE(message.find("the link after joint 1"), std::string::npos) << message;
    EXPECT_NE(message.find("junk.stl"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace workcell::io

namespace workcell::io {
namespace {

// Every finite, non-zero vector is a direction, however large or small its components (its
// norm would overflow or underflow): a scene's tool_axis and a CSV row's axis alike. A zero
// vector is still refused, and an obstacle named '' is refused with its key.
TEST_F(SceneTest, PedestalBoundsMayStartAtTheFloor) {
  const std::string model = std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml";
  Write("scene.yaml", "units: {length: mm, angle: deg}\nrobot: {model: " + model +
                          ", footprint: {box: [500, 500, 450]}, bounds: {z: [0, 600]}}\n"
                          "workpiece: {paths: [{file: parts/bead.csv}]}\n");
  const placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  ASSERT_TRUE(s.robot_bounds.z.has_value());
  EXPECT_EQ(s.robot_bounds.z->first, 0.0);
  EXPECT_NEAR(s.robot_bounds.z->second, 0.6, kTol);
}

TEST_F(SceneTest, ExtremeButNonZeroAxesAreDirectionsAndEmptyNamesAreRefused) {
  Write("parts/bead.csv", "0,0,0,1e308,0,-1e308\n100,0,0,1e-200,0,0\n");
  Write("scene.yaml", SceneText("", "process: {tool_axis: [0, -1e308, 0]}\n"));
  placement::Scene s = LoadScene((dir_ / "scene.yaml").string());
  EXPECT_LT((s.process.tool_axis.direction_P - Eigen::Vector3d(0, -1, 0)).norm(), kTol);
  ASSERT_EQ(s.paths[0].axes_P.size(), 2u);
  EXPECT_LT((s.paths[0].axes_P[0] - Eigen::Vector3d(1, 0, -1).normalized()).norm(), kTol);
  EXPECT_LT((s.paths[0].axes_P[1] - Eigen::Vector3d(1, 0, 0)).norm(), kTol);
  Write("scene.yaml", SceneText("", "process: {tool_axis: [0, 1e-200, 0]}\n"));
  s = LoadScene((dir_ / "scene.yaml").string());
  EXPECT_LT((s.process.tool_axis.direction_P - Eigen::Vector3d(0, 1, 0)).norm(), kTol);

  EXPECT_NE(Load(SceneText("", "process: {tool_axis: [0, 0, 0]}\n")).find("non-zero direction"),
            std::string::npos);
  std::string text = SceneText();
  const std::string post = "{name: post,";
  ASSERT_NE(text.find(post), std::string::npos);
  text.replace(text.find(post), post.size(), "{name: '',");
  const std::string error = Load(text);
  EXPECT_NE(error.find("obstacles[1].name: expected a non-empty name, found ''"), std::string::npos)
      << error;
  // The same as fields, for a front end to place without reading the message.
  try {
    LoadScene((dir_ / "scene.yaml").string());
    FAIL() << "an obstacle named '' was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "scene.yaml").string());
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.key(), "obstacles[1].name");
    EXPECT_EQ(e.detail(), "expected a non-empty name, found ''");
  }
}

}  // namespace
}  // namespace workcell::io
