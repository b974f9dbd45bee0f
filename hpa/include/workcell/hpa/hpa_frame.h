#pragma once

#include <Eigen/Geometry>

#include "workcell/robot/robot_model.h"

namespace workcell::hpa {

/// The HPA frame H of a robot, in its base frame B: origin on joint 1's axis (the point nearest
/// B's origin), z along joint 1's axis, x towards the arm at q1 = 0 (the direction from the axis
/// to joint 2's origin, else B's x made orthogonal to z). The HPA's (r, z) plane is H's x-z
/// half-plane. When joint 1's axis lies on B's z axis, pointing up (DH models, most URDFs) or
/// down (the KUKA's joint 1 turns about -z), H = B: the HPA's (r, z) are B's own cylindrical
/// coordinates, and Joint1Sense says which way joint 1 turns them.
Eigen::Isometry3d HpaFrame(const robot::RobotModel& model);

/// +1 when joint 1 turns the arm by +q1 about H's z axis, -1 when by -q1 (joint 1's axis along
/// -z of H, as on the KUKA): the reachable azimuths are then [-q1_max, -q1_min].
int Joint1Sense(const robot::RobotModel& model);

}  // namespace workcell::hpa
