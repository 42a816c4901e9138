#pragma once
// Spatial directions in words, for reports and messages: "linear z", "linear y, linear z, angular x",
// or the basis vectors when no coordinate axes span a subspace. (Allocates; not for the real-time loop.)

#include <cmath>
#include <cstdio>
#include <string>

#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

namespace detail {
inline const char* axisWord(int k) {
  static const char* const names[6] = {"linear x", "linear y", "linear z", "angular x", "angular y", "angular z"};
  return names[k];
}
}  // namespace detail

/// A direction in words when it is (up to sign and scale) a coordinate axis — "linear z" — else empty.
/// The zero vector is no direction: empty.
template <typename Scalar>
std::string axisName(const Vector6<Scalar>& v, const Scalar& tolerance = Scalar(1e-6)) {
  using std::abs;
  const Scalar norm = v.norm();
  if (!(norm > Scalar(0))) return "";
  for (int k = 0; k < 6; ++k)
    if (abs(abs(v[k]) / norm - Scalar(1)) < tolerance) return detail::axisWord(k);
  return "";
}

/// The subspace spanned by the columns of `basis` (6 × k, orthonormal) in words: the coordinate axes
/// that span it ("linear y, linear z, angular x") when there are k of them, "none" for k = 0, else an
/// empty string.
template <typename Scalar>
std::string subspaceInWords(const Eigen::Matrix<Scalar, 6, Eigen::Dynamic>& basis, const Scalar& tolerance = Scalar(1e-6)) {
  if (basis.cols() == 0) return "none";
  std::string words;
  int count = 0;
  for (int k = 0; k < 6; ++k)
    if (basis.row(k).norm() > Scalar(1) - tolerance) words += (count++ ? ", " : "") + std::string(detail::axisWord(k));
  return count == basis.cols() ? words : "";
}

/// The subspace spanned by the columns of `basis` (6 × k, orthonormal) for people: the coordinate axes
/// when they span it (subspaceInWords), else each basis vector, sign chosen so that its largest entry is
/// positive, to 3 digits: "[0 0.8 -0.6 0 0 0] [1 0 0 0 0 0]". "none" for k = 0. `axis_aligned` (optional)
/// tells which of the two it is.
template <typename Scalar>
std::string describeSubspace(const Eigen::Matrix<Scalar, 6, Eigen::Dynamic>& basis, bool* axis_aligned = nullptr,
                             const Scalar& tolerance = Scalar(1e-6)) {
  const std::string words = subspaceInWords(basis, tolerance);
  if (axis_aligned != nullptr) *axis_aligned = !words.empty();
  if (!words.empty()) return words;
  std::string vectors;
  char buffer[32];
  for (Eigen::Index j = 0; j < basis.cols(); ++j) {
    Eigen::Index largest = 0;
    basis.col(j).cwiseAbs().maxCoeff(&largest);
    const double sign = basis(largest, j) < Scalar(0) ? -1.0 : 1.0;
    vectors += j ? " [" : "[";
    for (Eigen::Index k = 0; k < 6; ++k) {
      const double x = sign * static_cast<double>(basis(k, j));
      std::snprintf(buffer, sizeof buffer, "%s%.3g", k ? " " : "", std::abs(x) < 5e-4 ? 0.0 : x);
      vectors += buffer;
    }
    vectors += "]";
  }
  return vectors;
}

}  // namespace vereshchagin
