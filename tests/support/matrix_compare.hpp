#pragma once
// GoogleTest assertions for Eigen matrices and scalars with one documented tolerance rule:
//
//   max_ij |actual_ij − expected_ij|  ≤  tol · max(1, max_ij |actual_ij|, max_ij |expected_ij|)
//
// i.e. relative to the larger matrix's largest entry, and absolute for entries of order one or less
// (so a result that should be exactly zero is compared absolutely). NaN or Inf anywhere fails.
//
//   EXPECT_MATRIX_NEAR(x.motionMatrix() * v, expected, tolerance<Scalar>());
//   EXPECT_SCALAR_NEAR(dot(v, f), 2.0, 1e-12);
//
// The macros are macros: an argument with a top-level comma (m.block<3, 3>(0, 0), Matrix<S, 4, 1>(...))
// must be wrapped in parentheses or named first.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace vereshchagin::test {

/// The default comparison tolerance of a scalar type: a few hundred to a few thousand ulps relative,
/// enough for products of a handful of 6×6 matrices of entries up to ~100.
template <typename Scalar>
constexpr double tolerance() {
  static_assert(std::is_floating_point<Scalar>::value, "tolerance<Scalar>() needs a floating-point type");
  if constexpr (std::is_same<Scalar, float>::value) {
    return 1e-4;
  } else if constexpr (std::is_same<Scalar, double>::value) {
    return 1e-12;
  } else {
    return 1e-15;
  }
}

namespace detail {
// The comparison and the failure message, compiled once per translation unit (not per pair of
// expression types).
inline ::testing::AssertionResult matrixNearImpl(const char* actual_expr, const char* expected_expr,
                                                 const char* tol_expr, const Eigen::MatrixXd& a,
                                                 const Eigen::MatrixXd& e, double tol) {
  if (a.rows() != e.rows() || a.cols() != e.cols()) {
    return ::testing::AssertionFailure() << actual_expr << " is " << a.rows() << "x" << a.cols() << " but "
                                         << expected_expr << " is " << e.rows() << "x" << e.cols();
  }
  const bool finite = a.allFinite() && e.allFinite();
  double error = 0.0, scale = 1.0;
  Eigen::Index worst_row = 0, worst_col = 0;
  if (a.size() > 0) {
    error = (a - e).cwiseAbs().maxCoeff(&worst_row, &worst_col);
    scale = std::max({1.0, a.cwiseAbs().maxCoeff(), e.cwiseAbs().maxCoeff()});
  }
  if (finite && error <= tol * scale) return ::testing::AssertionSuccess();

  std::ostringstream os;
  const Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "    [", "]");
  os << actual_expr << " differs from " << expected_expr << (finite ? "" : " (non-finite entries)") << ":\n"
     << "  max |difference| = " << error << " at (" << worst_row << ", " << worst_col << "), allowed "
     << tol * scale << " = " << tol_expr << " (" << tol << ") x " << scale << "\n"
     << "  actual:\n" << a.format(fmt) << "\n"
     << "  expected:\n" << e.format(fmt) << "\n"
     << "  difference:\n" << (a - e).format(fmt);
  return ::testing::AssertionFailure() << os.str();
}
}  // namespace detail

/// Predicate-format function for EXPECT_PRED_FORMAT3 (use the macros below). Any real scalar type
/// that casts to double; both sides are compared in double.
template <typename A, typename B>
::testing::AssertionResult matrixNear(const char* actual_expr, const char* expected_expr, const char* tol_expr,
                                      const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<B>& expected,
                                      double tol) {
  return detail::matrixNearImpl(actual_expr, expected_expr, tol_expr, actual.template cast<double>(),
                                expected.template cast<double>(), tol);
}

/// Predicate-format function for scalars, same rule as matrixNear.
inline ::testing::AssertionResult scalarNear(const char* actual_expr, const char* expected_expr,
                                             const char* tol_expr, double actual, double expected, double tol) {
  const double error = std::abs(actual - expected);
  const double scale = std::max({1.0, std::abs(actual), std::abs(expected)});
  if (std::isfinite(actual) && std::isfinite(expected) && error <= tol * scale)
    return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(17);
  os << actual_expr << " = " << actual << " differs from " << expected_expr << " = " << expected << " by "
     << error << ", allowed " << tol * scale << " = " << tol_expr << " (" << tol << ") x " << scale;
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace vereshchagin::test

#define EXPECT_MATRIX_NEAR(actual, expected, tol) \
  EXPECT_PRED_FORMAT3(::vereshchagin::test::matrixNear, actual, expected, tol)
#define ASSERT_MATRIX_NEAR(actual, expected, tol) \
  ASSERT_PRED_FORMAT3(::vereshchagin::test::matrixNear, actual, expected, tol)
#define EXPECT_SCALAR_NEAR(actual, expected, tol) \
  EXPECT_PRED_FORMAT3(::vereshchagin::test::scalarNear, actual, expected, tol)
#define ASSERT_SCALAR_NEAR(actual, expected, tol) \
  ASSERT_PRED_FORMAT3(::vereshchagin::test::scalarNear, actual, expected, tol)
