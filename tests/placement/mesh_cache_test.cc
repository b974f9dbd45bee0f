#include "mesh_cache.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "workcell/placement/tessellation.h"

namespace workcell::placement::internal {
namespace {

// A sheet of 2 n^2 triangles, 1 mm apart, lifted by `z` (m).
TriangleMesh Sheet(int n, double z) {
  TriangleMesh mesh;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) mesh.vertices.emplace_back(1e-3 * i, 1e-3 * j, z);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.triangles.emplace_back(a, c, b);
      mesh.triangles.emplace_back(b, c, d);
    }
  }
  return mesh;
}

TEST(MeshCacheTest, EqualMeshesShareTheirStructuresAndOthersDoNot) {
  const TriangleMesh sheet = Sheet(20, 0.0), copy = sheet, lifted = Sheet(20, 1e-9);
  ASSERT_GE(sheet.triangles.size(), 800u);
  EXPECT_EQ(SharedTriangleBvh(sheet), SharedTriangleBvh(copy));
  EXPECT_EQ(SharedFclMesh(sheet), SharedFclMesh(copy));
  EXPECT_NE(SharedTriangleBvh(sheet), SharedTriangleBvh(lifted));
  EXPECT_NE(SharedFclMesh(sheet), SharedFclMesh(lifted));
  // The lifted sheet's tree is its own: a capsule of radius 1.5 nm, 2 nm above the plain sheet,
  // misses it and touches the sheet lifted by 1 nm.
  const Eigen::Vector3d a(0.005, 0.005, 2e-9), b(0.006, 0.005, 2e-9);
  EXPECT_FALSE(SharedTriangleBvh(sheet)->Touches(a, b, 1.5e-9));
  EXPECT_TRUE(SharedTriangleBvh(lifted)->Touches(a, b, 1.5e-9));
}

TEST(MeshCacheTest, SmallMeshesAreBuiltPerCall) {
  const TriangleMesh small = Sheet(4, 0.0);
  ASSERT_LT(small.triangles.size(), 256u);
  EXPECT_NE(SharedTriangleBvh(small), SharedTriangleBvh(small));
}

TEST(MeshCacheTest, ThreadsAskingForOneMeshGetOneStructure) {
  const TriangleMesh sheet = Sheet(30, 0.5);
  std::vector<std::shared_ptr<const TriangleBvh>> trees(4);
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> models(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      trees[t] = SharedTriangleBvh(sheet);
      models[t] = SharedFclMesh(sheet);
      const auto object = MakeCollisionObject(models[t], Eigen::Isometry3d::Identity());
      EXPECT_NEAR(object->getAABB().min_[2], 0.5, 1e-12);
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 1; t < 4; ++t) {
    EXPECT_EQ(trees[t], trees[0]);
    EXPECT_EQ(models[t], models[0]);
  }
}

}  // namespace
}  // namespace workcell::placement::internal
