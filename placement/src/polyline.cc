#include "workcell/placement/polyline.h"

#include <algorithm>
#include <cmath>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/common/precondition.h"

namespace workcell::placement {

namespace {

// Densify's subdivision, emitting f(i, j, k) for segment i's point j of k (j = 0: vertex i); the
// axes follow the very same subdivision as the points.
template <typename Emit>
void Subdivide(const Polyline& polyline, double max_spacing, Emit&& emit) {
  WORKCELL_CHECK(max_spacing > 0.0 && std::isfinite(max_spacing));
  const std::vector<Eigen::Vector3d>& p = polyline.points_P;
  const std::size_t n = p.size();
  if (n < 2) {
    for (std::size_t i = 0; i < n; ++i) emit(i, 0, 1);
    return;
  }
  // Guards the allocation below against a spacing far too small for the path.
  constexpr double kMaxPointsPerSegment = 1e7;
  const std::size_t segments = polyline.closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::Vector3d& a = p[i];
    const Eigen::Vector3d& b = p[(i + 1) % n];
    const double pieces = std::ceil((b - a).norm() / max_spacing);
    if (!std::isfinite(pieces) || pieces > kMaxPointsPerSegment) {
      throw InputError(polyline.name + ": segment " + std::to_string(i + 1) + " is " +
                       FormatNumber((b - a).norm()) +
                       " m long: more than 10000000 points at a spacing of " +
                       FormatNumber(max_spacing) + " m");
    }
    const auto k = static_cast<std::size_t>(std::max(pieces, 1.0));
    for (std::size_t j = 0; j < k; ++j) emit(i, j, k);
  }
  if (!polyline.closed) emit(n - 1, 0, 1);
}

}  // namespace

std::vector<Eigen::Vector3d> Densify(const Polyline& polyline, double max_spacing) {
  const std::vector<Eigen::Vector3d>& p = polyline.points_P;
  std::vector<Eigen::Vector3d> out;
  Subdivide(polyline, max_spacing, [&](std::size_t i, std::size_t j, std::size_t k) {
    if (j == 0) {
      out.push_back(p[i]);
      return;
    }
    const Eigen::Vector3d& a = p[i];
    const Eigen::Vector3d& b = p[(i + 1) % p.size()];
    out.push_back(a + (b - a) * (static_cast<double>(j) / static_cast<double>(k)));
  });
  return out;
}

std::size_t DensifiedSize(const Polyline& polyline, double max_spacing) {
  std::size_t n = 0;
  Subdivide(polyline, max_spacing, [&](std::size_t, std::size_t, std::size_t) { ++n; });
  return n;
}

std::vector<Eigen::Vector3d> DensifyAxes(const Polyline& polyline, double max_spacing) {
  const std::vector<Eigen::Vector3d>& a = polyline.axes_P;
  if (a.empty()) return {};
  WORKCELL_CHECK(a.size() == polyline.points_P.size());
  std::vector<Eigen::Vector3d> out;
  Subdivide(polyline, max_spacing, [&](std::size_t i, std::size_t j, std::size_t k) {
    if (j == 0) {
      out.push_back(a[i]);
      return;
    }
    const double t = static_cast<double>(j) / static_cast<double>(k);
    const Eigen::Vector3d v = (1.0 - t) * a[i] + t * a[(i + 1) % a.size()];
    // Opposite axes have no mean direction: keep the nearer vertex's.
    const double norm = v.norm();
    out.push_back(norm > 1e-9 ? Eigen::Vector3d(v / norm)
                              : (t < 0.5 ? a[i] : a[(i + 1) % a.size()]));
  });
  return out;
}

}  // namespace workcell::placement
