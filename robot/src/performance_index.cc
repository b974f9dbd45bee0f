#include "workcell/robot/performance_index.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

namespace workcell::robot {

std::string_view ToString(PerformanceIndex index) {
  switch (index) {
    case PerformanceIndex::kYoshikawa:
      return "yoshikawa";
    case PerformanceIndex::kInverseCondition:
      return "inverse_condition";
    case PerformanceIndex::kMinSingular:
      return "min_singular";
  }
  return "unknown";
}

std::optional<PerformanceIndex> PerformanceIndexFromString(std::string_view name) {
  for (PerformanceIndex index : {PerformanceIndex::kYoshikawa, PerformanceIndex::kInverseCondition,
                                 PerformanceIndex::kMinSingular}) {
    if (ToString(index) == name) return index;
  }
  return std::nullopt;
}

Indices ComputeIndices(const Jacobian& J) {
  Indices out;
  if (J.cols() == 0) return out;
  const Eigen::JacobiSVD<Jacobian> svd(J);
  const auto& sigma = svd.singularValues();  // descending
  const double s_max = sigma(0);
  // Rank of J is at most min(6, n); with n < 6 the 6 x 6 matrix J J^T is singular.
  const double s_min = J.cols() >= 6 ? sigma(5) : 0.0;
  double product = 1.0;
  for (int k = 0; k < sigma.size(); ++k) product *= sigma(k);
  out.yoshikawa = J.cols() >= 6 ? product : 0.0;  // sqrt(det(J J^T)) = prod sigma_k
  out.inverse_condition = s_max > 0.0 ? s_min / s_max : 0.0;
  out.min_singular = s_min;
  return out;
}

double EvaluateIndex(PerformanceIndex index, const Jacobian& J) {
  if (index == PerformanceIndex::kYoshikawa && J.cols() == 6) {
    const Eigen::Matrix<double, 6, 6> square = J;
    return std::abs(square.partialPivLu().determinant());  // Eq. 2
  }
  const Indices all = ComputeIndices(J);
  switch (index) {
    case PerformanceIndex::kYoshikawa:
      return all.yoshikawa;
    case PerformanceIndex::kInverseCondition:
      return all.inverse_condition;
    case PerformanceIndex::kMinSingular:
      return all.min_singular;
  }
  return 0.0;
}

}  // namespace workcell::robot
