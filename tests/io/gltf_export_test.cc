#include "workcell/io/gltf_export.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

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
  fs::remove(path);
  EXPECT_THROW(ExportPlacedCell(scene, result, region, "/nonexistent/folder/cell.glb"), InputError);
}

}  // namespace
}  // namespace workcell::io
