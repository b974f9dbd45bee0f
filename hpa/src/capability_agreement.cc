#include "capability_agreement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/hpa/capability_map.h"
#include "workcell/robot/inverse_kinematics.h"
#include "workcell/robot/kinematics.h"

namespace workcell::hpa {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Whether joint 1 reaches angle q1 (rad) by some copy q1 + 2 pi k within its limits.
bool Joint1Reaches(const robot::RobotModel& model, double q1) {
  const double lo = model.joints[0].q_min;
  const double hi = model.joints[0].q_max;
  const double k = std::ceil((lo - q1) / (2.0 * kPi));
  return q1 + 2.0 * kPi * k <= hi + 1e-12;
}

// A unit vector perpendicular to unit `a`, the first of the pair completing it to a frame.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& a) {
  const Eigen::Vector3d helper =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return a.cross(helper).normalized();
}

}  // namespace

bool AgreementOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (points < 1 || points > 10'000'000) {
    return fail("points: expected 1 to 10000000, found " + std::to_string(points));
  }
  if (!(max_turn >= 0.0 && max_turn <= kPi)) {
    return fail("max_turn: expected an angle in [0, pi] rad, found " + FormatNumber(max_turn));
  }
  if (!(tilt >= 0.0 && tilt < 0.5 * kPi)) {
    return fail("tilt: expected an angle in [0, pi/2) rad, found " + FormatNumber(tilt));
  }
  if (!(threshold > 0.0 && threshold < 1.0)) {
    return fail("threshold: expected a fraction of index_max in (0, 1), found " +
                FormatNumber(threshold));
  }
  if (rings < 0 || rings > 16 || ring_directions < 1 || ring_directions > 64 || spins < 1 ||
      spins > 360) {
    return fail("rings, ring_directions, spins: expected 0-16, 1-64 and 1-360, found " +
                std::to_string(rings) + ", " + std::to_string(ring_directions) + ", " +
                std::to_string(spins));
  }
  return true;
}

double AgreementReport::agreement() const {
  return points == 0 ? 1.0 : static_cast<double>(both_pass + both_fail) / points;
}

std::string AgreementReport::BriefReport() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "%d points: %.1f %% agree (%d pass, %d fail); map only %d, inverse kinematics "
                "only %d (%d of them within 10 %% of h)",
                points, 100.0 * agreement(), both_pass, both_fail, map_only, ik_only,
                near_threshold);
  return line;
}

AgreementReport CompareMapWithIk(const robot::RobotModel& model, const HpaResult& result,
                                 const AgreementOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("map agreement: " + error);
  if (!result.capability.has_value()) {
    throw InputError("map agreement: the HPA result holds no capability map (map_bins 0)");
  }
  const CapabilityMap& map = *result.capability;
  const ConeBins cone(map.bins(), options.tilt, options.rule);
  AgreementReport report;
  report.h = options.threshold * result.index_max;
  const Eigen::Isometry3d X_HB = result.X_BH.inverse();
  const Eigen::Matrix3d R_BH = result.X_BH.linear();

  robot::IkOptions ik_options;
  ik_options.index = result.options.index;
  ik_options.enumerate_turns = false;  // 2 pi copies have the same index
  robot::IkData ik(model);
  robot::KinematicsData kinematics;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;

  // The cone's test axes about +z (the axis, then the rings), turned onto each required axis.
  std::vector<Eigen::Vector3d> cone_axes = {Eigen::Vector3d::UnitZ()};
  if (options.tilt > 0.0) {
    for (int k = 1; k <= options.rings; ++k) {
      const double t = options.tilt * k / options.rings;
      for (int d = 0; d < options.ring_directions; ++d) {
        const double phi = 2.0 * kPi * d / options.ring_directions;
        cone_axes.emplace_back(std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi),
                               std::cos(t));
      }
    }
  }

  for (int n = 0; n < options.points; ++n) {
    robot::JointVector q(model.num_joints());
    for (int i = 0; i < model.num_joints(); ++i) {
      q[i] = model.joints[i].q_min + unit(rng) * (model.joints[i].q_max - model.joints[i].q_min);
    }
    robot::ForwardKinematics(model, q, &kinematics);
    const Eigen::Vector3d p_B = kinematics.X_BT.translation();
    const Eigen::Vector3d a0_H = X_HB.linear() * kinematics.X_BT.linear().col(2);
    // The required axis: a0 turned by up to max_turn about a random perpendicular.
    Eigen::Vector3d random(normal(rng), normal(rng), normal(rng));
    Eigen::Vector3d u = random - random.dot(a0_H) * a0_H;
    u = u.norm() > 1e-9 ? u.normalized() : Perpendicular(a0_H);
    const double turn = unit(rng) * options.max_turn;
    const Eigen::Vector3d a_H = (std::cos(turn) * a0_H + std::sin(turn) * u).normalized();
    const Eigen::Vector3d p_H = X_HB * p_B;

    // The map: the halves joint 1 turns to the point's azimuth.
    const double phi = std::atan2(p_H.y(), p_H.x());
    const double sense = result.joint1_sense;
    double map_value = -std::numeric_limits<double>::infinity();
    if (Joint1Reaches(model, sense * phi)) {
      map_value = std::max(map_value, CapabilityAt(map, cone, Half::kFront, p_H, a_H));
    }
    if (Joint1Reaches(model, sense * (phi + kPi))) {
      map_value = std::max(map_value, CapabilityAt(map, cone, Half::kBack, p_H, a_H));
    }
    const bool map_pass = map_value >= report.h;

    // Inverse kinematics over the cone's axes and the spins; stopped at the first pass when
    // the map passes too (an agreement), else run through for the largest index.
    const Eigen::Vector3d x_H = Perpendicular(a_H);
    Eigen::Matrix3d R_HA;  // the required axis's frame: z = a
    R_HA.col(0) = x_H;
    R_HA.col(1) = a_H.cross(x_H);
    R_HA.col(2) = a_H;
    double ik_best = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& c : cone_axes) {
      const Eigen::Vector3d d_H = R_HA * c;
      const Eigen::Vector3d dx_H = Perpendicular(d_H);
      Eigen::Matrix3d R_HD;
      R_HD.col(0) = dx_H;
      R_HD.col(1) = d_H.cross(dx_H);
      R_HD.col(2) = d_H;
      for (int s = 0; s < options.spins; ++s) {
        Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();
        X_BT.linear() = R_BH * R_HD *
                        Eigen::AngleAxisd(2.0 * kPi * s / options.spins, Eigen::Vector3d::UnitZ())
                            .toRotationMatrix();
        X_BT.translation() = p_B;
        robot::SolveIk(model, X_BT, ik_options, &ik);
        ++report.ik_solves;
        for (int k = 0; k < ik.num_solutions; ++k)
          ik_best = std::max(ik_best, ik.solutions[k].index);
        if (map_pass && ik_best >= report.h) break;
      }
      if (map_pass && ik_best >= report.h) break;
    }
    const bool ik_pass = ik_best >= report.h;

    ++report.points;
    if (map_pass && ik_pass) ++report.both_pass;
    if (!map_pass && !ik_pass) ++report.both_fail;
    if (map_pass && !ik_pass) ++report.map_only;
    if (!map_pass && ik_pass) ++report.ik_only;
    if (map_pass != ik_pass && std::abs(ik_best - report.h) <= 0.1 * report.h) {
      ++report.near_threshold;
    }
  }
  return report;
}

}  // namespace workcell::hpa
