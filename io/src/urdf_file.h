#pragma once

#include <string>
#include <vector>

#include "workcell/io/model_file.h"
#include "workcell/robot/robot_model.h"

namespace workcell::io {

/// Reads a URDF file (urdfdom) into the single kinematic representation of robot_model.h:
/// - the chain is the path of joints from the base link (options.base_link, default the root
///   link) to the tip link (options.tip_link, default the leaf below the base reached through the
///   most revolute and continuous joints);
/// - each revolute or continuous joint becomes a RevoluteJoint: X_PJ is its <origin> composed
///   with those of the fixed joints before it, axis_J its unit <axis> (any direction), q_min and
///   q_max its <limit> lower and upper (radians), or [-pi, pi] for a continuous joint; fixed
///   joints after the last one fold into X_NF;
/// - B is the base link's frame, F the tip link's frame, X_FT identity; `name` is the robot's
///   name attribute, `source` the path;
/// - collision meshes (<collision><geometry><mesh>) become base_meshes (the base link's and those
///   of links fixed to it, poses in B) and link_meshes[i] (the links rigidly attached after
///   joint i, poses in joint i's rotated frame); box, cylinder and sphere collision shapes are
///   not carried. Mesh filenames are resolved by ResolveMeshUri.
/// @throws InputError naming the file and the joint or link, for: an unreadable file; text that
///         is not XML (with its line and column) or XML without a <robot> root; any error
///         urdfdom reports (its message, instead of urdfdom printing it); a revolute joint
///         without <limit> or, in the chain, without its lower or upper attribute; lower > upper;
///         a zero axis; an unknown base or tip link (listing some valid names); a tip not below
///         the base; two leaves tied for the default tip (naming them); no revolute joint in the
///         chain; a prismatic, floating or planar joint in the chain; more than kMaxJoints
///         joints; a collision mesh that cannot be resolved or does not exist (naming the link
///         and the URI).
robot::RobotModel LoadUrdfModel(const std::string& path, const ModelLoadOptions& options = {});

/// The visual meshes (<visual><geometry><mesh>) of the chain's moving bodies, grouped as
/// LoadUrdfModel groups the collision meshes into link_meshes: entry i those of the links
/// rigidly attached after joint i, poses in joint i's rotated frame. For the 3D export only:
/// a visual mesh whose URI does not resolve or whose file is absent is left out and named in
/// *missing (a robot described by collision meshes alone is no error).
/// @throws InputError as LoadUrdfModel does for the file and its chain.
std::vector<std::vector<robot::LinkMesh>> LoadUrdfVisualMeshes(const std::string& path,
                                                               const ModelLoadOptions& options,
                                                               std::vector<std::string>* missing);

}  // namespace workcell::io
