#include "workcell/placement/placement_output.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <yaml-cpp/yaml.h>

#include "workcell/hpa/hpa_frame.h"
#include "workcell/hpa/json_writer.h"
#include "workcell/hpa/pose.h"
#include "workcell/io/input_error.h"
#include "workcell/io/yaml_reader.h"
#include "workcell/placement/check.h"
#include "workcell/placement/mesh.h"

namespace workcell::placement {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

void WritePose(JsonWriter* json, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d xyz = X.translation();
  const Eigen::Vector3d rpy = hpa::RpyFromRotation(X.linear()) / kDeg;
  json->BeginObject();
  json->Key("xyz").NumberRow({xyz.x(), xyz.y(), xyz.z()}, 6);
  json->Key("rpy").NumberRow({rpy.x(), rpy.y(), rpy.z()}, 6);
  json->EndObject();
}

// A shape as triangles in its own frame (boxes and cylinders centred, as FCL has them).
TriangleMesh ShapeMesh(const Shape& shape) {
  TriangleMesh mesh;
  if (shape.kind == Shape::Kind::kBox) {
    const Eigen::Vector3d h = 0.5 * shape.box_size;
    for (int k = 0; k < 8; ++k) {
      mesh.vertices.emplace_back(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(),
                                 k & 4 ? h.z() : -h.z());
    }
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      mesh.triangles.emplace_back(q[0], q[1], q[2]);
      mesh.triangles.emplace_back(q[0], q[2], q[3]);
    }
  } else if (shape.kind == Shape::Kind::kCylinder) {
    const int n = 48;
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        mesh.vertices.emplace_back(shape.radius * std::cos(a), shape.radius * std::sin(a),
                                   (side == 0 ? -0.5 : 0.5) * shape.height);
      }
    }
    mesh.vertices.emplace_back(0, 0, -0.5 * shape.height);
    mesh.vertices.emplace_back(0, 0, 0.5 * shape.height);
    for (int k = 0; k < n; ++k) {
      const int a = k, b = (k + 1) % n;
      mesh.triangles.emplace_back(a, b, n + b);
      mesh.triangles.emplace_back(a, n + b, n + a);
      mesh.triangles.emplace_back(2 * n, b, a);
      mesh.triangles.emplace_back(2 * n + 1, n + a, n + b);
    }
  } else if (shape.kind == Shape::Kind::kMesh) {
    mesh = LoadMesh(shape.mesh, shape.mesh_scale);
  }
  return mesh;
}

// The convex hull (Andrew's monotone chain) of points, counter-clockwise.
std::vector<Eigen::Vector2d> Hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Every placed body as (name, mesh in W, colour).
struct PlacedBody {
  std::string name;
  TriangleMesh mesh_W;
  std::string colour;
};

std::vector<PlacedBody> PlacedBodies(const Scene& scene, const PlacementResult& result) {
  std::vector<PlacedBody> bodies;
  auto add = [&](const std::string& name, const Shape& shape, const Eigen::Isometry3d& X_W,
                 const char* colour) {
    if (shape.kind == Shape::Kind::kNone) return;
    TriangleMesh mesh = ShapeMesh(shape);
    for (Eigen::Vector3d& v : mesh.vertices) v = X_W * v;
    bodies.push_back({name, std::move(mesh), colour});
  };
  for (const Obstacle& o : scene.obstacles) add(o.name, o.shape, o.X_WO, "#8c8c8c");
  add("robot footprint", scene.footprint, result.X_WB * scene.X_BF, "#ff7f0e");
  add("workpiece", scene.workpiece_mesh, result.X_WP, "#9467bd");
  return bodies;
}

// The revolved region as triangles in W: each loop swept over its sector.
TriangleMesh RegionMesh(const HpaRegion& region, const Eigen::Isometry3d& X_WH) {
  TriangleMesh mesh;
  auto sweep = [&](const Loops& loops, const AzimuthSector& sector) {
    const double a0 = sector.full() ? -kPi : sector.begin();
    const double a1 = sector.full() ? kPi : sector.end();
    const int steps = std::max(8, static_cast<int>(std::ceil((a1 - a0) / (5 * kDeg))));
    for (const auto& loop : loops) {
      const int n = static_cast<int>(loop.size());
      if (n < 3) continue;
      const int base = static_cast<int>(mesh.vertices.size());
      for (int s = 0; s <= steps; ++s) {
        const double a = a0 + (a1 - a0) * s / steps;
        for (const auto& v : loop) {
          mesh.vertices.push_back(X_WH * Eigen::Vector3d(v.x() * std::cos(a), v.x() * std::sin(a),
                                                         v.y()));
        }
      }
      for (int s = 0; s < steps; ++s) {
        for (int k = 0; k < n; ++k) {
          const int i0 = base + s * n + k, i1 = base + s * n + (k + 1) % n;
          mesh.triangles.emplace_back(i0, i1, i1 + n);
          mesh.triangles.emplace_back(i0, i1 + n, i0 + n);
        }
      }
    }
  };
  sweep(region.front(), region.front_sector());
  sweep(region.back(), region.back_sector());
  return mesh;
}

aiMesh* ToAiMesh(const TriangleMesh& mesh, unsigned material) {
  auto* out = new aiMesh;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mMaterialIndex = material;
  out->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  out->mVertices = new aiVector3D[out->mNumVertices];
  for (unsigned k = 0; k < out->mNumVertices; ++k) {
    const Eigen::Vector3d& v = mesh.vertices[k];
    out->mVertices[k] = aiVector3D(static_cast<float>(v.x()), static_cast<float>(v.y()),
                                   static_cast<float>(v.z()));
  }
  out->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  out->mFaces = new aiFace[out->mNumFaces];
  for (unsigned k = 0; k < out->mNumFaces; ++k) {
    out->mFaces[k].mNumIndices = 3;
    out->mFaces[k].mIndices = new unsigned[3];
    for (int c = 0; c < 3; ++c) out->mFaces[k].mIndices[c] = static_cast<unsigned>(mesh.triangles[k][c]);
  }
  return out;
}

aiMaterial* Material(const std::string& name, float r, float g, float b, float opacity) {
  auto* m = new aiMaterial;
  const aiString n(name);
  m->AddProperty(&n, AI_MATKEY_NAME);
  const aiColor4D colour(r, g, b, opacity);
  m->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  m->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  m->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
  return m;
}

// Writes a path relative to `out_dir` (or keeps it absolute when no relative path exists).
std::string RelativeTo(const std::string& absolute, const fs::path& out_dir) {
  const fs::path rel = fs::relative(absolute, fs::absolute(out_dir));
  return rel.empty() ? absolute : rel.generic_string();
}

}  // namespace

std::string PlacementJson(const PlacementResult& result, const std::string& scene_name) {
  JsonWriter json;
  json.BeginObject();
  json.Key("scene").String(scene_name);
  json.Key("feasible").Bool(result.feasible());
  json.Key("objective").String(result.objective);
  json.Key("value").Fixed(result.value, 6);
  json.Key("X_WP");
  WritePose(&json, result.X_WP);
  json.Key("X_WB");
  WritePose(&json, result.X_WB);
  json.Key("min_margin").Fixed(result.min_margin, 6);
  json.Key("min_clearance").Fixed(result.min_clearance, 6);
  json.Key("clearance_pair").String(result.clearance_pair);
  json.Key("min_index").Fixed(result.min_index, 6);
  json.Key("varied").BeginArray();
  for (const std::string& v : result.varied) json.String(v);
  json.EndArray();
  if (!result.feasible()) {
    json.Key("violated").String(result.violated);
    json.Key("violation").Fixed(result.violation, 6);
  }
  json.Key("evaluations").Integer(result.evaluations);
  json.Key("seconds").Fixed(result.seconds, 3);
  json.EndObject();
  return json.str();
}

std::string PlacedSceneYaml(const Scene& scene, const PlacementResult& result,
                            const std::string& out_dir) {
  const io::YamlReader in(scene.path, "scene");
  const io::Units units = in.ReadUnits(in.root());
  YAML::Node root = YAML::Clone(in.root());
  auto pose = [&](const Eigen::Isometry3d& X) {
    YAML::Node node(YAML::NodeType::Map);
    const Eigen::Vector3d xyz = X.translation() / units.length;
    const Eigen::Vector3d rpy = hpa::RpyFromRotation(X.linear()) / units.angle;
    // Numbers as text, to the micrometre and micro-degree: yaml-cpp would print 17 digits.
    for (int k = 0; k < 3; ++k) {
      node["xyz"].push_back(FormatFixed(xyz[k], 9));
      node["rpy"].push_back(FormatFixed(rpy[k], 6));
    }
    node["xyz"].SetStyle(YAML::EmitterStyle::Flow);
    node["rpy"].SetStyle(YAML::EmitterStyle::Flow);
    node.SetStyle(YAML::EmitterStyle::Flow);
    return node;
  };
  root["workpiece"]["pose"] = pose(result.X_WP);
  root["robot"]["base"] = pose(result.X_WB);
  // Every file the scene names, relative to where the placed scene is written.
  const fs::path out(out_dir);
  root["robot"]["model"] = RelativeTo(scene.model_path, out);
  if (scene.footprint.kind == Shape::Kind::kMesh) {
    root["robot"]["footprint"]["mesh"] = RelativeTo(scene.footprint.mesh, out);
  }
  if (scene.workpiece_mesh.kind == Shape::Kind::kMesh) {
    root["workpiece"]["mesh"] = RelativeTo(scene.workpiece_mesh.mesh, out);
  }
  for (std::size_t k = 0; k < scene.path_files.size(); ++k) {
    root["workpiece"]["paths"][k]["file"] = RelativeTo(scene.path_files[k], out);
  }
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    if (scene.obstacles[k].shape.kind == Shape::Kind::kMesh) {
      root["obstacles"][k]["mesh"] = RelativeTo(scene.obstacles[k].shape.mesh, out);
    }
  }
  if (!scene.hpa.file.empty()) root["hpa"]["file"] = RelativeTo(scene.hpa.file, out);
  YAML::Emitter emitter;
  emitter << root;
  return "# Placed by `workcell place` from " + scene.path + "\n" + std::string(emitter.c_str()) +
         "\n";
}

std::string PlaceSvg(const Scene& scene, const PlacementResult& result, const HpaRegion& region) {
  Scene placed = scene;
  placed.X_WP = result.X_WP;
  placed.X_WB = result.X_WB;
  const Eigen::Isometry3d X_WH = SceneHpaPose(placed);
  CheckResult check = CheckPaths(region, X_WH, result.X_WP, scene.paths, 0.005);
  check.scene = scene.path;
  std::vector<Outline> outlines;
  const Eigen::Isometry3d X_HW = X_WH.inverse();
  for (const PlacedBody& body : PlacedBodies(scene, result)) {
    std::vector<Eigen::Vector2d> xy;
    for (const Eigen::Vector3d& v : body.mesh_W.vertices) xy.push_back((X_HW * v).head<2>());
    outlines.push_back({body.name, Hull(xy), body.colour});
  }
  return CheckSvg(check, region, outlines,
                  std::string(result.feasible() ? "Placed" : "Best infeasible placement") + ": " +
                      scene.path);
}

void ExportPlacedCell(const Scene& scene, const PlacementResult& result, const HpaRegion& region,
                      const std::string& path) {
  Scene placed = scene;
  placed.X_WB = result.X_WB;
  const std::vector<PlacedBody> bodies = PlacedBodies(scene, result);
  aiScene out;
  out.mRootNode = new aiNode("cell");
  const unsigned n_meshes = static_cast<unsigned>(bodies.size()) + 1;
  out.mNumMaterials = n_meshes;
  out.mMaterials = new aiMaterial*[n_meshes];
  out.mNumMeshes = n_meshes;
  out.mMeshes = new aiMesh*[n_meshes];
  for (unsigned k = 0; k < bodies.size(); ++k) {
    const std::string& c = bodies[k].colour;
    const float r = std::stoi(c.substr(1, 2), nullptr, 16) / 255.0f;
    const float g = std::stoi(c.substr(3, 2), nullptr, 16) / 255.0f;
    const float b = std::stoi(c.substr(5, 2), nullptr, 16) / 255.0f;
    out.mMaterials[k] = Material(bodies[k].name, r, g, b, 1.0f);
    out.mMeshes[k] = ToAiMesh(bodies[k].mesh_W, k);
    out.mMeshes[k]->mName = aiString(bodies[k].name);
  }
  out.mMaterials[n_meshes - 1] = Material("HPA region", 0.17f, 0.63f, 0.17f, 0.35f);
  out.mMeshes[n_meshes - 1] = ToAiMesh(RegionMesh(region, SceneHpaPose(placed)), n_meshes - 1);
  out.mMeshes[n_meshes - 1]->mName = aiString("HPA region");
  out.mRootNode->mNumMeshes = n_meshes;
  out.mRootNode->mMeshes = new unsigned[n_meshes];
  for (unsigned k = 0; k < n_meshes; ++k) out.mRootNode->mMeshes[k] = k;
  Assimp::Exporter exporter;
  if (exporter.Export(&out, "glb2", path) != aiReturn_SUCCESS) {
    throw InputError(path + ": cannot write the 3D cell: " + exporter.GetErrorString());
  }
}

}  // namespace workcell::placement
