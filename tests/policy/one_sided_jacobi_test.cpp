// The Svd policy's one-sided Jacobi SVD (policy/one_sided_jacobi_svd.hpp) against Eigen's BDCSVD and
// against its own definition: V orthogonal, the columns of A V orthogonal with norms σ (descending),
// on random square matrices, on column-graded triangular factors down to σ_min/σ_max = 1e-15 (where the
// relative accuracy of small σ is the reason the policy works on a square-root factor), on exactly
// rank-deficient ones and zero columns, and without allocating; and its decomposition from the rows
// (computeFromRows) against the one from the columns.

#include <cmath>
#include <random>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "support/matrix_compare.hpp"
#include "support/no_allocation.hpp"
#include "vereshchagin/policy/one_sided_jacobi_svd.hpp"

namespace vereshchagin {
namespace {

using Svd = detail::OneSidedJacobiSvd<double>;

MatrixX<double> randomOrthogonal(int m, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  MatrixX<double> g(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) g(i, j) = normal(rng);
  return Eigen::HouseholderQR<MatrixX<double>>(g).householderQ();
}

/// U diag(σ) Vᵀ with the given singular values (any order).
MatrixX<double> withSingularValues(const VectorX<double>& sigma, std::mt19937& rng) {
  const int m = static_cast<int>(sigma.size());
  return randomOrthogonal(m, rng) * sigma.asDiagonal() * randomOrthogonal(m, rng).transpose();
}

/// Checks the decomposition by its definition and returns the worst relative error of σ against `expected`.
double checkDecomposition(const Svd& svd, const MatrixX<double>& a, const VectorX<double>& expected) {
  const int m = static_cast<int>(a.cols());
  const MatrixX<double>& v = svd.matrixV();
  const VectorX<double>& sigma = svd.singularValues();
  EXPECT_MATRIX_NEAR(v.transpose() * v, MatrixX<double>::Identity(m, m), 1e-13);
  for (int j = 0; j + 1 < m; ++j) EXPECT_GE(sigma[j], sigma[j + 1]) << "not descending at " << j;
  const MatrixX<double> av = a * v;
  for (int j = 0; j < m; ++j) EXPECT_NEAR(av.col(j).norm(), sigma[j], 1e-13 * sigma[0]) << "column " << j;
  for (int p = 0; p < m; ++p)
    for (int q = p + 1; q < m; ++q)
      EXPECT_LE(std::abs(av.col(p).dot(av.col(q))), 1e-13 * sigma[0] * sigma[0]) << "columns " << p << ", " << q;
  double worst = 0.0;
  for (int j = 0; j < m; ++j)
    if (expected[j] > 0.0) worst = std::max(worst, std::abs(sigma[j] - expected[j]) / expected[j]);
  return worst;
}

TEST(OneSidedJacobiSvd, RandomMatricesMatchEigen) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (bool from_rows : {false, true}) {
    for (int m : {1, 2, 3, 6, 12, 30}) {
      Svd svd;
      svd.resize(m);
      for (int trial = 0; trial < 20; ++trial) {
        MatrixX<double> a(m, m);
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < m; ++j) a(i, j) = normal(rng);
        const int sweeps = from_rows ? svd.computeFromRows(a) : svd.compute(a);
        EXPECT_LE(sweeps, 15) << "m = " << m;
        const VectorX<double> expected = Eigen::BDCSVD<MatrixX<double>>(a).singularValues();
        EXPECT_LT(checkDecomposition(svd, a, expected), 1e-12)
            << "m = " << m << ", trial " << trial << (from_rows ? ", from the rows" : "");
      }
    }
  }
}

TEST(OneSidedJacobiSvd, FromTheRowsAgreesWithFromTheColumnsOnWellConditionedTriangularFactors) {
  // The Svd policy decomposes R̃ from its rows only when the task is of full rank and well conditioned
  // (λ̃_min ≥ 1e-6 λ̃_max, so κ(R̃) ≤ 1e3): unit columns, as R̃ has, and condition numbers up to that.
  std::mt19937 rng(13);
  for (int m : {2, 3, 6, 10}) {
    Svd columns, rows;
    columns.resize(m);
    rows.resize(m);
    double worst_sigma = 0.0, worst_v = 0.0;
    for (int trial = 0; trial < 50; ++trial) {
      VectorX<double> sigma(m);
      for (int j = 0; j < m; ++j) sigma[j] = std::pow(10.0, -3.0 * j / (m - 1));
      const MatrixX<double> b = withSingularValues(sigma, rng);
      MatrixX<double> a = Eigen::HouseholderQR<MatrixX<double>>(b).matrixQR().triangularView<Eigen::Upper>();
      for (int j = 0; j < m; ++j) a.col(j).normalize();
      columns.compute(a);
      EXPECT_LE(rows.computeFromRows(a), 10) << "m = " << m;
      const VectorX<double> expected = Eigen::BDCSVD<MatrixX<double>>(a).singularValues();
      checkDecomposition(rows, a, expected);
      for (int j = 0; j < m; ++j) {
        const double sc = columns.singularValues()[j];
        worst_sigma = std::max(worst_sigma, std::abs(rows.singularValues()[j] - sc) / sc);
        // The same singular vector up to sign (the singular values are distinct here).
        worst_v = std::max(worst_v, 1.0 - std::abs(rows.matrixV().col(j).dot(columns.matrixV().col(j))));
      }
    }
    EXPECT_LT(worst_sigma, 1e-13) << "m = " << m;
    EXPECT_LT(worst_v, 1e-13) << "m = " << m;
  }
}

TEST(OneSidedJacobiSvd, ColumnGradedFactorsKeepSmallSingularValuesRelativelyAccurate) {
  // What the policy decomposes is R̃ = R S⁻¹: a triangular factor with scaled columns. Here R is the
  // triangular factor of a random matrix and the column scales span 15 decades, so σ does too. A
  // one-sided Jacobi SVD is relatively accurate on such matrices (Demmel & Veselić); the reference is
  // Eigen's JacobiSVD in long double. (Eigen's JacobiSVD in double misses by up to 1e-3 here.)
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  for (int m : {3, 6, 10}) {
    Svd svd;
    svd.resize(m);
    double worst = 0.0;
    for (int trial = 0; trial < 10; ++trial) {
      MatrixX<double> b(m, m);
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) b(i, j) = normal(rng);
      const MatrixX<double> r = Eigen::HouseholderQR<MatrixX<double>>(b).matrixQR().triangularView<Eigen::Upper>();
      VectorX<double> column_scale(m);
      for (int j = 0; j < m; ++j) column_scale[j] = std::pow(10.0, -15.0 * j / (m - 1));
      const MatrixX<double> a = r * column_scale.asDiagonal();
      EXPECT_LE(svd.compute(a), 6) << "m = " << m;
      const Eigen::JacobiSVD<MatrixL> reference(a.cast<long double>());
      const VectorX<double> expected = reference.singularValues().cast<double>();
      ASSERT_LT(expected[m - 1] / expected[0], 1e-12) << "the case is not graded";
      worst = std::max(worst, checkDecomposition(svd, a, expected));
    }
    EXPECT_LT(worst, 1e-13) << "m = " << m;  // measured: 1.1e-15 at worst
  }
}

TEST(OneSidedJacobiSvd, RankDeficientAndZeroColumns) {
  std::mt19937 rng(7);
  Svd svd;
  svd.resize(6);
  VectorX<double> sigma(6);
  sigma << 3.0, 2.0, 1.0, 0.5, 0.0, 0.0;
  const MatrixX<double> a = withSingularValues(sigma, rng);
  svd.compute(a);
  checkDecomposition(svd, a, sigma);
  EXPECT_NEAR(svd.singularValues()[3], 0.5, 1e-14);
  EXPECT_LT(svd.singularValues()[4], 1e-14);
  // The last two columns of V span the null space.
  EXPECT_LT((a * svd.matrixV().rightCols(2)).norm(), 1e-13);

  MatrixX<double> z = MatrixX<double>::Zero(6, 6);
  z(0, 0) = 2.0;
  z(1, 3) = -1.0;
  svd.compute(z);
  EXPECT_DOUBLE_EQ(svd.singularValues()[0], 2.0);
  EXPECT_DOUBLE_EQ(svd.singularValues()[1], 1.0);
  for (int j = 2; j < 6; ++j) EXPECT_EQ(svd.singularValues()[j], 0.0);
  svd.compute(MatrixX<double>::Zero(6, 6));
  EXPECT_EQ(svd.singularValues().norm(), 0.0);
  EXPECT_MATRIX_NEAR(svd.matrixV(), (MatrixX<double>::Identity(6, 6)), 0.0);
}

TEST(OneSidedJacobiSvd, FromTheRowsGivesZeroVectorsForZeroSingularValuesAndNoWarmStart) {
  MatrixX<double> z = MatrixX<double>::Zero(4, 4);
  z(0, 0) = 2.0;
  z(0, 2) = 1.0;
  z(1, 1) = -3.0;
  Svd svd;
  svd.resize(4);
  svd.computeFromRows(z);
  EXPECT_DOUBLE_EQ(svd.singularValues()[0], 3.0);
  EXPECT_DOUBLE_EQ(svd.singularValues()[1], std::sqrt(5.0));
  EXPECT_EQ(svd.singularValues()[2], 0.0);
  EXPECT_EQ(svd.singularValues()[3], 0.0);
  // V's first two columns are unit right singular vectors; the other two are undefined and come out zero.
  EXPECT_MATRIX_NEAR((z * svd.matrixV().col(0)).cwiseAbs(), (VectorX<double>::Unit(4, 1) * 3.0), 1e-15);
  EXPECT_NEAR(svd.matrixV().col(1).norm(), 1.0, 1e-15);
  EXPECT_EQ(svd.matrixV().rightCols(2).norm(), 0.0);
  // Such a V is no start for computeWarm(): it starts from V = I, exactly as compute().
  Svd fresh;
  fresh.resize(4);
  const int cold_sweeps = fresh.compute(z);
  EXPECT_EQ(svd.computeWarm(z, false), cold_sweeps);
  EXPECT_EQ(svd.matrixV(), fresh.matrixV());
  EXPECT_EQ(svd.singularValues(), fresh.singularValues());
}

TEST(OneSidedJacobiSvd, ComputeAllocatesNothing) {
  std::mt19937 rng(3);
  VectorX<double> sigma(6);
  sigma << 4.0, 3.0, 2.0, 1.0, 1e-8, 0.0;
  const MatrixX<double> a = withSingularValues(sigma, rng);
  Svd svd;
  svd.resize(6);
  test::NoAllocationGuard guard;
  svd.compute(a);
  svd.computeFromRows(a);
  svd.computeWarm(a, false);
  EXPECT_EQ(guard.stop(), 0u);
}

}  // namespace
}  // namespace vereshchagin
