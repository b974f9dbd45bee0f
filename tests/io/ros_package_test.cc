#include "ros_package.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class RosPackageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("ros_package_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::remove_all(dir_);
    ::unsetenv("ROS_PACKAGE_PATH");
    // A package whose folder name differs from its package.xml's <name>, two levels deep.
    Write("packages/nested/my_pkg/package.xml",
          "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name> my_description </name>\n"
          "</package>\n");
    Write("packages/nested/my_pkg/meshes/base.stl", "x");
    // A package among the URDF's ancestors, found by its folder name.
    Write("work/arm_support/package.xml", "<package><name>arm_support</name></package>\n");
    Write("work/arm_support/meshes/l1.stl", "x");
    urdf_ = Write("work/arm_support/urdf/arm.urdf", "<robot name='arm'/>\n");
    Write("work/arm_support/urdf/local.stl", "x");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& relative, const std::string& text) {
    const fs::path path = dir_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }
  std::string Normal(const std::string& relative) const {
    return (dir_ / relative).lexically_normal().string();
  }

  fs::path dir_;
  std::string urdf_;
};

TEST_F(RosPackageTest, AncestorsThenPackagePathsThenRosPackagePath) {
  std::string why;
  EXPECT_EQ(ResolveMeshUri("package://arm_support/meshes/l1.stl", urdf_, {}, &why),
            Normal("work/arm_support/meshes/l1.stl"))
      << why;
  // Not an ancestor and no path given: unknown, and the message says where it looked.
  EXPECT_FALSE(ResolveMeshUri("package://my_description/meshes/base.stl", urdf_, {}, &why));
  EXPECT_TRUE(Contains(why, "package 'my_description' not found")) << why;
  EXPECT_TRUE(Contains(why, "ROS_PACKAGE_PATH")) << why;
  // A colon-separated package path two levels above the package finds it by its <name>.
  const std::string packages = (dir_ / "nowhere").string() + ":" + (dir_ / "packages").string();
  EXPECT_EQ(ResolveMeshUri("package://my_description/meshes/base.stl", urdf_, {packages}, &why),
            Normal("packages/nested/my_pkg/meshes/base.stl"))
      << why;
  ::setenv("ROS_PACKAGE_PATH", (dir_ / "packages").string().c_str(), 1);
  EXPECT_EQ(ResolveMeshUri("package://my_description/meshes/base.stl", urdf_, {}, &why),
            Normal("packages/nested/my_pkg/meshes/base.stl"))
      << why;
  ::unsetenv("ROS_PACKAGE_PATH");
}

TEST_F(RosPackageTest, FileUrisAndPlainNames) {
  std::string why;
  EXPECT_EQ(ResolveMeshUri("local.stl", urdf_, {}, &why),
            Normal("work/arm_support/urdf/local.stl"));
  EXPECT_EQ(ResolveMeshUri("file://" + Normal("work/arm_support/meshes/l1.stl"), urdf_, {}, &why),
            Normal("work/arm_support/meshes/l1.stl"));
  EXPECT_EQ(ResolveMeshUri("../meshes/l1.stl", urdf_, {}, &why),
            Normal("work/arm_support/meshes/l1.stl"));
}

TEST_F(RosPackageTest, FailuresSayWhy) {
  std::string why;
  EXPECT_FALSE(ResolveMeshUri("package://arm_support/meshes/gone.stl", urdf_, {}, &why));
  EXPECT_TRUE(Contains(why, "does not exist")) << why;
  EXPECT_FALSE(ResolveMeshUri("package://arm_support/meshes", urdf_, {}, &why));
  EXPECT_TRUE(Contains(why, "is not a regular file")) << why;
  EXPECT_FALSE(ResolveMeshUri("package://arm_support", urdf_, {}, &why));
  EXPECT_TRUE(Contains(why, "expected package://NAME/PATH")) << why;
  EXPECT_FALSE(ResolveMeshUri("http://example.com/a.stl", urdf_, {}, &why));
  EXPECT_TRUE(Contains(why, "unsupported URI scheme 'http://'")) << why;
}

TEST_F(RosPackageTest, OneResolverRemembersItsPackages) {
  PackageResolver dut(urdf_, {});
  std::string why;
  ASSERT_TRUE(dut.Resolve("package://arm_support/meshes/l1.stl", &why)) << why;
  // The package folder is remembered: removing its package.xml does not matter any more.
  fs::remove(dir_ / "work/arm_support/package.xml");
  EXPECT_TRUE(dut.Resolve("package://arm_support/meshes/l1.stl", &why)) << why;
  EXPECT_FALSE(PackageResolver(urdf_, {}).Resolve("package://arm_support/meshes/l1.stl", &why));
}

}  // namespace
}  // namespace workcell::io
