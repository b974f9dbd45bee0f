#include "workcell/io/gltf_export.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include "test_models.h"
#include "workcell/common/input_error.h"
#include "workcell/io/mesh_file.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/tessellation.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

TEST(GltfExportTest, TheCellReadsBackWithEveryBodyAndTheRegion) {
  const placement::Scene scene = LoadScene(test::SourcePath("scenes/weld_bracket/scene.yaml"));
  placement::PlacementResult result;
  result.X_WP = scene.X_WP;
  result.X_WB = scene.X_WB;
  const placement::Loops ring = {{{0.6, 0.0}, {1.2, 0.0}, {1.2, 0.8}, {0.6, 0.8}}};
  const placement::HpaRegion region(ring, {}, -2.9, 2.9);
  const fs::path path = fs::temp_directory_path() / ("gltf_export_test_" + std::to_string(::getpid()) + ".glb");
  ExportPlacedCell(scene, result, region, path.string());
  const placement::TriangleMesh cell = LoadMesh(path.string(), 1.0);
  std::size_t expected = 0;
  for (const placement::PlacedBody& body : placement::PlacedBodies(scene, result)) {
    expected += body.mesh_W.triangles.size();
  }
  expected += placement::RegionMesh(region, scene.X_WB).triangles.size();
  EXPECT_EQ(cell.triangles.size(), expected);
  // Y-up at the root (W's z is glTF's y), and one node per body named as the body.
  Assimp::Importer importer;
  const aiScene* read = importer.ReadFile(path.string(), 0);
  ASSERT_NE(read, nullptr) << importer.GetErrorString();
  const aiNode* root = read->mRootNode;
  while (root->mNumChildren == 1 && root->mNumMeshes == 0 && root->mChildren[0]->mNumChildren > 0) {
    root = root->mChildren[0];  // an importer's own wrapper nodes
  }
  const aiMatrix4x4& T = root->mTransformation;
  const aiVector3D up = T * aiVector3D(0, 0, 1);  // W's z
  EXPECT_NEAR(up.y, 1.0f, 1e-6f);
  EXPECT_NEAR(up.x, 0.0f, 1e-6f);
  EXPECT_NEAR(up.z, 0.0f, 1e-6f);
  std::vector<std::string> names;
  for (unsigned k = 0; k < root->mNumChildren; ++k) {
    names.push_back(root->mChildren[k]->mName.C_Str());
    EXPECT_EQ(root->mChildren[k]->mNumMeshes, 1u) << names.back();
  }
  const std::vector<std::string> expected_names = {"table", "fence", "robot footprint", "workpiece",
                                                   "HPA region"};
  EXPECT_EQ(names, expected_names);
  fs::remove(path);
  EXPECT_THROW(ExportPlacedCell(scene, result, region, "/nonexistent/folder/cell.glb"), InputError);
}

}  // namespace
}  // namespace workcell::io
