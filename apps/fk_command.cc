#include <cmath>
#include <iostream>
#include <numbers>

#include "cli.h"
#include "commands.h"
#include "model_options.h"
#include "workcell/common/input_error.h"
#include "workcell/io/reports.h"
#include "workcell/robot/kinematics.h"
#include "workcell/robot/performance_index.h"
#include "workcell/robot/pose.h"
#include "workcell/io/model_file.h"

namespace workcell::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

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
  const robot::RobotModel model =
      io::LoadRobotModel(input, ModelLoadOptionsFrom(a, "fk"));
  robot::RequireSixJoints(model);
  const std::vector<double> values = a.GetDoubleList("joints", {});
  if (static_cast<int>(values.size()) != model.num_joints()) {
    throw InputError("workcell fk: --joints: expected " + std::to_string(model.num_joints()) +
                     " values for " + model.source + ", found " + std::to_string(values.size()));
  }
  const double scale = a.has("deg") ? kDeg : 1.0;
  robot::JointVector q(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    q[i] = scale * values[i];
    const robot::RevoluteJoint& joint = model.joints[i];
    if (q[i] < joint.q_min - 1e-12 || q[i] > joint.q_max + 1e-12) {
      std::cerr << "workcell fk: warning: joint " << i + 1 << " (" << joint.name << ") at "
                << values[i] << (a.has("deg") ? " deg" : " rad") << " is outside its limits ["
                << joint.q_min / scale << ", " << joint.q_max / scale << "]\n";
    }
  }
  robot::KinematicsData data;
  robot::ForwardKinematics(model, q, &data);
  robot::Jacobian J;
  robot::GeometricJacobian(model, data, &J);

  std::cout << io::FkJson(model.name, data.X_BT, J, robot::ComputeIndices(J));
  return 0;
}

}  // namespace workcell::cli
