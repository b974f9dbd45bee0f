#include <cmath>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "model_options.h"
#include "workcell/io/input_error.h"
#include "workcell/hpa/json_writer.h"
#include "workcell/hpa/kinematics.h"
#include "workcell/hpa/performance_index.h"
#include "workcell/hpa/pose.h"
#include "workcell/hpa/robot_model_loader.h"

namespace workcell::cli {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const std::vector<OptionSpec> kSpecs = WithModelOptions({
    {"joints", "q1,...,q6", "joint values, comma-separated (radians, or degrees with --deg)"},
    {"deg", "", "read --joints in degrees"},
});

}  // namespace

int RunFk(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << Usage(
        "workcell fk MODEL --joints q1,...,q6 [--deg] [--base LINK] [--tip LINK]\n"
        "                         [--package-path DIR]",
        "Prints, as JSON on stdout, the pose X_BT of the tool reference point in the "
        "base frame\n(xyz in m, rpy in deg), the 6x6 geometric Jacobian at that point "
        "(rows vx vy vz wx wy wz,\nSI units) and the performance indices. MODEL is a "
        "robot model file (models/*.yaml)\nor a URDF (.urdf): B is then the base "
        "link's frame and T the tip link's frame, the joints\nthe URDF's revolute "
        "joints from base to tip, in their own senses.",
        kSpecs);
    return 0;
  }
  const Arguments a("fk", kSpecs, args);
  const std::string& input = a.OnlyPositional("MODEL");
  if (!a.has("joints")) throw InputError("workcell fk: --joints: missing (expected q1,...,q6)");
  const hpa::RobotModel model =
      hpa::LoadRobotModel(input, ModelLoadOptionsFrom(a, "fk"));
  hpa::RequireSixJoints(model);
  const std::vector<double> values = a.GetDoubleList("joints", {});
  if (static_cast<int>(values.size()) != model.num_joints()) {
    throw InputError("workcell fk: --joints: expected " + std::to_string(model.num_joints()) +
                     " values for " + model.source + ", found " + std::to_string(values.size()));
  }
  const double scale = a.has("deg") ? kDeg : 1.0;
  hpa::JointVector q(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    q[i] = scale * values[i];
    const hpa::RevoluteJoint& joint = model.joints[i];
    if (q[i] < joint.q_min - 1e-12 || q[i] > joint.q_max + 1e-12) {
      std::cerr << "workcell fk: warning: joint " << i + 1 << " (" << joint.name << ") at "
                << values[i] << (a.has("deg") ? " deg" : " rad") << " is outside its limits ["
                << joint.q_min / scale << ", " << joint.q_max / scale << "]\n";
    }
  }
  hpa::KinematicsData data;
  hpa::ForwardKinematics(model, q, &data);
  hpa::Jacobian J;
  hpa::GeometricJacobian(model, data, &J);
  const hpa::Indices indices = hpa::ComputeIndices(J);
  const Eigen::Vector3d rpy = hpa::RpyFromRotation(data.X_BT.linear()) / kDeg;
  const Eigen::Vector3d xyz = data.X_BT.translation();

  JsonWriter json;
  json.BeginObject();
  json.Key("robot").String(model.name);
  json.Key("X_BT").BeginObject();
  json.Key("xyz").NumberRow({xyz.x(), xyz.y(), xyz.z()}, 9);
  json.Key("rpy").NumberRow({rpy.x(), rpy.y(), rpy.z()}, 9);
  json.EndObject();
  json.Key("jacobian").BeginArray();
  for (int r = 0; r < 6; ++r) {
    std::vector<double> row(J.cols());
    for (int c = 0; c < J.cols(); ++c) row[c] = J(r, c);
    json.NumberRow(row, 9);
  }
  json.EndArray();
  json.Key("indices").BeginObject();
  json.Key("yoshikawa").Number(indices.yoshikawa);
  json.Key("inverse_condition").Number(indices.inverse_condition);
  json.Key("min_singular").Number(indices.min_singular);
  json.EndObject();
  json.EndObject();
  std::cout << json.str();
  return 0;
}

}  // namespace workcell::cli
