// The only file of hpa/ that reads YAML (through workcell::io): model files are read here and
// converted to SI. URDF files go to urdf_file.cc.
#include "workcell/io/model_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <string>

#include "input_limits.h"
#include "urdf_file.h"
#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/robot/kinematics.h"
#include "workcell/robot/pose.h"
#include "yaml_reader.h"

namespace workcell::io {
namespace {

using io::YamlReader;

std::string LowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool IsUrdfPath(const std::string& path) { return LowerExtension(path) == ".urdf"; }

// What a model file may say: bounds on finite-but-absurd values (the limits in docs/commands.md).
constexpr double kMaxLinkLength = kMaxRobotLength;        // m, per DH length and tool offset
constexpr double kMaxJointAngle = 20 * std::numbers::pi;  // rad: 10 turns

// A DH model file, read key by key with the checks on its lengths, limits and poses.
class ModelReader {
 public:
  explicit ModelReader(const std::string& path) : path_(path), in_(path, "model file") {
    if (!root().IsMap()) {
      throw InputError(path + ": expected a mapping with keys name, units, convention, joints, " +
                       "found " + YamlReader::Found(root()));
    }
    in_.RequireMap(root(), "",
                   {"name", "units", "convention", "joints", "flange", "tool", "links"});
    units_ = in_.ReadUnits(root());
  }

  robot::RobotModel Read() const {
    std::string convention_name;
    const robot::DhConvention convention = Convention(&convention_name);
    const YAML::Node joints = Joints();
    robot::RobotModel model = robot::CompileDh(Rows(joints), convention);
    model.source = path_;
    model.format = convention_name;
    model.name = root()["name"].IsDefined() ? in_.Text(root()["name"], "name")
                                            : std::filesystem::path(path_).stem().string();
    // flange: the last DH frame n -> the mechanical flange F (ISO 9787: z out of the face); a
    // standard DH table's frame n already lies d_n, a_n beyond the last joint's frame N;
    // tool: F -> the reference point T. Both {xyz, rpy} in the file's units.
    if (const YAML::Node flange = root()["flange"]; flange.IsDefined()) {
      model.X_NF = model.X_NF * Pose(flange, "flange", "the last DH frame");
    }
    if (const YAML::Node tool = root()["tool"]; tool.IsDefined()) {
      model.X_FT = Pose(tool, "tool", "the flange");
    }
    if (const YAML::Node links = root()["links"]; links.IsDefined()) {
      model.links = Links(links, joints.size());
    }
    return model;
  }

 private:
  const YAML::Node& root() const { return in_.root(); }

  robot::DhConvention Convention(std::string* name) const {
    *name = in_.Text(in_.Required(root(), "convention", "convention"), "convention");
    if (*name == "modified_dh") return robot::DhConvention::kModified;
    if (*name != "standard_dh") {
      in_.Fail(root()["convention"], "convention",
               "expected modified_dh or standard_dh, found '" + *name + "'");
    }
    return robot::DhConvention::kStandard;
  }

  YAML::Node Joints() const {
    const YAML::Node joints = in_.Required(root(), "joints", "joints");
    if (!joints.IsSequence() || joints.size() == 0) {
      in_.Fail(joints, "joints",
               "expected a non-empty list of joint rows, found " + YamlReader::Found(joints));
    }
    if (joints.size() > static_cast<std::size_t>(robot::kMaxJoints)) {
      in_.Fail(joints, "joints",
               "expected at most " + std::to_string(robot::kMaxJoints) + " joint rows, found " +
                   std::to_string(joints.size()));
    }
    return joints;
  }

  std::vector<robot::DhRow> Rows(const YAML::Node& joints) const {
    std::vector<robot::DhRow> rows;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const std::string key = "joints[" + std::to_string(i) + "]";
      const YAML::Node j = joints[i];
      in_.RequireMap(j, key, {"a", "alpha", "d", "offset", "min", "max"});
      robot::DhRow row;
      row.a = LinkLength(in_.Required(j, "a", key + ".a"), key + ".a");
      row.alpha =
          units_.angle * in_.Number(in_.Required(j, "alpha", key + ".alpha"), key + ".alpha");
      row.d = LinkLength(in_.Required(j, "d", key + ".d"), key + ".d");
      if (j["offset"].IsDefined())
        row.offset = units_.angle * in_.Number(j["offset"], key + ".offset");
      row.q_min = JointLimit(in_.Required(j, "min", key + ".min"), key + ".min");
      row.q_max = JointLimit(in_.Required(j, "max", key + ".max"), key + ".max");
      if (row.q_min > row.q_max) {
        in_.Fail(
            j, key,
            "expected min <= max, found min " + j["min"].Scalar() + " > max " + j["max"].Scalar());
      }
      rows.push_back(row);
    }
    return rows;
  }

  // A length beyond any industrial arm is almost always a model in millimetres read as metres.
  double LinkLength(const YAML::Node& node, const std::string& key) const {
    const double value = units_.length * in_.Number(node, key);
    if (std::abs(value) > kMaxLinkLength) {
      in_.Fail(node, key,
               "expected a length within " + FormatNumber(kMaxLinkLength) + " m, found " +
                   FormatNumber(value) + " m" +
                   (root()["units"].IsDefined()
                        ? std::string()
                        : " (the file gives no units: a model in millimetres needs "
                          "`units: {length: mm}`)"));
    }
    return value;
  }

  double JointLimit(const YAML::Node& node, const std::string& key) const {
    const double value = units_.angle * in_.Number(node, key);
    if (std::abs(value) > kMaxJointAngle) {
      in_.Fail(node, key,
               "expected a joint limit within 10 turns (" +
                   FormatNumber(kMaxJointAngle / units_.angle) + " in the file's unit), found " +
                   node.Scalar());
    }
    return value;
  }

  Eigen::Isometry3d Pose(const YAML::Node& node, const std::string& key,
                         const std::string& from) const {
    in_.RequireMap(node, key, {"xyz", "rpy"});
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    if (node["xyz"].IsDefined()) xyz = in_.Vector3(node["xyz"], key + ".xyz", units_.length);
    if (xyz.norm() > kMaxLinkLength) {
      in_.Fail(node["xyz"], key + ".xyz",
               "expected a " + key + " within " + FormatNumber(kMaxLinkLength) + " m of " + from +
                   ", found " + FormatNumber(xyz.norm()) + " m");
    }
    if (node["rpy"].IsDefined()) rpy = in_.Vector3(node["rpy"], key + ".rpy", units_.angle);
    return robot::PoseFromXyzRpy(xyz, rpy);
  }

  std::vector<robot::LinkCapsule> Links(const YAML::Node& links, std::size_t joints) const {
    if (!links.IsSequence() || links.size() != joints) {
      in_.Fail(links, "links",
               "expected a list of " + std::to_string(joints) +
                   " capsules (one per moving link), found " +
                   (links.IsSequence() ? "a list of " + std::to_string(links.size())
                                       : YamlReader::Found(links)));
    }
    std::vector<robot::LinkCapsule> capsules;
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::string key = "links[" + std::to_string(i) + "]";
      in_.RequireMap(links[i], key, {"radius"});
      const double radius =
          units_.length *
          in_.Number(in_.Required(links[i], "radius", key + ".radius"), key + ".radius");
      if (radius <= 0.0) {
        in_.Fail(links[i]["radius"], key + ".radius",
                 "expected a radius > 0, found " + YamlReader::Found(links[i]["radius"]));
      }
      capsules.push_back({radius});
    }
    return capsules;
  }

  const std::string path_;
  const YamlReader in_;
  io::Units units_;
};

robot::RobotModel LoadYamlModel(const std::string& path) { return ModelReader(path).Read(); }

}  // namespace

robot::RobotModel LoadRobotModel(const std::string& path, const ModelLoadOptions& options) {
  if (IsUrdfPath(path)) return LoadUrdfModel(path, options);
  if (LowerExtension(path) == ".xacro") {
    const std::string stem = std::filesystem::path(path).stem().string();
    const std::string urdf =
        stem.size() > 5 && LowerExtension(stem) == ".urdf" ? stem : stem + ".urdf";
    throw InputError(path + ": xacro is not supported: expand it with `xacro " + path + " > " +
                     urdf + "` and give the .urdf");
  }
  if (!options.base_link.empty() || !options.tip_link.empty()) {
    const std::string given = options.base_link.empty() ? "tip link " + options.tip_link
                                                        : "base link " + options.base_link;
    throw InputError(path + ": " + given +
                     ": base and tip links apply to URDF models (.urdf) only; a DH model file's "
                     "chain is its joint table");
  }
  return LoadYamlModel(path);
}

}  // namespace workcell::io
