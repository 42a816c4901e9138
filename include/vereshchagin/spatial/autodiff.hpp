#pragma once
// Opt-in support for Eigen's AutoDiffScalar as the Scalar of vereshchagin (derivatives of dynamics).
// Include this header before the others when differentiating: Eigen 3.4's AutoDiffScalar has no
// isfinite / isinf / isnan, which model validation, the solver's input checks and Eigen's own
// decompositions call unqualified. These overloads, found by argument-dependent lookup, test the
// value part; matchDerivativeSize lets every coupling policy work with dynamic-size derivatives.

#include <cmath>

#include <unsupported/Eigen/AutoDiff>

namespace Eigen {
template <typename D>
bool isfinite(const AutoDiffScalar<D>& x) {
  return (std::isfinite)(x.value());
}
template <typename D>
bool isinf(const AutoDiffScalar<D>& x) {
  return (std::isinf)(x.value());
}
template <typename D>
bool isnan(const AutoDiffScalar<D>& x) {
  return (std::isnan)(x.value());
}
/// vereshchagin::matchDerivativeSize for AutoDiff: an empty derivative vector (a constant made by
/// setZero) becomes zeros of `like`'s size. The coupling policies call it on their zero-initialised
/// factors before combining them with the stream's derivatives.
template <typename D>
void matchDerivativeSize(AutoDiffScalar<D>& x, const AutoDiffScalar<D>& like) {
  if (x.derivatives().size() == 0 && like.derivatives().size() > 0) {
    x.derivatives().resize(like.derivatives().size());
    x.derivatives().setZero();
  }
}
/// vereshchagin::derivativeCount for AutoDiff: the length of the derivative vector.
template <typename D>
int derivativeCount(const AutoDiffScalar<D>& x) {
  return static_cast<int>(x.derivatives().size());
}
/// vereshchagin::zeroValue for AutoDiff: the value only.
template <typename D>
void zeroValue(AutoDiffScalar<D>& x) {
  x.value() = 0;
}
}  // namespace Eigen
