#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

namespace workcell::hpa {

/// How each list of boundary points is fitted with a line (Section 2.5).
enum class LineFit {
  /// Orthogonal (total) least squares: the line through the centroid along the principal axis of
  /// the points' scatter. Well defined for any direction, vertical edges included. The default.
  kTotalLeastSquares,
  /// Eq. 15 as printed: z = b x + a by ordinary least squares of z on x. Degenerates where the
  /// boundary runs nearly vertically; an exactly vertical list (no spread in x) is taken as the
  /// vertical line through its mean, the only line Eq. 15 can tend to there.
  kOrdinaryLeastSquares,
};

std::string_view ToString(LineFit fit);                        ///< "tls" | "ols"
std::optional<LineFit> LineFitFromString(std::string_view s);  ///< inverse of ToString

/// A fitted line: a point on it and a unit direction.
struct Line2 {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

/// Fits one list of points (at least 2) by `fit`.
Line2 FitLine(const std::vector<Eigen::Vector2d>& points, LineFit fit);

/// The smoothed boundary and how it was made.
struct SmoothedBoundary {
  /// Closed polygon in (r, z), one vertex per list, last vertex not repeated.
  std::vector<Eigen::Vector2d> polygon;
  /// Lists actually used: n_lists, or fewer when the loop has fewer than 2 points per list.
  int lists = 0;
  /// Neighbour pairs whose intersection was replaced because the lines were nearly parallel
  /// or met far from where their lists join.
  int guarded = 0;
};

/// Section 2.5 on one closed boundary point array: N_B points split into N_l cyclic lists
/// (list k holds points floor(k N_B / N_l) .. floor((k+1) N_B / N_l) - 1, so N_B need not be
/// divisible by N_l), one regression line per list, and each line intersected with the next.
/// An intersection is replaced by the mean of the two lines' points nearest the junction of the
/// lists when the lines are within 1e-6 rad of parallel or the intersection lies farther from the
/// junction than the two lists' combined extent. With fewer than 2 points per list the number of
/// lists is reduced to N_B / 2; with fewer than 3 points the input is returned unchanged.
SmoothedBoundary SmoothBoundary(const std::vector<Eigen::Vector2d>& boundary, int n_lists,
                                LineFit fit);

}  // namespace workcell::hpa
