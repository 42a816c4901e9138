#pragma once
// Fixed-size Eigen aliases used throughout vereshchagin (in our namespace, never in Eigen's).

#include <type_traits>

#include <Eigen/Core>

namespace vereshchagin {

template <typename Scalar> using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar> using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <typename Scalar> using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar> using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
template <typename Scalar> using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <typename Scalar> using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
/// A 6×m matrix whose columns are spatial vectors ([linear; angular] rows).
template <typename Scalar> using Matrix6X = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>;

/// Plain scalars carry no derivatives: nothing to match. spatial/autodiff.hpp overloads this for
/// Eigen's AutoDiffScalar (found by argument-dependent lookup): a zero with an empty derivative
/// vector gets zeros of `like`'s size, because dynamic-size AutoDiff cannot combine the two inside
/// an expression.
template <typename Scalar>
void matchDerivativeSize(Scalar& /*x*/, const Scalar& /*like*/) {}

/// The number of derivatives x carries: none for a plain scalar (spatial/autodiff.hpp overloads it).
template <typename Scalar>
int derivativeCount(const Scalar& /*x*/) {
  return 0;
}

/// Sets the value of x to zero. For AutoDiff (overloaded in spatial/autodiff.hpp) the derivatives stay:
/// a value flushed as rounding noise keeps its sensitivity, and its derivative vector its size.
template <typename Scalar>
void zeroValue(Scalar& x) {
  x = Scalar(0);
}

/// matchDerivativeSize for every entry of a matrix (nothing at all for arithmetic scalars).
template <typename Derived, typename Scalar>
void matchDerivativeSizes(Eigen::DenseBase<Derived>& m, const Scalar& like) {
  if constexpr (!std::is_arithmetic<Scalar>::value) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) matchDerivativeSize(m.coeffRef(i, j), like);
  }
}

/// The skew-symmetric matrix [v]× with [v]× u = v × u.
template <typename Scalar>
Matrix3<Scalar> skew(const Vector3<Scalar>& v) {
  Matrix3<Scalar> m;
  m << Scalar(0), -v.z(), v.y(),
       v.z(), Scalar(0), -v.x(),
       -v.y(), v.x(), Scalar(0);
  return m;
}

}  // namespace vereshchagin
