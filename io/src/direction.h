#pragma once

// A direction given as three numbers (a tool axis in a scene or per CSV row): any finite,
// non-zero vector has one, however large or small its components.
#include <Eigen/Core>
#include <optional>

namespace workcell::io {

/// The unit vector along v, or nullopt when v is zero or not finite. v is scaled by its largest
/// component before it is normalised: [1e308, 0, 0] and [1e-200, 0, 0] are directions, whose
/// norm would overflow to infinity or underflow towards 0.
inline std::optional<Eigen::Vector3d> UnitDirection(const Eigen::Vector3d& v) {
  if (!v.allFinite()) return std::nullopt;
  const double largest = v.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) return std::nullopt;
  return Eigen::Vector3d((v / largest).normalized());
}

}  // namespace workcell::io
