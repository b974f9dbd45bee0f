#include "urdf_file.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_models.h"
#include "workcell/common/input_error.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/hpa_outputs.h"
#include "workcell/io/model_file.h"
#include "workcell/robot/kinematics.h"
#include "workcell/robot/performance_index.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

const std::string kRobots = WORKCELL_SHARED_DIR "/data/robots";
const std::string kKukaUrdf = kRobots + "/kuka_kr16_2/urdf/kr16_2.urdf";
const std::string kAbbUrdf = kRobots + "/abb_irb2400/urdf/irb2400.urdf";
const std::string kMh12Urdf = kRobots + "/motoman_mh12/urdf/mh12.urdf";

#define SKIP_WITHOUT_SHARED_ROBOTS()                                  \
  if (!std::filesystem::exists(WORKCELL_SHARED_DIR "/data/robots")) { \
    GTEST_SKIP() << WORKCELL_SHARED_DIR                               \
        "/data/robots is absent: the real URDFs are read "            \
        "from there, never copied into the repository";               \
  }

::testing::AssertionResult Contains(const std::string& message, const std::string& part) {
  if (message.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in the message: " << message;
}

// ---------------------------------------------------------------------------------------------
// An independent forward kinematics: the URDF's joint origins and axes typed in as numbers, and
// 4x4 homogeneous matrices multiplied here (no workcell code).

struct TypedJoint {
  Eigen::Vector3d xyz;
  Eigen::Vector3d rpy;
  Eigen::Vector3d axis;  // zero for a fixed joint
};

Eigen::Matrix4d OriginMatrix(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy.x()), sr = std::sin(rpy.x());
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Eigen::Matrix4d T;
  // Rz(yaw) Ry(pitch) Rx(roll), written out.
  T << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, xyz.x(),  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, xyz.y(),   //
      -sp, cp * sr, cp * cr, xyz.z(),                                     //
      0, 0, 0, 1;
  return T;
}

// Rotation by q about the unit axis u (Rodrigues), as a 4x4 matrix.
Eigen::Matrix4d AxisMatrix(const Eigen::Vector3d& axis, double q) {
  const Eigen::Vector3d u = axis.normalized();
  Eigen::Matrix3d K;
  K << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) = Eigen::Matrix3d::Identity() + std::sin(q) * K + (1 - std::cos(q)) * K * K;
  return T;
}

// Pose of the chain's last frame for joint values q (one per moving joint, in order).
Eigen::Matrix4d TypedPose(const std::vector<TypedJoint>& chain, const std::vector<double>& q) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  std::size_t k = 0;
  for (const TypedJoint& joint : chain) {
    T = T * OriginMatrix(joint.xyz, joint.rpy);
    if (joint.axis.norm() > 0) T = T * AxisMatrix(joint.axis, q.at(k++));
  }
  EXPECT_EQ(k, q.size());
  return T;
}

// kr16_2.urdf, base_link to tool0.
const std::vector<TypedJoint> kKukaChain = {
    {{0, 0, 0.675}, {0, 0, 0}, {0, 0, -1}},             // joint_a1
    {{0.26, 0, 0}, {0, 0, 0}, {0, 1, 0}},               // joint_a2
    {{0.68, 0, 0}, {0, 0, 0}, {0, 1, 0}},               // joint_a3
    {{0.67, 0, -0.035}, {0, 0, 0}, {-1, 0, 0}},         // joint_a4
    {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}},                  // joint_a5
    {{0, 0, 0}, {0, 0, 0}, {-1, 0, 0}},                 // joint_a6
    {{0.158, 0, 0}, {0, 1.57079632679, 0}, {0, 0, 0}},  // joint_a6-tool0 (fixed)
};

// irb2400.urdf, base_link to tool0.
const std::vector<TypedJoint> kAbbChain = {
    {{0, 0, 0}, {0, 0, 0}, {0, 0, 1}},              // joint_1
    {{0.1, 0, 0.615}, {0, 0, 0}, {0, 1, 0}},        // joint_2
    {{0, 0, 0.705}, {0, 0, 0}, {0, 1, 0}},          // joint_3
    {{0.258, 0, 0.135}, {0, 0, 0}, {1, 0, 0}},      // joint_4
    {{0.497, 0, 0}, {0, 0, 0}, {0, 1, 0}},          // joint_5
    {{0.085, 0, 0}, {0, 0, 0}, {1, 0, 0}},          // joint_6
    {{0, 0, 0}, {0, 1.57079632679, 0}, {0, 0, 0}},  // joint_6-tool0 (fixed)
};

Eigen::Matrix4d ModelPose(const robot::RobotModel& model, const std::vector<double>& q) {
  robot::JointVector v(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) v[i] = q.at(i);
  robot::KinematicsData data;
  robot::ForwardKinematics(model, v, &data);
  return data.X_BT.matrix();
}

double IndexAt(const robot::RobotModel& model, const std::vector<double>& q) {
  robot::JointVector v(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) v[i] = q.at(i);
  robot::KinematicsData data;
  robot::ForwardKinematics(model, v, &data);
  robot::Jacobian J;
  robot::GeometricJacobian(model, data, &J);
  return robot::EvaluateIndex(robot::PerformanceIndex::kYoshikawa, J);
}

std::vector<double> RandomJoints(const robot::RobotModel& model, std::mt19937_64* rng) {
  std::vector<double> q;
  for (const robot::RevoluteJoint& joint : model.joints) {
    q.push_back(std::uniform_real_distribution<double>(joint.q_min, joint.q_max)(*rng));
  }
  return q;
}

// A binary STL is 84 bytes of header and count, then 50 bytes per triangle.
bool IsBinaryStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[84];
  if (!in.read(header, sizeof header)) return false;
  std::uint32_t triangles = 0;
  for (int b = 3; b >= 0; --b)
    triangles = (triangles << 8) | static_cast<unsigned char>(header[80 + b]);
  return triangles > 0 && fs::file_size(path) == 84 + 50ull * triangles;
}

// For RecordProperty: 3 significant digits, exponent form.
std::string Sci(double value) {
  std::ostringstream out;
  out.precision(3);
  out << std::scientific << value;
  return out.str();
}

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// ---------------------------------------------------------------------------------------------
// The real ROS-Industrial files.

TEST(UrdfLoaderTest, KukaKr16Loads) {
  SKIP_WITHOUT_SHARED_ROBOTS();
  const robot::RobotModel dut = LoadRobotModel(kKukaUrdf);
  EXPECT_EQ(dut.name, "kuka_kr16_2");
  EXPECT_EQ(dut.source, kKukaUrdf);
  ASSERT_EQ(dut.num_joints(), 6);
  const char* names[] = {"joint_a1", "joint_a2", "joint_a3", "joint_a4", "joint_a5", "joint_a6"};
  // The file's limits (radians), as written.
  const double limits[6][2] = {{-3.22885911619, 3.22885911619}, {-2.70526034059, 0.610865238198},
                               {-2.26892802759, 2.68780704807}, {-6.10865238198, 6.10865238198},
                               {-2.26892802759, 2.26892802759}, {-6.10865238198, 6.10865238198}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(dut.joints[i].name, names[i]);
    EXPECT_DOUBLE_EQ(dut.joints[i].q_min, limits[i][0]) << names[i];
    EXPECT_DOUBLE_EQ(dut.joints[i].q_max, limits[i][1]) << names[i];
    EXPECT_DOUBLE_EQ(dut.joints[i].offset, 0.0);
    EXPECT_NEAR(dut.joints[i].axis_J.norm(), 1.0, 1e-15);
  }
  EXPECT_TRUE(dut.joints[0].axis_J.isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(dut.joints[3].axis_J.isApprox(Eigen::Vector3d(-1, 0, 0)));
  // The fixed joint to tool0 is the flange; no tool beyond it.
  EXPECT_TRUE(dut.X_NF.translation().isApprox(Eigen::Vector3d(0.158, 0, 0)));
  EXPECT_TRUE(dut.X_FT.matrix().isIdentity(0));
  EXPECT_TRUE(dut.links.empty());

  // Collision meshes: package://kuka_kr16_support/... resolved through the package.xml above the
  // URDF (its folder is named kuka_kr16_2, the package kuka_kr16_support).
  ASSERT_EQ(dut.base_meshes.size(), 1u);
  const fs::path collision = fs::path(kRobots) / "kuka_kr16_2/meshes/kr16_2/collision";
  EXPECT_EQ(fs::path(dut.base_meshes[0].file), (collision / "base_link.stl").lexically_normal());
  EXPECT_TRUE(fs::path(dut.base_meshes[0].file).is_absolute());
  EXPECT_TRUE(dut.base_meshes[0].X_LM.matrix().isIdentity(1e-15));
  EXPECT_TRUE(dut.base_meshes[0].scale.isApprox(Eigen::Vector3d::Ones()));
  EXPECT_TRUE(IsBinaryStl(dut.base_meshes[0].file));
  ASSERT_EQ(dut.link_meshes.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(dut.link_meshes[i].size(), 1u) << i;
    EXPECT_TRUE(EndsWith(dut.link_meshes[i][0].file, "/kuka_kr16_2/meshes/kr16_2/collision/link_" +
                                                         std::to_string(i + 1) + ".stl"))
        << dut.link_meshes[i][0].file;
    EXPECT_TRUE(IsBinaryStl(dut.link_meshes[i][0].file)) << dut.link_meshes[i][0].file;
  }
}

TEST(UrdfLoaderTest, AbbIrb2400Loads) {
  SKIP_WITHOUT_SHARED_ROBOTS();
  const robot::RobotModel dut = LoadRobotModel(kAbbUrdf);
  EXPECT_EQ(dut.name, "abb_irb2400");
  ASSERT_EQ(dut.num_joints(), 6);
  const double limits[6][2] = {{-3.1416, 3.1416}, {-1.7453, 1.9199}, {-1.0472, 1.1345},
                               {-3.49, 3.49},     {-2.0944, 2.0944}, {-6.9813, 6.9813}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(dut.joints[i].name, "joint_" + std::to_string(i + 1));
    EXPECT_DOUBLE_EQ(dut.joints[i].q_min, limits[i][0]);
    EXPECT_DOUBLE_EQ(dut.joints[i].q_max, limits[i][1]);
  }
  ASSERT_EQ(dut.base_meshes.size(), 1u);
  EXPECT_TRUE(
      EndsWith(dut.base_meshes[0].file, "/abb_irb2400/meshes/irb2400/collision/base_link.stl"));
  EXPECT_TRUE(IsBinaryStl(dut.base_meshes[0].file));
  ASSERT_EQ(dut.link_meshes.size(), 6u);
  ASSERT_EQ(dut.link_meshes[1].size(), 1u);
  EXPECT_TRUE(EndsWith(dut.link_meshes[1][0].file, "/collision/link_2_whole.stl"));
  for (const auto& meshes : dut.link_meshes) {
    ASSERT_EQ(meshes.size(), 1u);
    EXPECT_TRUE(IsBinaryStl(meshes[0].file)) << meshes[0].file;
  }
}

TEST(UrdfLoaderTest, ForwardKinematicsMatchesAnIndependentComputation) {
  SKIP_WITHOUT_SHARED_ROBOTS();
  std::mt19937_64 rng(2024);
  double worst = 0.0;
  for (const auto& [path, chain] :
       {std::pair{kKukaUrdf, kKukaChain}, std::pair{kAbbUrdf, kAbbChain}}) {
    const robot::RobotModel model = LoadRobotModel(path);
    std::vector<std::vector<double>> poses = {
        {0, 0, 0, 0, 0, 0}, {0.3, -0.5, 0.8, 1.1, -0.7, 2.0}, {-1.0, 0.2, -0.4, -2.5, 1.2, -3.0}};
    for (int trial = 0; trial < 20; ++trial) poses.push_back(RandomJoints(model, &rng));
    for (const std::vector<double>& q : poses) {
      const Eigen::Matrix4d expected = TypedPose(chain, q);
      const Eigen::Matrix4d actual = ModelPose(model, q);
      const double position = (expected.block<3, 1>(0, 3) - actual.block<3, 1>(0, 3)).norm();
      const double rotation = (expected.block<3, 3>(0, 0) - actual.block<3, 3>(0, 0)).norm();
      EXPECT_LT(position, 1e-9) << path;
      EXPECT_LT(rotation, 1e-9) << path;
      worst = std::max(worst, position);
    }
  }
  RecordProperty("worst_position_error_m", Sci(worst));
  // The home pose, by hand: KUKA tool0 at 0.26 + 0.68 + 0.67 + 0.158 m forward, 0.675 - 0.035 up.
  const Eigen::Vector3d p_home =
      ModelPose(LoadRobotModel(kKukaUrdf), {0, 0, 0, 0, 0, 0}).block<3, 1>(0, 3);
  EXPECT_LT((p_home - Eigen::Vector3d(1.768, 0, 0.64)).norm(), 1e-12);
}

// models/kuka_kr16_2.yaml's joint variables are KUKA's A1..A6 up to sign (see the file).
std::vector<double> KukaDhJoints(const std::vector<double>& q_urdf) {
  return {-q_urdf[0], q_urdf[1], q_urdf[2], -q_urdf[3], q_urdf[4], -q_urdf[5]};
}

TEST(UrdfLoaderTest, KukaDhTableGivesTheUrdfsToolPosesAndIndex) {
  SKIP_WITHOUT_SHARED_ROBOTS();
  const robot::RobotModel urdf = LoadRobotModel(kKukaUrdf);
  const robot::RobotModel dh = LoadRobotModel(test::SourcePath("models/kuka_kr16_2.yaml"));
  ASSERT_EQ(dh.num_joints(), 6);
  // Same ranges, joint by joint (the sign-flipped joints have symmetric ranges).
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(dh.joints[i].q_min, urdf.joints[i].q_min, 1e-9) << i;
    EXPECT_NEAR(dh.joints[i].q_max, urdf.joints[i].q_max, 1e-9) << i;
  }
  std::mt19937_64 rng(16);
  double worst_position = 0.0, worst_index = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<double> q = RandomJoints(urdf, &rng);
    const Eigen::Matrix4d X_urdf = ModelPose(urdf, q);
    const Eigen::Matrix4d X_dh = ModelPose(dh, KukaDhJoints(q));
    worst_position =
        std::max(worst_position, (X_urdf.block<3, 1>(0, 3) - X_dh.block<3, 1>(0, 3)).norm());
    // Frame 6 is tool0, orientation included.
    EXPECT_LT((X_urdf.block<3, 3>(0, 0) - X_dh.block<3, 3>(0, 0)).norm(), 1e-9);
    const double w_urdf = IndexAt(urdf, q), w_dh = IndexAt(dh, KukaDhJoints(q));
    worst_index = std::max(worst_index, std::abs(w_urdf - w_dh) / std::max(w_urdf, 1e-3));
  }
  EXPECT_LT(worst_position, 1e-6);
  EXPECT_LT(worst_index, 1e-6);
  RecordProperty("worst_position_error_m", Sci(worst_position));
  RecordProperty("worst_index_rel_error", Sci(worst_index));
}

TEST(UrdfLoaderTest, KukaHpaFromUrdfAndDhTableAgree) {
  SKIP_WITHOUT_SHARED_ROBOTS();
  hpa::HpaOptions options;
  options.samples = 500000;
  options.cell = 0.02;
  options.lists = 50;
  const hpa::HpaResult urdf = hpa::ComputeHpa(LoadRobotModel(kKukaUrdf), options);
  const hpa::HpaResult dh =
      hpa::ComputeHpa(LoadRobotModel(test::SourcePath("models/kuka_kr16_2.yaml")), options);
  EXPECT_NEAR(urdf.index_max, dh.index_max, 0.005 * dh.index_max);
  RecordProperty("index_max_urdf", Sci(urdf.index_max));
  RecordProperty("index_max_dh", Sci(dh.index_max));
  RecordProperty("index_max_rel_difference", Sci(std::abs(urdf.index_max / dh.index_max - 1)));

  // Joint 1 turns about -z_B, on B's z axis: the HPA's (r, z) are B's own, as for the DH table
  // (H = B for both), and only the sense of joint 1 differs.
  EXPECT_TRUE(urdf.X_BH.matrix().isIdentity(0));
  EXPECT_TRUE(dh.X_BH.matrix().isIdentity(0));
  EXPECT_EQ(urdf.joint1_sense, -1);
  EXPECT_EQ(dh.joint1_sense, 1);
  const std::string json = HpaJson(urdf);
  EXPECT_FALSE(Contains(json, "\"X_BH\""));
  EXPECT_TRUE(Contains(json, "\"joint1_sense\": -1"));
  EXPECT_FALSE(Contains(HpaJson(dh), "X_BH"));
  EXPECT_FALSE(Contains(HpaJson(dh), "joint1_sense"));

  // The same region in the same (r, z) plane: heights and areas agree.
  ASSERT_FALSE(urdf.profiles[0].empty());
  ASSERT_FALSE(dh.profiles[0].empty());
  auto z_range = [](const hpa::HpaLoop& loop) {
    double lo = 1e9, hi = -1e9;
    for (const Eigen::Vector2d& p : loop.smoothed) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
    return std::pair{lo, hi};
  };
  const auto [urdf_lo, urdf_hi] = z_range(urdf.profiles[0].loops[0]);
  const auto [dh_lo, dh_hi] = z_range(dh.profiles[0].loops[0]);
  EXPECT_NEAR(urdf_lo, dh_lo, 2 * options.cell);
  EXPECT_NEAR(urdf_hi, dh_hi, 2 * options.cell);
  EXPECT_NEAR(urdf.profiles[0].area_m2, dh.profiles[0].area_m2, 0.02 * dh.profiles[0].area_m2);
  // The front half-plane (x_H >= 0) is the side the arm points to at q1 = 0 in both.
  ASSERT_FALSE(urdf.profiles[0].front.empty());
  ASSERT_FALSE(dh.profiles[0].front.empty());
  EXPECT_NEAR(urdf.profiles[0].front[0].area_m2, dh.profiles[0].front[0].area_m2,
              0.02 * dh.profiles[0].front[0].area_m2);
}

TEST(UrdfLoaderTest, Mh12UrdfAndPaperTableGiveTheSameIndex) {
  SKIP_WITHOUT_SHARED_ROBOTS();
  // The tip at the wrist centre (link_6_t), as the paper's table has no tool.
  ModelLoadOptions at_wrist;
  at_wrist.tip_link = "link_6_t";
  const robot::RobotModel urdf = LoadRobotModel(kMh12Urdf, at_wrist);
  const robot::RobotModel tool0 = LoadRobotModel(kMh12Urdf);
  const robot::RobotModel dh = LoadRobotModel(test::SourcePath("models/motoman_mh12.yaml"));
  ASSERT_EQ(urdf.num_joints(), 6);
  EXPECT_TRUE(urdf.X_NF.matrix().isIdentity(0));
  // theta_DH = q_URDF + [0, -90, 0, 0, 0, 0] deg; the URDF base is 0.450 m below the DH base.
  const std::vector<double> shift = {0, -90 * kDeg, 0, 0, 0, 0};
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> q = RandomJoints(urdf, &rng), q_dh(6);
    for (int i = 0; i < 6; ++i) q_dh[i] = q[i] + shift[i];
    const double w_urdf = IndexAt(urdf, q), w_dh = IndexAt(dh, q_dh);
    EXPECT_NEAR(w_urdf, w_dh, 1e-6 * std::max(w_dh, 1e-3)) << trial;
    // The tool offset does not change the index (a unimodular factor), the position does.
    EXPECT_NEAR(IndexAt(tool0, q), w_dh, 1e-6 * std::max(w_dh, 1e-3));
    const Eigen::Vector3d p_urdf = ModelPose(urdf, q).block<3, 1>(0, 3);
    const Eigen::Vector3d p_dh = ModelPose(dh, q_dh).block<3, 1>(0, 3);
    EXPECT_LT((p_urdf - (p_dh + Eigen::Vector3d(0, 0, 0.450))).norm(), 1e-9) << trial;
    EXPECT_NEAR((ModelPose(tool0, q).block<3, 1>(0, 3) - p_urdf).norm(), 0.100, 1e-12);
  }
  // Joint 1 about +z through B's origin: H = B, so hpa.json has no X_BH.
  hpa::HpaOptions options;
  options.samples = 20000;
  options.cell = 0.05;
  const hpa::HpaResult result = hpa::ComputeHpa(urdf, options);
  EXPECT_TRUE(result.X_BH.matrix().isIdentity(0));
  EXPECT_FALSE(Contains(HpaJson(result), "X_BH"));
}

// ---------------------------------------------------------------------------------------------
// URDFs written by the tests.

class UrdfFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() /
           ("urdf_loader_test_" + test + "_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }

  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  // Writes `contents` to `relative` under the temporary directory and returns its path.
  std::string Write(const std::string& relative, const std::string& contents) const {
    const fs::path path = dir_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << contents;
    out.close();
    EXPECT_TRUE(out) << "cannot write " << path;
    return path.string();
  }

  // The InputError message of loading `path`, which must fail.
  static std::string LoadError(const std::string& path, const ModelLoadOptions& options = {}) {
    try {
      LoadRobotModel(path, options);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "LoadRobotModel(" << path << ") did not throw InputError";
    return "";
  }

  fs::path dir_;
};

std::string Robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"test_arm\">\n" + body + "</robot>\n";
}

std::string Link(const std::string& name, const std::string& inside = "") {
  return "  <link name=\"" + name + "\">" + inside + "</link>\n";
}

std::string Joint(
    const std::string& name, const std::string& type, const std::string& parent,
    const std::string& child, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
    const std::string& axis = "0 0 1",
    const std::string& limit = "<limit lower=\"-1\" upper=\"2\" effort=\"1\" velocity=\"1\"/>") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n    <origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
         "\"/>\n    <axis xyz=\"" + axis + "\"/>\n    " + limit + "\n  </joint>\n";
}

std::string CollisionMesh(const std::string& filename, const std::string& xyz = "0 0 0",
                          const std::string& rpy = "0 0 0", const std::string& scale = "") {
  return "<collision><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><geometry><mesh filename=\"" +
         filename + "\"" + (scale.empty() ? "" : " scale=\"" + scale + "\"") +
         "/></geometry></collision>";
}

// A two-joint arm base -> j1 -> l1 -> j2 -> l2.
std::string TwoJointArm(
    const std::string& j2_type = "revolute",
    const std::string& j2_limit = "<limit lower=\"-1\" upper=\"2\" effort=\"1\" velocity=\"1\"/>") {
  return Robot(Link("base") + Link("l1") + Link("l2") +
               Joint("j1", "revolute", "base", "l1", "0 0 0.5") +
               Joint("j2", j2_type, "l1", "l2", "0.3 0 0", "0 0 0", "0 1 0", j2_limit));
}

TEST_F(UrdfFileTest, FixedJointsFoldAndMeshesFollowTheirBodies) {
  // base -fixed-> pedestal -j1-> l1 -fixed-> l1b -j2-> l2 -fixed-> flange, with meshes on the
  // base, the pedestal, l1b (rigid with l1) and l2, as plain, relative and file:// names.
  Write("meshes/base.stl", "solid base\nendsolid base\n");
  Write("meshes/pedestal.stl", "x");
  const std::string l1b_mesh = Write("elsewhere/l1b.stl", "x");
  Write("meshes/l2.stl", "x");
  const std::string path = Write(
      "robot/arm.urdf",
      Robot(Link("base", CollisionMesh("../meshes/base.stl")) +
            Link("pedestal",
                 CollisionMesh("../meshes/pedestal.stl", "0 0 0.1", "0 0 0", "0.001 0.001 0.001")) +
            Link("l1") + Link("l1b", CollisionMesh("file://" + l1b_mesh, "0.05 0 0")) +
            Link("l2", CollisionMesh("../meshes/l2.stl")) + Link("flange") +
            Joint("base_to_pedestal", "fixed", "base", "pedestal", "0 0 0.2", "0 0 0.5") +
            Joint("j1", "revolute", "pedestal", "l1", "0 0 0.3", "0 0 0", "0 0 1") +
            Joint("l1_to_l1b", "fixed", "l1", "l1b", "0.4 0 0", "0.3 0 0") +
            Joint("j2", "revolute", "l1b", "l2", "0.1 0 0", "0 0 0", "0 1 0") +
            Joint("l2_to_flange", "fixed", "l2", "flange", "0.2 0 0", "0 1.5707963267948966 0")));
  const robot::RobotModel dut = LoadRobotModel(path);
  ASSERT_EQ(dut.num_joints(), 2);
  EXPECT_EQ(dut.joints[0].name, "j1");
  EXPECT_EQ(dut.joints[1].name, "j2");
  const Eigen::Matrix4d X_B1 =
      OriginMatrix({0, 0, 0.2}, {0, 0, 0.5}) * OriginMatrix({0, 0, 0.3}, {0, 0, 0});
  const Eigen::Matrix4d X_12 =
      OriginMatrix({0.4, 0, 0}, {0.3, 0, 0}) * OriginMatrix({0.1, 0, 0}, {0, 0, 0});
  EXPECT_TRUE(dut.joints[0].X_PJ.matrix().isApprox(X_B1, 1e-12));
  EXPECT_TRUE(dut.joints[1].X_PJ.matrix().isApprox(X_12, 1e-12));
  EXPECT_TRUE(dut.X_NF.matrix().isApprox(OriginMatrix({0.2, 0, 0}, {0, kPi / 2, 0}), 1e-12));
  EXPECT_DOUBLE_EQ(dut.joints[1].q_min, -1.0);
  EXPECT_DOUBLE_EQ(dut.joints[1].q_max, 2.0);

  // Base body: base's mesh, and the pedestal's (fixed to it), posed in B, scale kept.
  ASSERT_EQ(dut.base_meshes.size(), 2u);
  EXPECT_EQ(dut.base_meshes[0].file, (dir_ / "meshes/base.stl").lexically_normal().string());
  EXPECT_EQ(dut.base_meshes[1].file, (dir_ / "meshes/pedestal.stl").lexically_normal().string());
  EXPECT_TRUE(dut.base_meshes[1].X_LM.matrix().isApprox(
      OriginMatrix({0, 0, 0.2}, {0, 0, 0.5}) * OriginMatrix({0, 0, 0.1}, {0, 0, 0}), 1e-12));
  EXPECT_TRUE(dut.base_meshes[1].scale.isApprox(Eigen::Vector3d::Constant(0.001)));
  // Joint 1's body: l1 (no mesh) and l1b, posed in joint 1's rotated frame (= l1's frame).
  ASSERT_EQ(dut.link_meshes.size(), 2u);
  ASSERT_EQ(dut.link_meshes[0].size(), 1u);
  EXPECT_EQ(dut.link_meshes[0][0].file, l1b_mesh);
  EXPECT_TRUE(dut.link_meshes[0][0].X_LM.matrix().isApprox(
      OriginMatrix({0.4, 0, 0}, {0.3, 0, 0}) * OriginMatrix({0.05, 0, 0}, {0, 0, 0}), 1e-12));
  ASSERT_EQ(dut.link_meshes[1].size(), 1u);
  EXPECT_TRUE(EndsWith(dut.link_meshes[1][0].file, "/meshes/l2.stl"));

  // And the kinematics: flange pose against the typed chain.
  const std::vector<TypedJoint> chain = {{{0, 0, 0.2}, {0, 0, 0.5}, {0, 0, 0}},
                                         {{0, 0, 0.3}, {0, 0, 0}, {0, 0, 1}},
                                         {{0.4, 0, 0}, {0.3, 0, 0}, {0, 0, 0}},
                                         {{0.1, 0, 0}, {0, 0, 0}, {0, 1, 0}},
                                         {{0.2, 0, 0}, {0, kPi / 2, 0}, {0, 0, 0}}};
  for (const std::vector<double>& q : {std::vector<double>{0.3, -0.7}, {-1.0, 1.9}}) {
    EXPECT_TRUE(ModelPose(dut, q).isApprox(TypedPose(chain, q), 1e-12));
  }
}

// "l3" and the like (appending, as GCC 12 warns falsely on "l" + std::to_string(3)).
std::string Numbered(const char* prefix, int i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

TEST_F(UrdfFileTest, AxesInAnyDirectionAreNormalised) {
  // A 6R arm whose axes are along y, x, an unnormalised (1 1 0) and a tilted direction.
  const char* axes[] = {"0 1 0", "1 0 0", "1 1 0", "0 0 -2", "0 0.6 0.8", "-1 0 0"};
  std::string body = Link("base");
  std::vector<TypedJoint> chain;
  for (int i = 0; i < 6; ++i) {
    body += Link(Numbered("l", i + 1));
    body += Joint(Numbered("j", i + 1), "revolute", i == 0 ? "base" : Numbered("l", i),
                  Numbered("l", i + 1), "0.1 0.02 0.3", "0.1 -0.2 0.3", axes[i],
                  "<limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>");
    Eigen::Vector3d axis;
    std::istringstream(axes[i]) >> axis.x() >> axis.y() >> axis.z();
    chain.push_back({{0.1, 0.02, 0.3}, {0.1, -0.2, 0.3}, axis});
  }
  const robot::RobotModel dut = LoadRobotModel(Write("axes.urdf", Robot(body)));
  ASSERT_EQ(dut.num_joints(), 6);
  EXPECT_TRUE(dut.joints[0].axis_J.isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(dut.joints[2].axis_J.isApprox(Eigen::Vector3d(1, 1, 0).normalized()));
  EXPECT_TRUE(dut.joints[3].axis_J.isApprox(Eigen::Vector3d(0, 0, -1)));
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<double> q = RandomJoints(dut, &rng);
    EXPECT_TRUE(ModelPose(dut, q).isApprox(TypedPose(chain, q), 1e-12)) << trial;
  }
  // The HPA frame follows joint 1's axis (B's y here), and the fast kernel works in it.
  hpa::HpaOptions options;
  options.samples = 5000;
  options.cell = 0.05;
  const hpa::HpaResult result = hpa::ComputeHpa(dut, options);
  const Eigen::Vector3d z_B1 =
      OriginMatrix({0.1, 0.02, 0.3}, {0.1, -0.2, 0.3}).block<3, 3>(0, 0) * Eigen::Vector3d::UnitY();
  EXPECT_TRUE((result.X_BH.linear() * Eigen::Vector3d::UnitZ()).isApprox(z_B1, 1e-12));
  EXPECT_TRUE(Contains(HpaJson(result), "\"X_BH\""));
}

TEST_F(UrdfFileTest, ContinuousJointsTurnFully) {
  const robot::RobotModel dut =
      LoadRobotModel(Write("continuous.urdf", TwoJointArm("continuous", "")));
  ASSERT_EQ(dut.num_joints(), 2);
  EXPECT_DOUBLE_EQ(dut.joints[1].q_min, -kPi);
  EXPECT_DOUBLE_EQ(dut.joints[1].q_max, kPi);
  EXPECT_DOUBLE_EQ(dut.joints[0].q_max, 2.0);  // the revolute one keeps its limits
}

TEST_F(UrdfFileTest, TheChainCanBeCutWithBaseAndTip) {
  // base -j1-> l1 -j2-> l2: from l1 to l2 only j2 is left; B is l1's frame.
  const std::string path = Write("arm.urdf", TwoJointArm());
  ModelLoadOptions options;
  options.base_link = "l1";
  const robot::RobotModel dut = LoadRobotModel(path, options);
  ASSERT_EQ(dut.num_joints(), 1);
  EXPECT_EQ(dut.joints[0].name, "j2");
  EXPECT_TRUE(dut.joints[0].X_PJ.translation().isApprox(Eigen::Vector3d(0.3, 0, 0)));
  options = {};
  options.tip_link = "l1";
  EXPECT_EQ(LoadRobotModel(path, options).num_joints(), 1);
  // The default tip is the deepest leaf.
  EXPECT_EQ(LoadRobotModel(path).num_joints(), 2);
}

TEST_F(UrdfFileTest, PackageUrisResolveThroughPackagePathsAndRosPackagePath) {
  Write("packages/nested/my_pkg/package.xml",
        "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name> my_description </name>\n"
        "</package>\n");
  Write("packages/nested/my_pkg/meshes/base.stl", "x");
  const std::string urdf =
      Write("robots/arm.urdf",
            Robot(Link("base", CollisionMesh("package://my_description/meshes/base.stl")) +
                  Link("l1") + Joint("j1", "revolute", "base", "l1")));
  // Not among the URDF's ancestors, no path given: the package is unknown.
  ::unsetenv("ROS_PACKAGE_PATH");
  const std::string message = LoadError(urdf);
  EXPECT_TRUE(Contains(message, urdf));
  EXPECT_TRUE(Contains(message, "link 'base'"));
  EXPECT_TRUE(Contains(message, "package://my_description/meshes/base.stl"));
  EXPECT_TRUE(Contains(message, "package 'my_description' not found"));
  // A package path two levels above the package finds it by its package.xml's name.
  const std::string expected =
      (dir_ / "packages/nested/my_pkg/meshes/base.stl").lexically_normal().string();
  ModelLoadOptions options;
  options.package_paths = {(dir_ / "nowhere").string() + ":" + (dir_ / "packages").string()};
  EXPECT_EQ(LoadRobotModel(urdf, options).base_meshes.at(0).file, expected);
  // So does ROS_PACKAGE_PATH.
  ::setenv("ROS_PACKAGE_PATH", (dir_ / "packages").string().c_str(), 1);
  EXPECT_EQ(LoadRobotModel(urdf).base_meshes.at(0).file, expected);
  ::unsetenv("ROS_PACKAGE_PATH");
}

// ---------------------------------------------------------------------------------------------
// Bad URDFs: exit-2 errors naming the file and the joint or link.

TEST_F(UrdfFileTest, NotXml) {
  const std::string path = Write("junk.urdf", "this is <not xml at all");
  const std::string message = LoadError(path);
  EXPECT_TRUE(Contains(message, path));
  EXPECT_TRUE(Contains(message, "not an XML file"));
  const std::string other =
      Write("other.urdf", "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n");
  EXPECT_TRUE(
      Contains(LoadError(other), "not a URDF: expected a <robot> root element, found <sdf>"));
  EXPECT_TRUE(Contains(LoadError((dir_ / "absent.urdf").string()), "no such file"));
}

TEST_F(UrdfFileTest, UrdfdomErrorsAreReportedNotPrinted) {
  // A joint whose child link does not exist: urdfdom fails and would log to stderr.
  const std::string path =
      Write("broken.urdf", Robot(Link("base") + Joint("j1", "revolute", "base", "ghost")));
  ::testing::internal::CaptureStderr();
  const std::string message = LoadError(path);
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(Contains(message, path));
  EXPECT_TRUE(Contains(message, "not a valid URDF"));
  EXPECT_TRUE(Contains(message, "ghost"));
  EXPECT_EQ(printed, "");
}

TEST_F(UrdfFileTest, NoRevoluteJoint) {
  const std::string path = Write(
      "fixed.urdf", Robot(Link("base") + Link("plate") + Joint("weld", "fixed", "base", "plate")));
  const std::string message = LoadError(path);
  EXPECT_TRUE(Contains(message, path));
  EXPECT_TRUE(Contains(message, "no revolute chain"));
}

TEST_F(UrdfFileTest, PrismaticOrFloatingJointInTheChain) {
  for (const char* type : {"prismatic", "floating", "planar"}) {
    const std::string path = Write(std::string(type) + ".urdf", TwoJointArm(type));
    const std::string message = LoadError(path);
    EXPECT_TRUE(Contains(message, path));
    EXPECT_TRUE(Contains(message, "joint 'j2'"));
    EXPECT_TRUE(Contains(message, std::string("is ") + type));
  }
}

TEST_F(UrdfFileTest, RevoluteJointWithoutLimits) {
  const std::string none = Write("none.urdf", TwoJointArm("revolute", ""));
  std::string message = LoadError(none);
  EXPECT_TRUE(Contains(message, none));
  EXPECT_TRUE(Contains(message, "joint 'j2'"));
  EXPECT_TRUE(Contains(message, "found no <limit>"));
  const std::string no_range =
      Write("no_range.urdf", TwoJointArm("revolute", "<limit effort=\"1\" velocity=\"1\"/>"));
  message = LoadError(no_range);
  EXPECT_TRUE(Contains(message, "joint 'j2'"));
  EXPECT_TRUE(Contains(message, "without lower or upper"));
  const std::string inverted = Write(
      "inverted.urdf",
      TwoJointArm("revolute", "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>"));
  message = LoadError(inverted);
  EXPECT_TRUE(Contains(message, "joint 'j2'"));
  EXPECT_TRUE(Contains(message, "lower <= upper"));
}

TEST_F(UrdfFileTest, MissingMesh) {
  const std::string path =
      Write("mesh.urdf", Robot(Link("base") + Link("l1", CollisionMesh("meshes/missing.stl")) +
                               Joint("j1", "revolute", "base", "l1")));
  const std::string message = LoadError(path);
  EXPECT_TRUE(Contains(message, path));
  EXPECT_TRUE(Contains(message, "link 'l1'"));
  EXPECT_TRUE(Contains(message, "'meshes/missing.stl'"));
  EXPECT_TRUE(Contains(message, "does not exist"));
}

TEST_F(UrdfFileTest, UnknownBaseOrTip) {
  const std::string path = Write("arm.urdf", TwoJointArm());
  ModelLoadOptions options;
  options.tip_link = "hand";
  std::string message = LoadError(path, options);
  EXPECT_TRUE(Contains(message, path));
  EXPECT_TRUE(Contains(message, "tip link 'hand' not found"));
  EXPECT_TRUE(Contains(message, "'base', 'l1', 'l2'"));
  options = {};
  options.base_link = "floor";
  EXPECT_TRUE(Contains(LoadError(path, options), "base link 'floor' not found"));
  // A tip that is not below the base.
  options.base_link = "l2";
  options.tip_link = "l1";
  EXPECT_TRUE(Contains(LoadError(path, options), "tip link 'l1' is not below base link 'l2'"));
}

TEST_F(UrdfFileTest, TiedLeavesNameTheCandidates) {
  const std::string path = Write(
      "two_arms.urdf",
      Robot(Link("base") + Link("left") + Link("right") +
            Joint("j_left", "revolute", "base", "left", "0 0.2 0") +
            Joint("j_right", "continuous", "base", "right", "0 -0.2 0", "0 0 0", "0 0 1", "")));
  const std::string message = LoadError(path);
  EXPECT_TRUE(Contains(message, path));
  EXPECT_TRUE(Contains(message, "ambiguous"));
  EXPECT_TRUE(Contains(message, "'left', 'right'"));
  EXPECT_TRUE(Contains(message, "choose one as the tip link"));
  ModelLoadOptions options;
  options.tip_link = "right";
  EXPECT_EQ(LoadRobotModel(path, options).joints.at(0).name, "j_right");
}

TEST_F(UrdfFileTest, TheLinksMustFormATree) {
  // l1 is the child of j1 and of j3: urdfdom links it under base and under l2, so the walk down
  // from base for the default tip would never end.
  const std::string two_parents =
      Write("two_parents.urdf",
            Robot(Link("base") + Link("l1") + Link("l2") + Joint("j1", "revolute", "base", "l1") +
                  Joint("j2", "revolute", "l1", "l2") + Joint("j3", "revolute", "l2", "l1")));
  EXPECT_TRUE(Contains(LoadError(two_parents),
                       two_parents + ": link 'l1' is the child of two joints, 'j1' (line 6) and "
                                     "'j3' (line 20)"));
  // A loop that hangs apart from the root's tree, every link with one parent: a joint from a
  // link to itself, and two links each the other's parent.
  const std::string self =
      Write("self.urdf", Robot(Link("base") + Link("l1") + Joint("j1", "revolute", "base", "l1") +
                               Joint("weld", "fixed", "l1", "l1")));
  EXPECT_TRUE(Contains(LoadError(self), self + ": link 'l1' is the child of two joints"));
  const std::string loop = Write(
      "loop.urdf", Robot(Link("base") + Link("l1") + Link("a") + Link("b") +
                         Joint("j1", "revolute", "base", "l1") + Joint("ja", "revolute", "a", "b") +
                         Joint("jb", "revolute", "b", "a")));
  EXPECT_TRUE(Contains(LoadError(loop), loop + ": the joints form a loop through link 'a'"));
}

TEST_F(UrdfFileTest, DeeplyNestedXmlIsRejectedBeforeTinyXmlRecurses) {
  std::string deep = "<?xml version=\"1.0\"?>\n<robot name=\"r\">";
  for (int k = 0; k < 100000; ++k) deep += "<a>";
  for (int k = 0; k < 100000; ++k) deep += "</a>";
  const std::string path = Write("deep.urdf", deep + "</robot>\n");
  EXPECT_TRUE(
      Contains(LoadError(path), path + ": line 2: XML elements nested more than 1000 deep"));
  // Comments, CDATA, quoted '>' and empty elements do not count as nesting.
  std::string flat = "<!-- <a><a><a> -->";
  for (int k = 0; k < 2000; ++k) flat += "<gazebo reference=\"x>" + std::to_string(k) + "\"/>";
  const std::string shallow =
      Write("shallow.urdf", Robot(flat + "<![CDATA[<a><a>]]>" + Link("base") + Link("l1") +
                                  Joint("j1", "revolute", "base", "l1")));
  EXPECT_EQ(LoadRobotModel(shallow).num_joints(), 1);
}

TEST_F(UrdfFileTest, AVeryLongChainDoesNotRecurse) {
  // 100,000 fixed joints after one revolute joint: the default tip is found without recursion
  // (a recursive walk overflowed the stack here).
  constexpr int kLinks = 100000;
  std::string body = Link("l0");
  for (int k = 1; k <= kLinks; ++k) {
    body += Link("l" + std::to_string(k));
    body += Joint("j" + std::to_string(k), k == 1 ? "revolute" : "fixed",
                  "l" + std::to_string(k - 1), "l" + std::to_string(k), "0 0 0.001");
  }
  const auto model = LoadRobotModel(Write("long.urdf", Robot(body)));
  ASSERT_EQ(model.num_joints(), 1);
  EXPECT_NEAR(model.X_NF.translation().z(), 0.001 * (kLinks - 1), 1e-9);
}

TEST_F(UrdfFileTest, YamlModelsRejectBaseAndTip) {
  ModelLoadOptions options;
  options.tip_link = "tool0";
  const std::string yaml = test::SourcePath("models/puma560.yaml");
  const std::string message = LoadError(yaml, options);
  EXPECT_TRUE(Contains(message, yaml));
  EXPECT_TRUE(Contains(message, "tip link tool0"));
  EXPECT_TRUE(Contains(message, "URDF"));
  // Package paths do not concern a DH table: ignored.
  options = {};
  options.package_paths = {"/nowhere"};
  EXPECT_EQ(LoadRobotModel(yaml, options).num_joints(), 6);
  // The extension decides, in any case.
  const std::string upper = Write("ARM.URDF", TwoJointArm());
  EXPECT_EQ(LoadRobotModel(upper).num_joints(), 2);
}

// The shipped DH models' flange F (model file `flange`) is the ROS-Industrial URDF's tool0, in
// position and orientation, at random joint values; the joint maps and base offsets are those
// the model files state. The models' own reference point (the MH12's wrist centre) is set aside:
// the flange is X_BN X_NF.
struct FlangeCase {
  std::string model;
  std::string urdf;
  std::function<std::vector<double>(const std::vector<double>&)> dh_joints;  // from the URDF's
  Eigen::Vector3d p_UB;  // the DH base B in the URDF's base_link U
  double rotation_tol;   // the URDF's own rounding of tool0's rpy
};

TEST(UrdfLoaderTest, DhModelsFlangeIsTheUrdfsTool0) {
  SKIP_WITHOUT_SHARED_ROBOTS();
  // mh12.urdf's tool0 rpy is (3.1415926, -1.570796, 0): 3e-7 rad from the half and quarter turns.
  const std::vector<FlangeCase> cases = {
      {"models/motoman_mh12.yaml",
       kMh12Urdf,
       [](const std::vector<double>& q) {
         return std::vector<double>{q[0], q[1] - 90 * kDeg, q[2], q[3], q[4], q[5]};
       },
       {0, 0, 0.450},
       1e-6},
      {"models/kuka_kr16_2.yaml", kKukaUrdf, KukaDhJoints, {0, 0, 0}, 1e-9},
      {"models/abb_irb2400.yaml",
       kAbbUrdf,
       [](const std::vector<double>& q) { return q; },
       {0, 0, 0},
       1e-9},
  };
  const double kPositionTol = 1e-9;  // m: the URDFs and the models give the same lengths
  for (const FlangeCase& c : cases) {
    const robot::RobotModel urdf = LoadRobotModel(c.urdf);  // tip: tool0
    robot::RobotModel flange = LoadRobotModel(test::SourcePath(c.model));
    flange.X_FT = Eigen::Isometry3d::Identity();
    ASSERT_FALSE(flange.X_NF.matrix().isIdentity(0) && c.model != "models/kuka_kr16_2.yaml")
        << c.model << " has no flange";
    std::mt19937_64 rng(9787);
    double worst_position = 0.0, worst_rotation = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
      const std::vector<double> q = RandomJoints(urdf, &rng);
      const Eigen::Matrix4d X_UT0 = ModelPose(urdf, q);
      Eigen::Matrix4d X_UF = ModelPose(flange, c.dh_joints(q));
      X_UF.block<3, 1>(0, 3) += c.p_UB;
      worst_position =
          std::max(worst_position, (X_UT0.block<3, 1>(0, 3) - X_UF.block<3, 1>(0, 3)).norm());
      worst_rotation =
          std::max(worst_rotation, (X_UT0.block<3, 3>(0, 0) - X_UF.block<3, 3>(0, 0)).norm());
    }
    EXPECT_LT(worst_position, kPositionTol) << c.model;
    EXPECT_LT(worst_rotation, c.rotation_tol) << c.model;
    RecordProperty(fs::path(c.model).stem().string() + "_worst_rotation", Sci(worst_rotation));
  }
}

// The MH12 model keeps the paper's reference point: its tool leads from the flange back to the
// wrist centre, exactly (the flange and the tool are quarter turns and whole millimetres), with
// the flange's axes: the TCP's z points out of the flange face.
TEST(UrdfLoaderTest, Mh12ModelsToolUndoesItsFlangeExactly) {
  const robot::RobotModel dh = LoadRobotModel(test::SourcePath("models/motoman_mh12.yaml"));
  EXPECT_NEAR(dh.X_NF.translation().norm(), 0.100, 1e-15);
  EXPECT_TRUE((dh.X_NF * dh.X_FT).translation() == Eigen::Vector3d::Zero());
  EXPECT_TRUE(dh.X_FT.linear() == Eigen::Matrix3d::Identity());
  // F's z axis points away from the wrist centre, out of the flange face.
  EXPECT_GT(dh.X_NF.linear().col(2).dot(dh.X_NF.translation()), 0.0);
}

}  // namespace
}  // namespace workcell::io
