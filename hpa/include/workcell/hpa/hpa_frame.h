#pragma once

#include <Eigen/Geometry>

#include "workcell/hpa/robot_model.h"

namespace workcell::hpa {

/// The HPA frame H of a robot, in its base frame B: origin on joint 1's axis (the point nearest
/// B's origin), z along joint 1's axis, x towards the arm at q1 = 0 (the direction from the axis
/// to joint 2's origin, else B's x made orthogonal to z). The HPA's (r, z) plane is H's x-z
/// half-plane and joint 1 turns it by +q1 about H's z. For DH models, and for URDFs whose joint 1
/// turns about B's +z through B's origin, H = B (identity); a KUKA's joint 1 about -z gives H
/// turned half a turn about x.
Eigen::Isometry3d HpaFrame(const RobotModel& model);

}  // namespace workcell::hpa
