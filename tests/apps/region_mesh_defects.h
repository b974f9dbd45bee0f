#pragma once

// cell.glb's region meshes as a viewer reads them, for the apps tests.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

namespace workcell::test {

// What is wrong with a region mesh: "" when it is closed (every edge shared by two triangles)
// and holds no zero-area triangle, else the counts.
inline std::string MeshDefects(const aiMesh* region) {
  std::map<std::pair<unsigned, unsigned>, int> edges;
  int zero_area = 0;
  for (unsigned f = 0; f < region->mNumFaces; ++f) {
    const aiFace& face = region->mFaces[f];
    if (face.mNumIndices != 3) return "a face of " + std::to_string(face.mNumIndices) + " vertices";
    const aiVector3D& a = region->mVertices[face.mIndices[0]];
    const aiVector3D u = region->mVertices[face.mIndices[1]] - a;
    const aiVector3D v = region->mVertices[face.mIndices[2]] - a;
    if ((u ^ v).Length() < 1e-12f) ++zero_area;
    for (int e = 0; e < 3; ++e) {
      const unsigned i = face.mIndices[e], j = face.mIndices[(e + 1) % 3];
      ++edges[{std::min(i, j), std::max(i, j)}];
    }
  }
  const auto open =
      std::count_if(edges.begin(), edges.end(), [](const auto& e) { return e.second != 2; });
  if (zero_area == 0 && open == 0) return "";
  return std::to_string(zero_area) + " zero-area triangles, " + std::to_string(open) +
         " edges not shared by two triangles";
}

// The defects of each of cell.glb's region meshes (a half of the region each), "" when there are
// none; read as a viewer reads the file, joining equal vertices.
inline std::string RegionMeshDefects(const std::filesystem::path& glb) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(glb.string(), aiProcess_JoinIdenticalVertices);
  if (scene == nullptr) return std::string("unreadable: ") + importer.GetErrorString();
  std::string defects;
  int regions = 0;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const std::string name = scene->mMeshes[k]->mName.C_Str();
    if (name.rfind("HPA region", 0) != 0) continue;
    ++regions;
    if (const std::string d = MeshDefects(scene->mMeshes[k]); !d.empty())
      defects += name + ": " + d + "; ";
  }
  return regions > 0 ? defects : "no mesh named HPA region";
}

}  // namespace workcell::test
