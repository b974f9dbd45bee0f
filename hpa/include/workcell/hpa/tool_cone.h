#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace workcell::hpa {

/// A process orientation for the HPA: the tool's z axis (the torch, nozzle or spindle axis, the
/// TCP frame's z) must lie within `tilt` of `axis_H`. The cone is about H's z axis (joint 1's
/// axis, up or down), so whether a sample's tool axis lies in it does not change with joint 1,
/// and the process HPA is again an (r, z) profile that revolves. A cone about any other axis
/// turns with joint 1: that needs a map per direction, not one profile.
struct ToolCone {
  /// The cone's axis in H, a unit vector along +z or -z of H. Default: straight down.
  Eigen::Vector3d axis_H = -Eigen::Vector3d::UnitZ();
  /// Half-angle of the cone (rad), in [0, pi/2). 0: the axis exactly.
  double tilt = 0.0;

  /// True when axis_H is finite, of unit length within 1e-9 and along H's z axis (within
  /// 1e-9 in its x, y components), and tilt is in [0, pi/2); otherwise false with a message
  /// naming the key (`tool_axis`, `tilt`), what was expected and what was found (angles in deg),
  /// the key alone in *key and the rest of the message in *detail (each when not null).
  bool IsValid(std::string* error, std::string* key = nullptr, std::string* detail = nullptr) const;
};

/// How the process HPA draws samples whose tool axis lies in the cone.
enum class ConeSampling {
  /// Joints 2, 3 and 6 as the paper's Eq. 4, the tool axis uniform (by area) on the cone's cap
  /// and joints 4 and 5 solved for it (one of the two wrist solutions by a fair coin, the other
  /// when that one is beyond the limits); a sample with neither within them is dropped. Every
  /// configuration with the
  /// axis in the cone has positive density (except a null set at the wrist singularity), so each
  /// cell's largest index converges to the same value as under rejection, from far fewer
  /// samples; the sample counts per cell follow another measure (uniform on the cap rather than
  /// in joints 4 and 5) and are not comparable with rejection's.
  kConditioned,
  /// The paper's samples, kept when their tool axis lies in the cone: exact in measure, but a
  /// cone of half-angle t keeps about (1 - cos t) / 2 of them, and none for t = 0.
  kRejection,
};
std::string_view ToString(ConeSampling sampling);  ///< "conditioned" | "rejection"
std::optional<ConeSampling> ConeSamplingFromString(std::string_view s);  ///< inverse

/// cos(tilt) less this is still in the cone: the rounding of a conditioned sample's axis.
inline constexpr double kConeCosTolerance = 1e-12;

/// Whether a tool axis z_T (unit, in H) lies in the cone.
inline bool InCone(const ToolCone& cone, const Eigen::Vector3d& z_T_H) {
  return cone.axis_H.dot(z_T_H) >= std::cos(cone.tilt) - kConeCosTolerance;
}

}  // namespace workcell::hpa
