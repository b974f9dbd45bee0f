#include "workcell/io/placed_scene.h"

#include <filesystem>
#include <variant>

#include <yaml-cpp/yaml.h>

#include "workcell/common/number_format.h"
#include "workcell/robot/pose.h"
#include "yaml_reader.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

// A deep copy in which every node is its own: YAML::Clone keeps anchors and aliases, so writing
// the placed pose into `workpiece.pose: *base` would write it into the base's pose too (and the
// emitter would write an alias instead of the pose). Styles (flow or block) are kept.
YAML::Node Unaliased(const YAML::Node& node) {
  YAML::Node copy;
  switch (node.Type()) {
    case YAML::NodeType::Map:
      copy = YAML::Node(YAML::NodeType::Map);
      for (const auto& entry : node) copy[Unaliased(entry.first)] = Unaliased(entry.second);
      break;
    case YAML::NodeType::Sequence:
      copy = YAML::Node(YAML::NodeType::Sequence);
      for (const auto& item : node) copy.push_back(Unaliased(item));
      break;
    case YAML::NodeType::Scalar:
      copy = YAML::Node(node.Scalar());
      copy.SetTag(node.Tag());
      break;
    case YAML::NodeType::Null:
      copy = YAML::Node(YAML::NodeType::Null);
      break;
    case YAML::NodeType::Undefined:
      break;
  }
  if (node.IsMap() || node.IsSequence()) copy.SetStyle(node.Style());
  return copy;
}

// Writes a path relative to `out_dir` (or keeps it absolute when no relative path exists).
std::string RelativeTo(const std::string& absolute, const fs::path& out_dir) {
  const fs::path rel = fs::relative(absolute, fs::absolute(out_dir));
  return rel.empty() ? absolute : rel.generic_string();
}

}  // namespace

std::string PlacedSceneYaml(const placement::Scene& scene, const placement::PlacementResult& result,
                            const std::string& out_dir, const RunSettings& settings) {
  const io::YamlReader in(scene.path, "scene");
  const io::Units units = in.ReadUnits(in.root());
  YAML::Node root = Unaliased(in.root());
  auto pose = [&](const Eigen::Isometry3d& X) {
    YAML::Node node(YAML::NodeType::Map);
    const Eigen::Vector3d xyz = X.translation() / units.length;
    const Eigen::Vector3d rpy = robot::RpyFromRotation(X.linear()) / units.angle;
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
  if (scene.footprint.kind == placement::Shape::Kind::kMesh) {
    root["robot"]["footprint"]["mesh"] = RelativeTo(scene.footprint.mesh_file, out);
  }
  if (scene.workpiece_mesh.kind == placement::Shape::Kind::kMesh) {
    root["workpiece"]["mesh"] = RelativeTo(scene.workpiece_mesh.mesh_file, out);
  }
  for (std::size_t k = 0; k < scene.path_files.size(); ++k) {
    root["workpiece"]["paths"][k]["file"] = RelativeTo(scene.path_files[k], out);
  }
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    if (scene.obstacles[k].shape.kind == placement::Shape::Kind::kMesh) {
      root["obstacles"][k]["mesh"] = RelativeTo(scene.obstacles[k].shape.mesh_file, out);
    }
  }
  if (!scene.hpa.file.empty()) root["hpa"]["file"] = RelativeTo(scene.hpa.file, out);
  // The values the command line gave, in their keys: the placed scene reproduces the run.
  std::string given;
  for (const RunSetting& s : settings) {
    if (!s.from_command_line) continue;
    const std::size_t dot = s.key.find('.');
    std::string text;
    if (const double* v = std::get_if<double>(&s.value)) {
      text = FormatShortest(s.is_length ? *v / units.length : *v);
    } else if (const std::int64_t* n = std::get_if<std::int64_t>(&s.value)) {
      text = std::to_string(*n);
    } else {
      text = std::get<std::string>(s.value);
    }
    root[s.key.substr(0, dot)][s.key.substr(dot + 1)] = text;
    given += (given.empty() ? "" : ", ") + s.key + " (" + s.flag + ")";
  }
  YAML::Emitter emitter;
  emitter << root;
  return "# Placed by `workcell place` from " + scene.path + "\n" +
         (given.empty() ? "" : "# From the command line: " + given + "\n") +
         std::string(emitter.c_str()) + "\n";
}

}  // namespace workcell::io
