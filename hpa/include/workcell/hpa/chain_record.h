#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "workcell/robot/robot_model.h"

namespace workcell::hpa {

/// One joint of a chain in a form that does not depend on how the model's frames were chosen:
/// its axis line in the base frame B at q = 0 (the product-of-exponentials screw), with the
/// axis's sign fixed so that a joint turning the other way with mirrored limits (the KUKA's A1,
/// A4, A6 in a DH table against its URDF) records the same.
struct ChainJointRecord {
  /// Unit axis in B at q = 0, its first component of magnitude > 1e-6 positive.
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();
  /// The point of the axis line nearest B's origin (m).
  Eigen::Vector3d point_B = Eigen::Vector3d::Zero();
  /// The joint's limits about axis_B (rad): the model's [q_min, q_max], or [-q_max, -q_min]
  /// when the model's axis points the other way.
  double q_min = 0.0;
  double q_max = 0.0;
};

/// What defines a robot's HPA besides the computation's settings, as hpa.json records it: where
/// the chain came from, the tool (reference point) and joint limits as compiled, and the
/// frame-independent record that a saved HPA is matched by (ChainHash).
struct ChainRecord {
  /// RobotModel::format: "modified_dh", "standard_dh" or "urdf" (empty: built in code).
  std::string format;
  /// URDF: the chain's base and tip links; empty for DH models.
  std::string base_link;
  std::string tip_link;
  /// The tool reference point T in the flange frame F (m), the model's X_FT.
  Eigen::Isometry3d X_FT = Eigen::Isometry3d::Identity();
  /// The joint limits used, as the model gives them: [q_min, q_max] per joint (rad).
  std::vector<Eigen::Vector2d> limits;
  /// The joints' axis lines at q = 0, base to flange.
  std::vector<ChainJointRecord> joints;
  /// The reference point's pose in B at q = 0 (m): with `joints`, X_BT(q) for every q.
  Eigen::Isometry3d X_BT0 = Eigen::Isometry3d::Identity();
  /// ChainHash(*this): "fnv1a64:" and 16 hex digits.
  std::string hash;
};

/// Lengths (m) and angles (rad) of ChainHash are rounded to this: far below any robot's
/// manufacturing tolerance, far above what separates a DH table and a URDF of one robot (the
/// KUKA KR 16-2's: positions 1e-16 m, limits 2e-13 rad, the flange's orientation 5e-12 rad, as
/// the URDF writes its numbers to 12 digits), so equal robots hash equal.
inline constexpr double kChainRounding = 1e-9;

/// The record of `model`: format, links, X_FT and limits as the model has them, joints and
/// X_BT0 from forward kinematics at q = 0, and the hash.
ChainRecord RecordChain(const robot::RobotModel& model);

/// FNV-1a (64 bit) of the canonical text of `joints` and X_BT0: every value rounded to
/// kChainRounding (fixed, 9 decimals, no negative zero), in B. Two chains with the same hash
/// have the same reference-point pose X_BT(q) over the same joint ranges, up to the rounding.
/// Format, links, X_FT and `limits` as given do not enter: a DH table and a URDF of one robot
/// hash equal.
std::string ChainHash(const ChainRecord& record);

/// What differs between two records' joints and X_BT0 beyond `tolerance` (m, rad), one line
/// each ("joint 2 axis: [0, 1, 0] here, [0, 0, 1] there"), `a` being "here"; empty when none.
std::vector<std::string> ChainDifferences(const ChainRecord& a, const ChainRecord& b,
                                          double tolerance = 2 * kChainRounding);

}  // namespace workcell::hpa
