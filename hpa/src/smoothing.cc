#include "workcell/hpa/smoothing.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace workcell::hpa {

std::string_view ToString(LineFit fit) {
  return fit == LineFit::kTotalLeastSquares ? "tls" : "ols";
}

std::optional<LineFit> LineFitFromString(std::string_view s) {
  if (s == "tls") return LineFit::kTotalLeastSquares;
  if (s == "ols") return LineFit::kOrdinaryLeastSquares;
  return std::nullopt;
}

Line2 FitLine(const std::vector<Eigen::Vector2d>& points, LineFit fit) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double sxx = 0.0, sxz = 0.0, szz = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - mean;
    sxx += d.x() * d.x();
    sxz += d.x() * d.y();
    szz += d.y() * d.y();
  }
  Line2 line;
  line.point = mean;
  if (fit == LineFit::kOrdinaryLeastSquares) {
    // Eq. 15: b = Sxz / Sxx, a = z_mean - b x_mean; the line through the mean with slope b.
    // "No spread in x" is decided on the x values themselves: when they are all equal but their
    // mean is not representable, every x - x_mean is the same rounding residue, Sxx is tiny but
    // positive, and Sxz / Sxx is a ratio of rounding errors (any slope at all).
    const bool spread = std::any_of(points.begin(), points.end(), [&](const Eigen::Vector2d& p) {
      return p.x() != points.front().x();
    });
    line.direction = spread && sxx > 0.0 ? Eigen::Vector2d(1.0, sxz / sxx).normalized()
                                         : Eigen::Vector2d::UnitY();
    return line;
  }
  // Total least squares: the principal axis of the scatter matrix minimises the sum of squared
  // perpendicular distances, whatever the line's direction.
  Eigen::Matrix2d scatter;
  scatter << sxx, sxz, sxz, szz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  line.direction = eig.eigenvectors().col(1).normalized();  // largest eigenvalue
  if (sxx == 0.0 && szz == 0.0) line.direction = Eigen::Vector2d::UnitX();
  return line;
}

namespace {

Eigen::Vector2d Project(const Line2& line, const Eigen::Vector2d& p) {
  return line.point + line.direction * line.direction.dot(p - line.point);
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

SmoothedBoundary SmoothBoundary(const std::vector<Eigen::Vector2d>& boundary, int n_lists,
                                LineFit fit) {
  SmoothedBoundary out;
  const int n_b = static_cast<int>(boundary.size());
  if (n_b < 3 || n_lists < 1) {
    out.polygon = boundary;
    return out;
  }
  // Each list needs two points to define a line.
  const int n_l = std::max(1, std::min(n_lists, n_b / 2));
  out.lists = n_l;
  if (n_l < 3) {
    // Two lines (or one) cannot close a polygon: the boundary stays as it is.
    out.polygon = boundary;
    return out;
  }
  std::vector<int> begin(n_l + 1);
  for (int k = 0; k <= n_l; ++k) {
    begin[k] = static_cast<int>((static_cast<long long>(k) * n_b) / n_l);
  }
  std::vector<Line2> lines(n_l);
  std::vector<double> extent(n_l);
  std::vector<Eigen::Vector2d> list;
  for (int k = 0; k < n_l; ++k) {
    list.assign(boundary.begin() + begin[k], boundary.begin() + begin[k + 1]);
    lines[k] = FitLine(list, fit);
    extent[k] = (list.back() - list.front()).norm();
  }
  out.polygon.reserve(n_l);
  for (int k = 0; k < n_l; ++k) {
    const int next = (k + 1) % n_l;
    const Line2& a = lines[k];
    const Line2& b = lines[next];
    // Where the two lists meet: the last point of list k and the first of the next.
    const Eigen::Vector2d junction =
        0.5 * (boundary[begin[k + 1] - 1] + boundary[begin[next] % n_b]);
    const double denominator = Cross(a.direction, b.direction);
    bool guarded = std::abs(denominator) < 1e-6;
    Eigen::Vector2d vertex;
    if (!guarded) {
      const double s = Cross(b.point - a.point, b.direction) / denominator;
      vertex = a.point + s * a.direction;
      const double reach = extent[k] + extent[next];
      guarded = (vertex - junction).norm() > reach || !std::isfinite(vertex.x()) ||
                !std::isfinite(vertex.y());
    }
    if (guarded) {
      vertex = 0.5 * (Project(a, junction) + Project(b, junction));
      ++out.guarded;
    }
    out.polygon.push_back(vertex);
  }
  return out;
}

}  // namespace workcell::hpa
