#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "assimp_read.h"
#include "file_util.h"
#include "path_formats.h"
#include "workcell/common/input_error.h"

namespace workcell::io::internal {
namespace {

/// assimp's placeholder names, which name nothing the user wrote.
bool IsPlaceholderName(const std::string& name) {
  return name.empty() || name == "defaultobject" || name.front() == '<';
}

struct Chain {
  std::vector<unsigned int> indices;
  bool closed = false;
};

/// Joins the 2-index faces of one mesh, in file order, into chains: a segment continues the
/// current chain when it shares the chain's last vertex (either way round); a chain that comes
/// back to its first vertex is closed and ends there.
std::vector<Chain> ChainSegments(const std::vector<std::pair<unsigned int, unsigned int>>& segs) {
  std::vector<Chain> chains;
  Chain chain;
  const auto flush = [&] {
    if (!chain.indices.empty()) chains.push_back(std::move(chain));
    chain = Chain();
  };
  for (auto [a, b] : segs) {
    if (a == b) continue;  // a zero-length segment joins nothing
    if (!chain.indices.empty()) {
      const unsigned int tail = chain.indices.back();
      if (b == tail) std::swap(a, b);
      if (a != tail && chain.indices.size() == 2 &&
          (a == chain.indices.front() || b == chain.indices.front())) {
        // The first segment of the chain was written the other way round.
        std::reverse(chain.indices.begin(), chain.indices.end());
        if (b == chain.indices.back()) std::swap(a, b);
      }
      if (a == chain.indices.back()) {
        if (b == chain.indices.front() && chain.indices.size() >= 3) {
          chain.closed = true;
          flush();
        } else {
          chain.indices.push_back(b);
        }
        continue;
      }
      flush();
    }
    chain.indices = {a, b};
  }
  flush();
  return chains;
}

struct AssimpPathWalk {
  const std::string& path;
  const aiScene& scene;
  double length_scale;
  std::vector<placement::Polyline> polylines;
  bool any_lines = false;

  void Walk(const aiNode& node, const Eigen::Matrix4d& parent_T) {
    const Eigen::Matrix4d T = parent_T * ToEigen(node.mTransformation);
    for (unsigned int k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
      std::vector<std::pair<unsigned int, unsigned int>> segments;
      for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices == 2) segments.emplace_back(face.mIndices[0], face.mIndices[1]);
      }
      if (segments.empty()) continue;
      any_lines = true;
      const std::string mesh_name = mesh.mName.C_Str();
      const std::string node_name = node.mName.C_Str();
      const std::string own_name = !IsPlaceholderName(mesh_name)   ? mesh_name
                                   : !IsPlaceholderName(node_name) ? node_name
                                                                   : std::string();
      const std::string name = own_name.empty() ? path : path + ":" + own_name;
      for (const Chain& chain : ChainSegments(segments)) {
        placement::Polyline polyline;
        polyline.name = name;
        polyline.closed = chain.closed;
        for (unsigned int i : chain.indices) {
          const aiVector3D& v = mesh.mVertices[i];
          const Eigen::Vector3d p = (T * Eigen::Vector4d(v.x, v.y, v.z, 1.0)).head<3>();
          if (!p.allFinite()) {
            throw InputError(path + ": mesh " + Quote(own_name) + ": vertex " + std::to_string(i) +
                             ": expected finite coordinates");
          }
          polyline.points_P.push_back(p * length_scale);
        }
        polylines.push_back(std::move(polyline));
      }
    }
    for (unsigned int c = 0; c < node.mNumChildren; ++c) Walk(*node.mChildren[c], T);
  }
};

}  // namespace

std::vector<placement::Polyline> LoadAssimpPaths(Assimp::Importer& importer,
                                                 const std::string& path, double length_scale) {
  // Keep a COLLADA file's own axes, as for OBJ and STL: the part frame is the file's frame.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // No aiProcess_Triangulate or SortByPType: line elements must stay 2-index faces, and
  // JoinIdenticalVertices makes consecutive segments share their vertex index.
  const aiScene* scene = ReadAssimpScene(
      importer, path, aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    const std::string why = importer.GetErrorString();
    // aiProcess_ValidateDataStructure turns the empty scene that bytes which are no mesh give
    // into this message.
    if (why.find("mNumMeshes is 0") != std::string::npos) {
      throw InputError(path + ": expected a mesh file with line elements, found no meshes " +
                       "(is it really a " + LowerExtension(path) + " file?)");
    }
    throw InputError(path + ": expected a mesh file with line elements, assimp could not read " +
                     "it: " + why);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw InputError(path + ": expected a complete mesh file, assimp read an incomplete scene");
  }
  if (scene->mNumMeshes == 0 || scene->mRootNode == nullptr) {
    throw InputError(path + ": expected a mesh file with line elements, found no meshes");
  }
  AssimpPathWalk walk{path, *scene, length_scale, {}, false};
  walk.Walk(*scene->mRootNode, Eigen::Matrix4d::Identity());
  if (!walk.any_lines) {
    throw InputError(path + ": no line elements (paths need OBJ 'l' lines, a DXF or a CSV); " +
                     "found only faces or points");
  }
  if (walk.polylines.empty()) {
    // Every segment joins a vertex to itself: an 'l 1 1', or two vertices at one position,
    // which aiProcess_JoinIdenticalVertices makes one.
    throw InputError(path + ": no usable point: every line element has zero length (its ends " +
                     "are the same vertex or the same position)");
  }
  return std::move(walk.polylines);
}

}  // namespace workcell::io::internal
