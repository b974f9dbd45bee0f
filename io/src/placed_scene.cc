#include "workcell/io/placed_scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <variant>

#include <yaml-cpp/yaml.h>

#include "workcell/common/input_error.h"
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

// Where the placed scene names `resolved` (the absolute path the scene's `written` resolved
// to): an absolute path stays absolute; a relative one is made relative to the output folder,
// unless that climbs to the file system's root (an output folder in /tmp for a scene in
// /home): then the absolute path, which reads better and survives moving the output folder.
std::string PlacedPath(const std::string& written, const std::string& resolved,
                       const fs::path& out_dir) {
  if (fs::path(written).is_absolute()) return written;
  // The non-throwing overloads: a name the system refuses keeps its absolute, lexical form.
  std::error_code ec;
  fs::path target = fs::weakly_canonical(fs::absolute(resolved, ec), ec);
  if (ec) target = fs::absolute(resolved, ec).lexically_normal();
  fs::path base = fs::weakly_canonical(fs::absolute(out_dir, ec), ec);
  if (ec) base = fs::absolute(out_dir, ec).lexically_normal();
  const fs::path rel = target.lexically_relative(base);
  if (rel.empty()) return target.generic_string();
  // Up as far as the root: no folder in common but "/".
  std::size_t ups = 0;
  for (const fs::path& part : rel) ups += part == ".." ? 1 : 0;
  std::size_t depth = 0;
  for (const fs::path& part : base.relative_path()) depth += part.empty() ? 0 : 1;
  if (ups > 0 && ups >= depth) return target.generic_string();
  return rel.generic_string();
}

// A scalar as YAML text: plain when that reads back as the same string, else double-quoted.
std::string ScalarText(const std::string& value) {
  YAML::Emitter out;
  out << value;
  return out.c_str();
}

// The pose as the placed scene writes it: in the file's units, to the nanometre (length in m)
// and micro-degree; yaml-cpp would print 17 digits.
YAML::Node PoseNode(const Eigen::Isometry3d& X, const Units& units) {
  YAML::Node node(YAML::NodeType::Map);
  const Eigen::Vector3d xyz = X.translation() / units.length;
  const Eigen::Vector3d rpy = robot::RpyFromRotation(X.linear()) / units.angle;
  for (int k = 0; k < 3; ++k) {
    node["xyz"].push_back(FormatFixed(xyz[k], 9));
    node["rpy"].push_back(FormatFixed(rpy[k], 6));
  }
  node["xyz"].SetStyle(YAML::EmitterStyle::Flow);
  node["rpy"].SetStyle(YAML::EmitterStyle::Flow);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

std::string PoseText(const YAML::Node& pose) {
  std::string text = "{xyz: [";
  for (std::size_t k = 0; k < 3; ++k) text += (k ? ", " : "") + pose["xyz"][k].Scalar();
  text += "], rpy: [";
  for (std::size_t k = 0; k < 3; ++k) text += (k ? ", " : "") + pose["rpy"][k].Scalar();
  return text + "]}";
}

// One replacement of the original text: [begin, end) by `text`.
struct Splice {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::string text;
};

// The end of the flow collection opening at `begin` ('{' or '['), quoted strings skipped;
// npos when it does not close.
std::size_t FlowEnd(const std::string& text, std::size_t begin) {
  int depth = 0;
  for (std::size_t k = begin; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '"' || c == '\'') {
      for (++k; k < text.size() && text[k] != c; ++k) {
        if (c == '"' && text[k] == '\\') ++k;
      }
      continue;
    }
    if (c == '#' && k > 0 && (text[k - 1] == ' ' || text[k - 1] == '\t')) {
      while (k < text.size() && text[k] != '\n') ++k;
      continue;
    }
    if (c == '{' || c == '[') ++depth;
    if (c == '}' || c == ']') {
      if (--depth == 0) return k + 1;
    }
  }
  return std::string::npos;
}

// The extent of the scalar `node` in the original text; false when it cannot be found (a
// multi-line or block scalar, an alias, a tag): the caller then re-emits the whole file.
bool ScalarExtent(const std::string& text, const YAML::Node& node, Splice* splice) {
  const int pos = node.Mark().pos;
  if (pos < 0 || static_cast<std::size_t>(pos) >= text.size() || !node.IsScalar()) return false;
  const std::size_t begin = static_cast<std::size_t>(pos);
  const char c = text[begin];
  if (c == '"' || c == '\'') {
    std::size_t k = begin + 1;
    for (; k < text.size() && text[k] != c && text[k] != '\n'; ++k) {
      if (c == '"' && text[k] == '\\') ++k;
    }
    if (k >= text.size() || text[k] != c) return false;
    splice->begin = begin;
    splice->end = k + 1;
    return true;
  }
  if (text.compare(begin, node.Scalar().size(), node.Scalar()) != 0) return false;
  splice->begin = begin;
  splice->end = begin + node.Scalar().size();
  return true;
}

// Equal trees: maps by key, sequences by position, scalars by their text.
bool SameTree(const YAML::Node& a, const YAML::Node& b) {
  if (a.Type() != b.Type()) return false;
  switch (a.Type()) {
    case YAML::NodeType::Scalar:
      return a.Scalar() == b.Scalar();
    case YAML::NodeType::Sequence:
      if (a.size() != b.size()) return false;
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!SameTree(a[k], b[k])) return false;
      }
      return true;
    case YAML::NodeType::Map:
      if (a.size() != b.size()) return false;
      for (const auto& entry : a) {
        if (!entry.first.IsScalar()) return false;
        const YAML::Node other = b[entry.first.Scalar()];
        if (!other.IsDefined() || !SameTree(entry.second, other)) return false;
      }
      return true;
    default:
      return true;
  }
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the scene file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string PlacedSceneYaml(const placement::Scene& scene, const placement::PlacementResult& result,
                            const std::string& out_dir, const RunSettings& settings) {
  const io::YamlReader in(scene.path, "scene");
  const io::Units units = in.ReadUnits(in.root());
  const YAML::Node& original = in.root();
  const std::string text = ReadText(scene.path);
  // The placed tree (what the file must hold), and the same changes as splices of the original
  // text, which keep its comments, order and layout. Any change that cannot be spliced safely
  // makes `spliced` false: the tree is then emitted whole, without the comments.
  YAML::Node root = Unaliased(original);
  std::vector<Splice> splices;
  bool spliced = true;
  const auto set_scalar = [&](const YAML::Node& node, YAML::Node target, const std::string& value) {
    target = value;
    Splice s;
    if (spliced && ScalarExtent(text, node, &s)) {
      s.text = ScalarText(value);
      splices.push_back(std::move(s));
    } else {
      spliced = false;
    }
  };
  const auto set_pose = [&](const char* parent, const char* key, const Eigen::Isometry3d& X) {
    const YAML::Node pose = PoseNode(X, units);
    const YAML::Node node = original[parent][key];
    root[parent][key] = pose;
    const int pos = node.IsDefined() ? node.Mark().pos : -1;
    if (!spliced || pos < 0 || static_cast<std::size_t>(pos) >= text.size() ||
        text[static_cast<std::size_t>(pos)] != '{') {
      spliced = false;  // absent, or written as a block: not replaceable in place
      return;
    }
    const std::size_t end = FlowEnd(text, static_cast<std::size_t>(pos));
    if (end == std::string::npos) {
      spliced = false;
      return;
    }
    splices.push_back({static_cast<std::size_t>(pos), end, PoseText(pose)});
  };
  // A pose the search varied, or one that differs from the scene's: the others stay as written.
  const placement::Vary vary = scene.placement.vary;
  const auto moved = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return !a.matrix().isApprox(b.matrix(), 1e-12);
  };
  if (vary != placement::Vary::kBase || moved(result.X_WP, scene.X_WP)) {
    set_pose("workpiece", "pose", result.X_WP);
  }
  if (vary != placement::Vary::kWorkpiece || moved(result.X_WB, scene.X_WB)) {
    set_pose("robot", "base", result.X_WB);
  }

  // Every file the scene names, relative to where the placed scene is written.
  const fs::path out(out_dir);
  const auto set_file = [&](const YAML::Node& node, YAML::Node target, const std::string& resolved) {
    if (!node.IsDefined() || !node.IsScalar()) return;
    const std::string placed = PlacedPath(node.Scalar(), resolved, out);
    if (placed != node.Scalar()) set_scalar(node, target, placed);
  };
  // mesh: {file: FILE, units: ...}: the file is what moves.
  const auto set_path = [&](const YAML::Node& node, YAML::Node target, const std::string& resolved) {
    if (node.IsMap() && node["file"].IsDefined()) {
      set_file(node["file"], target["file"], resolved);
    } else {
      set_file(node, target, resolved);
    }
  };
  set_path(original["robot"]["model"], root["robot"]["model"], scene.model_path);
  // A footprint mesh the scene names (not a URDF's base link, which the model brings).
  if (scene.footprint.kind == placement::Shape::Kind::kMesh &&
      original["robot"]["footprint"].IsDefined()) {
    set_path(original["robot"]["footprint"]["mesh"], root["robot"]["footprint"]["mesh"],
             scene.footprint.mesh_file);
  }
  if (scene.workpiece_mesh.kind == placement::Shape::Kind::kMesh) {
    set_path(original["workpiece"]["mesh"], root["workpiece"]["mesh"],
             scene.workpiece_mesh.mesh_file);
  }
  for (std::size_t k = 0; k < scene.path_files.size(); ++k) {
    const YAML::Node entry = original["workpiece"]["paths"][k];
    const YAML::Node file = entry["file"];
    set_path(file, root["workpiece"]["paths"][k]["file"], scene.path_files[k]);
    // Reports name a path as the scene writes it: keep the original's name for them.
    if (!entry["name"].IsDefined() && file.IsScalar() &&
        PlacedPath(file.Scalar(), scene.path_files[k], out) != file.Scalar()) {
      root["workpiece"]["paths"][k]["name"] = file.Scalar();
      Splice s;
      if (spliced && ScalarExtent(text, file, &s)) {
        const bool flow = entry.Style() == YAML::EmitterStyle::Flow;
        std::string indent;
        for (const auto& member : entry) {
          if (member.first.Scalar() == "file") indent.assign(member.first.Mark().column, ' ');
        }
        s.begin = s.end;
        s.text = (flow ? ", name: " : "\n" + indent + "name: ") + ScalarText(file.Scalar());
        splices.push_back(std::move(s));
      } else {
        spliced = false;
      }
    }
  }
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    if (scene.obstacles[k].shape.kind == placement::Shape::Kind::kMesh) {
      set_path(original["obstacles"][k]["mesh"], root["obstacles"][k]["mesh"],
               scene.obstacles[k].shape.mesh_file);
    }
  }
  if (scene.tool.shape.kind == placement::Shape::Kind::kMesh) {
    set_path(original["robot"]["tool"]["shape"]["mesh"], root["robot"]["tool"]["shape"]["mesh"],
             scene.tool.shape.mesh_file);
  }
  if (!scene.hpa.file.empty()) set_path(original["hpa"]["file"], root["hpa"]["file"], scene.hpa.file);

  // The values the command line gave, in their keys: the placed scene reproduces the run.
  std::string given;
  for (const RunSetting& setting : settings) {
    if (!setting.from_command_line) continue;
    const std::size_t dot = setting.key.find('.');
    const std::string section = setting.key.substr(0, dot);
    std::string key = setting.key.substr(dot + 1);
    std::string value;
    if (const double* v = std::get_if<double>(&setting.value)) {
      value = FormatShortest(setting.is_length ? *v / units.length : *v);
      // --process-hpa's cone: the report's hpa.tilt_deg is the scene's hpa.tilt, in its unit.
      if (setting.key == "hpa.tilt_deg") {
        key = "tilt";
        // To a nanodegree: the cone's tilt is a sum of angles converted to radians, and 10 + 5
        // deg came back as 14.999999999999998.
        value = FormatFixed(*v * (std::numbers::pi / 180.0) / units.angle, 9);
      }
    } else if (const std::int64_t* n = std::get_if<std::int64_t>(&setting.value)) {
      value = std::to_string(*n);
    } else {
      value = std::get<std::string>(setting.value);
    }
    const YAML::Node node = original[section][key];
    if (setting.key == "hpa.tool_axis") {
      // "x,y,z" as the scene writes a direction: [x, y, z].
      YAML::Node axis(YAML::NodeType::Sequence);
      std::stringstream parts(value);
      for (std::string part; std::getline(parts, part, ',');) axis.push_back(part);
      axis.SetStyle(YAML::EmitterStyle::Flow);
      root[section][key] = axis;
      spliced = false;
    } else if (node.IsDefined() && node.IsScalar()) {
      set_scalar(node, root[section][key], value);
    } else {
      root[section][key] = value;  // a key the scene does not write: the tree is emitted whole
      spliced = false;
    }
    given += (given.empty() ? "" : ", ") + section + "." + key + " (" + setting.flag + ")";
  }

  const std::string header = "# Placed by `workcell place` from " + scene.path + "\n" +
                             (given.empty() ? "" : "# From the command line: " + given + "\n");
  if (spliced) {
    std::sort(splices.begin(), splices.end(),
              [](const Splice& a, const Splice& b) { return a.begin < b.begin; });
    std::string placed;
    std::size_t at = 0;
    bool overlap = false;
    for (const Splice& s : splices) {
      if (s.begin < at) overlap = true;
      if (overlap) break;
      placed += text.substr(at, s.begin - at) + s.text;
      at = s.end;
    }
    placed += text.substr(at);
    if (!placed.empty() && placed.back() != '\n') placed += "\n";
    // The splices are checked, not trusted: the text must read back as the placed tree.
    try {
      if (!overlap && SameTree(YAML::Load(placed), root)) return header + placed;
    } catch (const YAML::Exception&) {
    }
  }
  YAML::Emitter emitter;
  emitter << root;
  return header + "# (re-written by yaml-cpp: the original's comments could not be kept)\n" +
         std::string(emitter.c_str()) + "\n";
}

}  // namespace workcell::io
