#pragma once
// The lost directions of one constraint set, in words: the span of the wrenches the lost combinations
// put on that set's link ("linear y, linear z, angular x" when coordinate axes span it).

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/SVD>

// products.hpp first: hybrid_dynamics.hpp uses dot/crossDual without including it (reported).
#include "vereshchagin/spatial/products.hpp"
#include "vereshchagin/diagnostics/singularity_report.hpp"

namespace vereshchagin::cli {

/// Orthonormal basis (6 × k) of the span of the lost wrenches on constraint set `set`.
inline Matrix6X<double> lostWrenchBasis(const SingularityReport<double>& report, int set) {
  int count = 0;
  for (const auto& d : report.lost_directions) count += d.constraint == set ? 1 : 0;
  Matrix6X<double> wrenches(6, count);
  int j = 0;
  for (const auto& d : report.lost_directions)
    if (d.constraint == set) wrenches.col(j++) = d.wrench.toVector();
  if (count == 0) return Matrix6X<double>(6, 0);
  const Eigen::JacobiSVD<MatrixX<double>> svd(wrenches, Eigen::ComputeThinU);
  const auto& sigma = svd.singularValues();
  int rank = 0;
  for (Eigen::Index k = 0; k < sigma.size(); ++k) rank += sigma[k] > 1e-9 * sigma[0] ? 1 : 0;
  return svd.matrixU().leftCols(rank);
}

/// The basis in words, or the vectors themselves ("[0.707 0 0.707 0 0 0]") when no axes span it.
inline std::string basisInWords(const Matrix6X<double>& basis, bool* axis_aligned = nullptr) {
  const std::string words = subspaceInWords(basis);
  if (axis_aligned != nullptr) *axis_aligned = !words.empty();
  if (!words.empty()) return words;
  std::string vectors;
  char buffer[32];
  for (Eigen::Index j = 0; j < basis.cols(); ++j) {
    // Sign convention for display: the largest entry positive.
    Eigen::Index largest = 0;
    basis.col(j).cwiseAbs().maxCoeff(&largest);
    const double sign = basis(largest, j) < 0 ? -1.0 : 1.0;
    vectors += j ? " " : "";
    vectors += "[";
    for (Eigen::Index k = 0; k < 6; ++k) {
      const double x = sign * basis(k, j);
      std::snprintf(buffer, sizeof buffer, "%s%.3g", k ? " " : "", std::abs(x) < 5e-4 ? 0.0 : x);
      vectors += buffer;
    }
    vectors += "]";
  }
  return vectors;
}

}  // namespace vereshchagin::cli
