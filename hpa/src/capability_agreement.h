#pragma once

// How far the capability map's verdict agrees with inverse kinematics: on points the robot
// reaches and tool axes near (and far from) the ones it reaches them with, "the map says the
// index reaches h within the cone" against "some inverse-kinematics solution for an
// orientation in the cone reaches h".
#include <cstdint>
#include <string>

#include "workcell/hpa/hpa.h"
#include "workcell/robot/robot_model.h"

namespace workcell::hpa {

/// Settings of CompareMapWithIk (Ceres-style: documented defaults, IsValid).
struct AgreementOptions {
  /// Test points: X_BT of joint values drawn uniformly within the limits.
  int points = 2000;
  /// The required axis: the sampled tool axis turned by an angle uniform in [0, max_turn] (rad)
  /// about a random perpendicular direction, so that some axes are reachable and some are not.
  double max_turn = 0.7853981633974483;  // 45 deg
  /// The cone's half-angle (rad), as a process's tilt.
  double tilt = 0.17453292519943295;  // 10 deg
  /// h as a fraction of the result's index_max.
  double threshold = 0.5;
  /// The map's cone query (ConeRule): kTouch as `CapabilityAt`'s users bound, kCentre as
  /// place's search asks it.
  ConeRule rule = ConeRule::kTouch;
  /// Inverse kinematics tries the axis itself and `rings` rings of `ring_directions` axes at
  /// tilt k / rings (k = 1 .. rings), each at `spins` turns about the axis (the tool's free
  /// rotation): (1 + rings * ring_directions) * spins poses a point (tilt 0: spins).
  int rings = 2;
  int ring_directions = 8;
  int spins = 12;
  /// Seed of the test points (std::mt19937_64).
  std::uint64_t seed = 1;

  /// True when every value is usable; else false and a message naming the field.
  bool IsValid(std::string* error) const;
};

/// The counts of CompareMapWithIk (its Summary).
struct AgreementReport {
  int points = 0;
  int both_pass = 0;  ///< the map and inverse kinematics say the index reaches h
  int both_fail = 0;
  /// The map says yes, inverse kinematics no: the map's maximum is over a cell (tens of mm)
  /// and a direction bin (about 13 deg), wider than the point and the cone.
  int map_only = 0;
  /// Inverse kinematics says yes, the map no: no sample of the cell and bin reached h (too few
  /// samples for the map's entries), or the cone reaches past the bins' centres.
  int ik_only = 0;
  /// Of the disagreements, those whose inverse-kinematics index is within 10 % of h.
  int near_threshold = 0;
  std::int64_t ik_solves = 0;
  double h = 0.0;

  /// (both_pass + both_fail) / points; 1 for no point.
  double agreement() const;
  /// One line: points, agreement, the two kinds of disagreement.
  std::string BriefReport() const;
};

/// Compares `result`'s capability map (required) with inverse kinematics of `model` (the model
/// it was computed for) on options.points random points and axes. A half of the map is used at
/// a point's azimuth when joint 1's limits reach it as the revolved region takes them (the
/// front half at q1 = azimuth, the back half at q1 = azimuth + pi).
/// @throws InputError for invalid options or a result without a map.
AgreementReport CompareMapWithIk(const robot::RobotModel& model, const HpaResult& result,
                                 const AgreementOptions& options);

}  // namespace workcell::hpa
