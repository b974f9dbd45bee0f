#include "mesh_file.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>  // determinant()
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include "assimp_read.h"
#include "file_util.h"
#include "workcell/common/input_error.h"
#include "workcell/common/precondition.h"

namespace workcell::io {
namespace {

using internal::AssimpFormats;
using internal::CheckReadableFile;
using internal::LowerExtension;
using internal::ReadAssimpScene;
using internal::ToEigen;

namespace fs = std::filesystem;

/// Hash of a vertex position, for merging equal positions across faces and meshes.
struct PositionHash {
  std::size_t operator()(const Eigen::Vector3d& p) const {
    std::size_t h = 0;
    for (int i = 0; i < 3; ++i) {
      const double v = p[i] + 0.0;  // -0.0 and 0.0 are equal, so they must hash equal
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof bits);
      h ^= std::hash<std::uint64_t>()(bits) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return h;
  }
};

/// Collects the triangles of every mesh instance in the node tree into one mesh. STL stores a
/// normal per facet, so aiProcess_JoinIdenticalVertices keeps a cube's corner once per facet
/// normal; merging equal positions here gives each corner one vertex, as collision code wants.
struct MeshWalk {
  const std::string& path;
  const aiScene& scene;
  double length_scale;
  placement::TriangleMesh mesh;
  std::size_t faces_read = 0;  // 3-index faces, degenerate ones included
  std::unordered_map<Eigen::Vector3d, int, PositionHash> index_of;

  int VertexIndex(const Eigen::Vector3d& p) {
    const auto [it, inserted] = index_of.try_emplace(p, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(p);
    return it->second;
  }

  void Walk(const aiNode& node, const Eigen::Matrix4d& parent_T) {
    const Eigen::Matrix4d T = parent_T * ToEigen(node.mTransformation);
    // A mirroring transform turns counter-clockwise triangles clockwise: swap two corners back.
    const bool mirrored = T.topLeftCorner<3, 3>().determinant() < 0.0;
    for (unsigned int k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& ai_mesh = *scene.mMeshes[node.mMeshes[k]];
      std::vector<int> remap(ai_mesh.mNumVertices, -1);
      for (unsigned int f = 0; f < ai_mesh.mNumFaces; ++f) {
        const aiFace& face = ai_mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // lines and points are not surfaces
        ++faces_read;
        Eigen::Vector3i triangle;
        for (int c = 0; c < 3; ++c) {
          const unsigned int i = face.mIndices[c];
          if (remap[i] < 0) {
            const aiVector3D& v = ai_mesh.mVertices[i];
            const Eigen::Vector3d p =
                (T * Eigen::Vector4d(v.x, v.y, v.z, 1.0)).head<3>() * length_scale;
            if (!p.allFinite()) {
              throw InputError(path + ": mesh '" + std::string(ai_mesh.mName.C_Str()) +
                               "': vertex " + std::to_string(i) +
                               ": expected finite coordinates, found " + std::to_string(v.x) + " " +
                               std::to_string(v.y) + " " + std::to_string(v.z));
            }
            remap[i] = VertexIndex(p);
          }
          triangle[c] = remap[i];
        }
        if (mirrored) std::swap(triangle[1], triangle[2]);
        // Corners merged into one position leave a triangle without area or orientation.
        if (triangle[0] == triangle[1] || triangle[1] == triangle[2] ||
            triangle[2] == triangle[0]) {
          continue;
        }
        mesh.triangles.push_back(triangle);
      }
    }
    for (unsigned int c = 0; c < node.mNumChildren; ++c) Walk(*node.mChildren[c], T);
  }
};

}  // namespace

namespace {

// COLLADA's <up_axis>, honoured as ROS does (robots are Z-up): a Y_UP file is turned so that its
// +y becomes +z (a quarter turn about x), an X_UP file so that its +x becomes +z. assimp is told
// to keep the file's axes (it would make everything Y-up), so this is the only rotation.
Eigen::Matrix4d ColladaUpAxis(const std::string& path, const std::string& ext) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  if (ext != ".dae") return T;
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t tag = head.find("<up_axis>");
  if (tag == std::string::npos) return T;
  const std::string axis = head.substr(tag + 9, 4);
  if (axis == "Y_UP") {
    T.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()).matrix();
  } else if (axis == "X_UP") {
    T.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(-0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()).matrix();
  }
  return T;
}

}  // namespace

placement::TriangleMesh LoadMesh(const std::string& path, double length_scale) {
  WORKCELL_CHECK(length_scale > 0.0 && std::isfinite(length_scale));
  Assimp::Importer importer;
  const std::string ext = LowerExtension(path);
  if (ext.empty() || !importer.IsExtensionSupported(ext.c_str())) {
    throw InputError(path + ": expected a mesh format assimp reads (" + AssimpFormats(importer) +
                     "), found " +
                     (ext.empty() ? std::string("no extension") : "extension '" + ext + "'"));
  }
  CheckReadableFile(path, "mesh file");
  std::error_code error;
  if (const std::uintmax_t bytes = std::filesystem::file_size(path, error);
      !error && bytes > kMaxMeshFileBytes) {
    throw InputError(path + ": the mesh file is " + std::to_string(bytes) +
                     " bytes: expected at most " + std::to_string(kMaxMeshFileBytes) + " (" +
                     std::to_string(kMaxMeshFileBytes >> 20) +
                     " MiB, about 1.3 million triangles of binary STL); simplify the mesh "
                     "(decimate it in the CAD tool) and export it again");
  }
  // COLLADA: assimp applies <unit> itself; the up axis is applied below (ColladaUpAxis).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = ReadAssimpScene(
      importer, path,
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    const std::string why = importer.GetErrorString();
    // aiProcess_ValidateDataStructure turns the empty scene that bytes which are no mesh give
    // into this message.
    if (why.find("mNumMeshes is 0") != std::string::npos) {
      throw InputError(path + ": expected a mesh file, found no meshes (is it really a " + ext +
                       " file?)");
    }
    throw InputError(path + ": expected a mesh file, assimp could not read it: " + why);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw InputError(path + ": expected a complete mesh file, assimp read an incomplete scene");
  }
  // Binary garbage named .obj reads as a scene without meshes and without an error.
  if (scene->mNumMeshes == 0 || scene->mRootNode == nullptr) {
    throw InputError(path + ": expected a mesh file with triangles, found no meshes");
  }
  MeshWalk walk{path, *scene, length_scale, {}, 0, {}};
  walk.Walk(*scene->mRootNode, ColladaUpAxis(path, ext));
  if (walk.faces_read == 0) {
    throw InputError(path + ": expected triangles (faces), found none: the file has only " +
                     "line or point elements");
  }
  if (walk.mesh.triangles.empty()) {
    throw InputError(path + ": expected triangles with area, found " +
                     std::to_string(walk.faces_read) + " whose corners coincide");
  }
  return std::move(walk.mesh);
}

std::vector<placement::TriangleMesh> LoadLinkMeshes(const robot::RobotModel& model,
                                                    const std::string& kind) {
  std::vector<placement::TriangleMesh> links;
  if (model.link_meshes.empty()) return links;
  // Robots often name one file twice (a link's two collision elements, or mirrored links).
  std::unordered_map<std::string, placement::TriangleMesh> files;
  links.resize(model.link_meshes.size());
  for (std::size_t i = 0; i < model.link_meshes.size(); ++i) {
    placement::TriangleMesh& link = links[i];
    for (const robot::LinkMesh& mesh : model.link_meshes[i]) {
      auto it = files.find(mesh.file);
      if (it == files.end()) {
        try {
          it = files.emplace(mesh.file, LoadMesh(mesh.file, 1.0)).first;
        } catch (const InputError& e) {
          throw InputError(model.source + ": " + kind + " mesh of the link after joint " +
                           std::to_string(i + 1) + ": " + e.what());
        }
      }
      const int offset = static_cast<int>(link.vertices.size());
      for (const Eigen::Vector3d& v : it->second.vertices) {
        link.vertices.push_back(mesh.X_LM * v.cwiseProduct(mesh.scale));
      }
      // A mirroring scale (an odd number of negative factors) turns the faces inside out.
      const bool mirrored = mesh.scale.prod() < 0.0;
      for (const Eigen::Vector3i& t : it->second.triangles) {
        link.triangles.push_back(mirrored ? Eigen::Vector3i(t[0], t[2], t[1]) +
                                                Eigen::Vector3i::Constant(offset)
                                          : t + Eigen::Vector3i::Constant(offset));
      }
    }
  }
  return links;
}

}  // namespace workcell::io
