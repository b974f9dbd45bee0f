#pragma once

#include <Eigen/Core>
#include <vector>

namespace workcell::hpa {

/// Signed area of a closed polygon (shoelace formula), positive when counter-clockwise.
double SignedArea(const std::vector<Eigen::Vector2d>& polygon);

/// Whether p lies inside the closed polygon (even-odd rule; points on an edge may go either way).
bool Contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace workcell::hpa
