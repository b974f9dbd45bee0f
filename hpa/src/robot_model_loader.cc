// The only file of hpa/ that knows about YAML: model files are read here and converted to SI.
#include "workcell/hpa/robot_model_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include <yaml-cpp/yaml.h>

#include "workcell/hpa/input_error.h"
#include "workcell/hpa/pose.h"

namespace workcell::hpa {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Reads one YAML document with every message prefixed by "file:line: key:".
class ModelReader {
 public:
  explicit ModelReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    std::string where = path_;
    if (node.IsDefined() && node.Mark().line >= 0) {
      where += ":" + std::to_string(node.Mark().line + 1);
    }
    throw InputError(where + ": " + (key.empty() ? "" : key + ": ") + what);
  }

  static std::string Found(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    return "a mapping";
  }

  void RequireMap(const YAML::Node& node, const std::string& key,
                  std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) Fail(node, key, "expected a mapping, found " + Found(node));
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || name == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) {
        Fail(entry.first, key.empty() ? name : key + "." + name,
             "unknown key (expected one of: " + list + ")");
      }
    }
  }

  YAML::Node Required(const YAML::Node& map, const char* name, const std::string& key) const {
    const YAML::Node node = map[name];
    if (!node.IsDefined() || node.IsNull()) Fail(map, key, "missing required key");
    return node;
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, "expected a number, found " + Found(node));
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(node, key, "expected a number, found " + Found(node));
    }
    if (!std::isfinite(value)) Fail(node, key, "expected a finite number, found " + Found(node));
    return value;
  }

  std::string Text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, "expected a string, found " + Found(node));
    return node.Scalar();
  }

  Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& key, double scale) const {
    if (!node.IsSequence() || node.size() != 3) {
      Fail(node, key, "expected a list of 3 numbers, found " +
                          (node.IsSequence() ? "a list of " + std::to_string(node.size())
                                             : Found(node)));
    }
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = scale * Number(node[k], key + "[" + std::to_string(k) + "]");
    return v;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

double LengthScale(const ModelReader& in, const YAML::Node& node) {
  const std::string unit = in.Text(node, "units.length");
  if (unit == "m") return 1.0;
  if (unit == "mm") return 1e-3;
  if (unit == "cm") return 1e-2;
  in.Fail(node, "units.length", "expected one of m, cm, mm, found '" + unit + "'");
}

double AngleScale(const ModelReader& in, const YAML::Node& node) {
  const std::string unit = in.Text(node, "units.angle");
  if (unit == "deg") return kPi / 180.0;
  if (unit == "rad") return 1.0;
  in.Fail(node, "units.angle", "expected one of deg, rad, found '" + unit + "'");
}

}  // namespace

RobotModel LoadRobotModel(const std::string& path) {
  const ModelReader in(path);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": cannot open model file (" +
                     (std::filesystem::exists(path) ? "not a regular file" : "no such file") + ")");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot read model file: " + e.what());
  }
  if (!root.IsMap()) {
    throw InputError(path + ": expected a mapping with keys name, units, convention, joints, found " +
                     ModelReader::Found(root));
  }
  in.RequireMap(root, "", {"name", "units", "convention", "joints", "tool", "links"});

  double length = 1.0;        // metres by default
  double angle = kPi / 180.0;  // degrees by default
  if (const YAML::Node units = root["units"]; units.IsDefined()) {
    in.RequireMap(units, "units", {"length", "angle"});
    if (units["length"].IsDefined()) length = LengthScale(in, units["length"]);
    if (units["angle"].IsDefined()) angle = AngleScale(in, units["angle"]);
  }

  const std::string convention_name =
      in.Text(in.Required(root, "convention", "convention"), "convention");
  DhConvention convention;
  if (convention_name == "modified_dh") {
    convention = DhConvention::kModified;
  } else if (convention_name == "standard_dh") {
    convention = DhConvention::kStandard;
  } else {
    in.Fail(root["convention"], "convention",
            "expected modified_dh or standard_dh, found '" + convention_name + "'");
  }

  const YAML::Node joints = in.Required(root, "joints", "joints");
  if (!joints.IsSequence() || joints.size() == 0) {
    in.Fail(joints, "joints", "expected a non-empty list of joint rows, found " +
                                  ModelReader::Found(joints));
  }
  std::vector<DhRow> rows;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string key = "joints[" + std::to_string(i) + "]";
    const YAML::Node j = joints[i];
    in.RequireMap(j, key, {"a", "alpha", "d", "offset", "min", "max"});
    DhRow row;
    row.a = length * in.Number(in.Required(j, "a", key + ".a"), key + ".a");
    row.alpha = angle * in.Number(in.Required(j, "alpha", key + ".alpha"), key + ".alpha");
    row.d = length * in.Number(in.Required(j, "d", key + ".d"), key + ".d");
    if (j["offset"].IsDefined()) row.offset = angle * in.Number(j["offset"], key + ".offset");
    row.q_min = angle * in.Number(in.Required(j, "min", key + ".min"), key + ".min");
    row.q_max = angle * in.Number(in.Required(j, "max", key + ".max"), key + ".max");
    if (row.q_min > row.q_max) {
      in.Fail(j, key, "expected min <= max, found min " + j["min"].Scalar() + " > max " +
                          j["max"].Scalar());
    }
    rows.push_back(row);
  }

  RobotModel model = CompileDh(rows, convention);
  model.source = path;
  model.name = root["name"].IsDefined() ? in.Text(root["name"], "name")
                                        : std::filesystem::path(path).stem().string();

  if (const YAML::Node tool = root["tool"]; tool.IsDefined()) {
    in.RequireMap(tool, "tool", {"xyz", "rpy"});
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    if (tool["xyz"].IsDefined()) xyz = in.Vector3(tool["xyz"], "tool.xyz", length);
    if (tool["rpy"].IsDefined()) rpy = in.Vector3(tool["rpy"], "tool.rpy", angle);
    model.X_FT = PoseFromXyzRpy(xyz, rpy);
  }

  if (const YAML::Node links = root["links"]; links.IsDefined()) {
    if (!links.IsSequence() || links.size() != joints.size()) {
      in.Fail(links, "links",
              "expected a list of " + std::to_string(joints.size()) +
                  " capsules (one per moving link), found " +
                  (links.IsSequence() ? "a list of " + std::to_string(links.size())
                                      : ModelReader::Found(links)));
    }
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::string key = "links[" + std::to_string(i) + "]";
      in.RequireMap(links[i], key, {"radius"});
      const double radius =
          length * in.Number(in.Required(links[i], "radius", key + ".radius"), key + ".radius");
      if (radius <= 0.0) {
        in.Fail(links[i]["radius"], key + ".radius",
                "expected a radius > 0, found " + ModelReader::Found(links[i]["radius"]));
      }
      model.links.push_back({radius});
    }
  }
  return model;
}

void RequireSixJoints(const RobotModel& model) {
  if (model.num_joints() != 6) {
    throw InputError(model.source + ": joints: expected 6 revolute joints (a 6R arm), found " +
                     std::to_string(model.num_joints()));
  }
}

}  // namespace workcell::hpa
