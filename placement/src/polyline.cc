#include "workcell/placement/polyline.h"

#include <algorithm>
#include <cmath>

#include "workcell/common/check.h"
#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"

namespace workcell::placement {

std::vector<Eigen::Vector3d> Densify(const Polyline& polyline, double max_spacing) {
  WORKCELL_CHECK(max_spacing > 0.0 && std::isfinite(max_spacing));
  const std::vector<Eigen::Vector3d>& p = polyline.points_P;
  const std::size_t n = p.size();
  if (n < 2) return p;
  // Guards the allocation below against a spacing far too small for the path.
  constexpr double kMaxPointsPerSegment = 1e7;
  const std::size_t segments = polyline.closed ? n : n - 1;
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::Vector3d& a = p[i];
    const Eigen::Vector3d& b = p[(i + 1) % n];
    const double pieces = std::ceil((b - a).norm() / max_spacing);
    if (!std::isfinite(pieces) || pieces > kMaxPointsPerSegment) {
      throw InputError(polyline.name + ": segment " + std::to_string(i + 1) + " is " +
                       FormatNumber((b - a).norm()) + " m long: more than 10000000 points at a spacing of " +
                       FormatNumber(max_spacing) + " m");
    }
    const auto k = static_cast<std::size_t>(std::max(pieces, 1.0));
    out.push_back(a);
    for (std::size_t j = 1; j < k; ++j) {
      out.push_back(a + (b - a) * (static_cast<double>(j) / static_cast<double>(k)));
    }
  }
  if (!polyline.closed) out.push_back(p.back());
  return out;
}

}  // namespace workcell::placement
