#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "workcell/robot/kinematics.h"

namespace workcell::robot {

/// The kinematic performance indices a Jacobian is rated by (Section 1 and Eq. 1-2).
enum class PerformanceIndex {
  kYoshikawa,         ///< w = sqrt(det(J J^T)); |det J| for a 6R arm (Eq. 1-2). m^3 for 6R.
  kInverseCondition,  ///< sigma_min / sigma_max, in [0, 1]; mixes units, as the literature does.
  kMinSingular,       ///< sigma_min, the smallest singular value of J.
};

/// "yoshikawa", "inverse_condition", "min_singular".
std::string_view ToString(PerformanceIndex index);
/// Inverse of ToString; std::nullopt for an unknown name.
std::optional<PerformanceIndex> PerformanceIndexFromString(std::string_view name);

/// All three indices of one Jacobian.
struct Indices {
  double yoshikawa = 0.0;
  double inverse_condition = 0.0;
  double min_singular = 0.0;
};

/// Every index of J, from one singular value decomposition (Yoshikawa = product of the
/// singular values when J has at least 6 columns, else 0).
Indices ComputeIndices(const Jacobian& J);

/// One index of J. Yoshikawa of a 6 x 6 J is |det J| from an LU factorisation (Eq. 2).
double EvaluateIndex(PerformanceIndex index, const Jacobian& J);

}  // namespace workcell::robot
