// The only file of hpa/ that reads YAML (through workcell::io): model files are read here and
// converted to SI. URDF files go to urdf_file.cc.
#include "workcell/io/model_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <initializer_list>
#include <string>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "input_limits.h"
#include "yaml_reader.h"
#include "workcell/robot/kinematics.h"
#include "workcell/robot/pose.h"
#include "workcell/io/urdf_file.h"

namespace workcell::io {
namespace {

using io::YamlReader;

std::string LowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool IsUrdfPath(const std::string& path) {
  return LowerExtension(path) == ".urdf";
}

// What a model file may say: bounds on finite-but-absurd values (the limits in docs/commands.md).
constexpr double kMaxLinkLength = kMaxRobotLength;  // m, per DH length and tool offset
constexpr double kMaxJointAngle = 20 * std::numbers::pi;  // rad: 10 turns

robot::RobotModel LoadYamlModel(const std::string& path) {
  const YamlReader in(path, "model file");
  const YAML::Node& root = in.root();
  if (!root.IsMap()) {
    throw InputError(path + ": expected a mapping with keys name, units, convention, joints, " +
                     "found " + YamlReader::Found(root));
  }
  in.RequireMap(root, "",
                {"name", "units", "convention", "joints", "flange", "tool", "links"});
  const io::Units units = in.ReadUnits(root);
  const double length = units.length;
  const double angle = units.angle;

  const std::string convention_name =
      in.Text(in.Required(root, "convention", "convention"), "convention");
  robot::DhConvention convention;
  if (convention_name == "modified_dh") {
    convention = robot::DhConvention::kModified;
  } else if (convention_name == "standard_dh") {
    convention = robot::DhConvention::kStandard;
  } else {
    in.Fail(root["convention"], "convention",
            "expected modified_dh or standard_dh, found '" + convention_name + "'");
  }

  const YAML::Node joints = in.Required(root, "joints", "joints");
  if (!joints.IsSequence() || joints.size() == 0) {
    in.Fail(joints, "joints", "expected a non-empty list of joint rows, found " +
                                  YamlReader::Found(joints));
  }
  if (joints.size() > static_cast<std::size_t>(robot::kMaxJoints)) {
    in.Fail(joints, "joints", "expected at most " + std::to_string(robot::kMaxJoints) +
                                  " joint rows, found " + std::to_string(joints.size()));
  }
  // A length beyond any industrial arm is almost always a model in millimetres read as metres.
  const auto link_length = [&](const YAML::Node& node, const std::string& key) {
    const double value = length * in.Number(node, key);
    if (std::abs(value) > kMaxLinkLength) {
      in.Fail(node, key, "expected a length within " + FormatNumber(kMaxLinkLength) +
                             " m, found " + FormatNumber(value) + " m" +
                             (root["units"].IsDefined()
                                  ? std::string()
                                  : " (the file gives no units: a model in millimetres needs "
                                    "`units: {length: mm}`)"));
    }
    return value;
  };
  const auto joint_limit = [&](const YAML::Node& node, const std::string& key) {
    const double value = angle * in.Number(node, key);
    if (std::abs(value) > kMaxJointAngle) {
      in.Fail(node, key, "expected a joint limit within 10 turns (" +
                             FormatNumber(kMaxJointAngle / angle) + " in the file's unit), found " +
                             node.Scalar());
    }
    return value;
  };
  std::vector<robot::DhRow> rows;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string key = "joints[" + std::to_string(i) + "]";
    const YAML::Node j = joints[i];
    in.RequireMap(j, key, {"a", "alpha", "d", "offset", "min", "max"});
    robot::DhRow row;
    row.a = link_length(in.Required(j, "a", key + ".a"), key + ".a");
    row.alpha = angle * in.Number(in.Required(j, "alpha", key + ".alpha"), key + ".alpha");
    row.d = link_length(in.Required(j, "d", key + ".d"), key + ".d");
    if (j["offset"].IsDefined()) row.offset = angle * in.Number(j["offset"], key + ".offset");
    row.q_min = joint_limit(in.Required(j, "min", key + ".min"), key + ".min");
    row.q_max = joint_limit(in.Required(j, "max", key + ".max"), key + ".max");
    if (row.q_min > row.q_max) {
      in.Fail(j, key, "expected min <= max, found min " + j["min"].Scalar() + " > max " +
                          j["max"].Scalar());
    }
    rows.push_back(row);
  }

  robot::RobotModel model = robot::CompileDh(rows, convention);
  model.source = path;
  model.format = convention_name;
  model.name = root["name"].IsDefined() ? in.Text(root["name"], "name")
                                        : std::filesystem::path(path).stem().string();

  // flange: the last DH frame n -> the mechanical flange F (ISO 9787: z out of the face); a
  // standard DH table's frame n already lies d_n, a_n beyond the last joint's frame N;
  // tool: F -> the reference point T. Both {xyz, rpy} in the file's units.
  const auto read_pose = [&](const YAML::Node& node, const std::string& key,
                             const std::string& from) {
    in.RequireMap(node, key, {"xyz", "rpy"});
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    if (node["xyz"].IsDefined()) xyz = in.Vector3(node["xyz"], key + ".xyz", length);
    if (xyz.norm() > kMaxLinkLength) {
      in.Fail(node["xyz"], key + ".xyz",
              "expected a " + key + " within " + FormatNumber(kMaxLinkLength) + " m of " + from +
                  ", found " + FormatNumber(xyz.norm()) + " m");
    }
    if (node["rpy"].IsDefined()) rpy = in.Vector3(node["rpy"], key + ".rpy", angle);
    return robot::PoseFromXyzRpy(xyz, rpy);
  };
  if (const YAML::Node flange = root["flange"]; flange.IsDefined()) {
    model.X_NF = model.X_NF * read_pose(flange, "flange", "the last DH frame");
  }
  if (const YAML::Node tool = root["tool"]; tool.IsDefined()) {
    model.X_FT = read_pose(tool, "tool", "the flange");
  }

  if (const YAML::Node links = root["links"]; links.IsDefined()) {
    if (!links.IsSequence() || links.size() != joints.size()) {
      in.Fail(links, "links",
              "expected a list of " + std::to_string(joints.size()) +
                  " capsules (one per moving link), found " +
                  (links.IsSequence() ? "a list of " + std::to_string(links.size())
                                      : YamlReader::Found(links)));
    }
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::string key = "links[" + std::to_string(i) + "]";
      in.RequireMap(links[i], key, {"radius"});
      const double radius =
          length * in.Number(in.Required(links[i], "radius", key + ".radius"), key + ".radius");
      if (radius <= 0.0) {
        in.Fail(links[i]["radius"], key + ".radius",
                "expected a radius > 0, found " + YamlReader::Found(links[i]["radius"]));
      }
      model.links.push_back({radius});
    }
  }
  return model;
}

}  // namespace

robot::RobotModel LoadRobotModel(const std::string& path, const ModelLoadOptions& options) {
  if (IsUrdfPath(path)) return LoadUrdfModel(path, options);
  if (LowerExtension(path) == ".xacro") {
    const std::string stem = std::filesystem::path(path).stem().string();
    const std::string urdf = stem.size() > 5 && LowerExtension(stem) == ".urdf" ? stem : stem + ".urdf";
    throw InputError(path + ": xacro is not supported: expand it with `xacro " + path + " > " +
                     urdf + "` and give the .urdf");
  }
  if (!options.base_link.empty() || !options.tip_link.empty()) {
    const std::string given =
        options.base_link.empty() ? "tip link " + options.tip_link : "base link " + options.base_link;
    throw InputError(path + ": " + given +
                     ": base and tip links apply to URDF models (.urdf) only; a DH model file's "
                     "chain is its joint table");
  }
  return LoadYamlModel(path);
}

}  // namespace workcell::io
