#include "mesh_cache.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision_object.h>

#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <unordered_map>

namespace workcell::placement::internal {
namespace {

// Meshes smaller than this are built per use (microseconds; not worth a hash and a lock).
constexpr std::size_t kCachedTriangles = 256;
// The cache keeps the most recent meshes up to this many triangles in all (about 200 bytes a
// triangle with both structures and the mesh's copy): every mesh of a cell several times over.
constexpr std::size_t kCacheTriangles = 4'000'000;

struct Entry {
  TriangleMesh mesh;  // the key, compared in full on a hash match
  std::once_flag fcl_once, bvh_once;
  std::shared_ptr<fcl::CollisionGeometryd> fcl;
  std::shared_ptr<const TriangleBvh> bvh;
};

// FNV-1a over the 8-byte words of the vertices and triangles.
std::uint64_t Hash(const TriangleMesh& mesh) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k + 8 <= bytes; k += 8) {
      std::uint64_t word;
      std::memcpy(&word, p + k, 8);
      h = (h ^ word) * 0x100000001b3ull;
    }
    for (std::size_t k = bytes - bytes % 8; k < bytes; ++k) h = (h ^ p[k]) * 0x100000001b3ull;
  };
  mix(mesh.vertices.data(), mesh.vertices.size() * sizeof(Eigen::Vector3d));
  mix(mesh.triangles.data(), mesh.triangles.size() * sizeof(Eigen::Vector3i));
  return h ^ (mesh.vertices.size() << 32) ^ mesh.triangles.size();
}

bool Equal(const TriangleMesh& a, const TriangleMesh& b) {
  return a.vertices == b.vertices && a.triangles == b.triangles;
}

class Cache {
 public:
  std::shared_ptr<Entry> Find(const TriangleMesh& mesh) {
    const std::uint64_t key = Hash(mesh);
    std::lock_guard lock(mutex_);
    auto [first, last] = entries_.equal_range(key);
    for (auto it = first; it != last; ++it) {
      if (Equal(it->second->mesh, mesh)) return it->second;
    }
    auto entry = std::make_shared<Entry>();
    entry->mesh = mesh;
    entries_.emplace(key, entry);
    order_.push_back(key);
    triangles_ += mesh.triangles.size();
    // Oldest first out; entries in use stay alive through their shared pointers.
    while (triangles_ > kCacheTriangles && order_.size() > 1) {
      auto oldest = entries_.find(order_.front());
      triangles_ -= oldest->second->mesh.triangles.size();
      entries_.erase(oldest);
      order_.pop_front();
    }
    return entry;
  }

  std::mutex& object_mutex() { return object_mutex_; }

 private:
  std::mutex mutex_, object_mutex_;
  std::unordered_multimap<std::uint64_t, std::shared_ptr<Entry>> entries_;
  std::deque<std::uint64_t> order_;
  std::size_t triangles_ = 0;
};

Cache& TheCache() {
  static Cache cache;
  return cache;
}

std::shared_ptr<fcl::CollisionGeometryd> BuildFcl(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> SharedFclMesh(const TriangleMesh& mesh) {
  if (mesh.triangles.size() < kCachedTriangles) return BuildFcl(mesh);
  const std::shared_ptr<Entry> entry = TheCache().Find(mesh);
  std::call_once(entry->fcl_once, [&] { entry->fcl = BuildFcl(entry->mesh); });
  return entry->fcl;
}

std::shared_ptr<const TriangleBvh> SharedTriangleBvh(const TriangleMesh& mesh) {
  if (mesh.triangles.size() < kCachedTriangles) return std::make_shared<const TriangleBvh>(mesh);
  const std::shared_ptr<Entry> entry = TheCache().Find(mesh);
  std::call_once(entry->bvh_once,
                 [&] { entry->bvh = std::make_shared<const TriangleBvh>(entry->mesh); });
  return entry->bvh;
}

std::unique_ptr<fcl::CollisionObjectd> MakeCollisionObject(
    const std::shared_ptr<fcl::CollisionGeometryd>& geometry, const Eigen::Isometry3d& X) {
  std::lock_guard lock(TheCache().object_mutex());
  return std::make_unique<fcl::CollisionObjectd>(geometry, fcl::Transform3d(X));
}

}  // namespace workcell::placement::internal
