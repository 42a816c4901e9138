#pragma once
// The singular values and right singular vectors of a square matrix by one-sided (Hestenes) Jacobi:
// plane rotations applied on the right, A V = U Σ, until every pair of columns is orthogonal to
// working precision. Each rotation needs one dot product (the column norms are updated, not
// recomputed), so a sweep over the m(m−1)/2 pairs costs about 10 m³/2 flops and small problems
// converge in a handful of sweeps. The relative test |g_pᵀg_q| ≤ tol ‖g_p‖‖g_q‖ keeps small singular
// values relatively accurate (Demmel & Veselić 1992). U is never formed: the Svd policy needs Σ and V.
// Storage is sized in resize(m); compute() allocates nothing and never throws.

#include <cmath>
#include <limits>

#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin::detail {

template <typename Scalar, int MaxRows = Eigen::Dynamic>
class OneSidedJacobiSvd {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, MaxRows, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, 0, MaxRows, MaxRows>;

  void resize(int m) {
    columns_.setZero(m, m);
    v_.setIdentity(m, m);
    sigma_.setZero(m);
    norms_.setZero(m);
  }

  /// Decomposes `a` (m × m, finite). Returns the number of sweeps it took (kMaxSweeps + 1 if the
  /// pairs were still not all orthogonal then; the result is still a valid, slightly less accurate
  /// decomposition, since every step is an exact rotation).
  template <typename Derived>
  int compute(const Eigen::MatrixBase<Derived>& a) {
    using std::abs;
    using std::sqrt;
    const int m = static_cast<int>(a.cols());
    columns_ = a;
    v_.setIdentity();
    const Scalar tol = Scalar(m) * std::numeric_limits<Scalar>::epsilon();
    int sweep = 0;
    for (; sweep < kMaxSweeps; ++sweep) {
      for (int j = 0; j < m; ++j) norms_[j] = columns_.col(j).squaredNorm();  // no drift across sweeps
      bool rotated = false;
      for (int p = 0; p < m - 1; ++p)
        for (int q = p + 1; q < m; ++q) {
          const Scalar alpha = norms_[p], beta = norms_[q];
          if (!(alpha > Scalar(0)) || !(beta > Scalar(0))) continue;
          const Scalar gamma = columns_.col(p).dot(columns_.col(q));
          if (!(abs(gamma) > tol * sqrt(alpha) * sqrt(beta))) continue;
          rotated = true;
          // The rotation (c, s) that makes the pair orthogonal, with |t| = |s/c| ≤ 1.
          const Scalar zeta = (beta - alpha) / (Scalar(2) * gamma);
          const Scalar t = (zeta >= Scalar(0) ? Scalar(1) : Scalar(-1)) / (abs(zeta) + sqrt(Scalar(1) + zeta * zeta));
          const Scalar c = Scalar(1) / sqrt(Scalar(1) + t * t), s = c * t;
          rotate(columns_, p, q, c, s);
          rotate(v_, p, q, c, s);
          norms_[p] = alpha - t * gamma;
          norms_[q] = beta + t * gamma;
        }
      if (!rotated) break;
    }
    for (int j = 0; j < m; ++j) sigma_[j] = columns_.col(j).norm();
    // Descending order (selection sort: m swaps of V's columns at most).
    for (int j = 0; j < m - 1; ++j) {
      int largest = j;
      for (int k = j + 1; k < m; ++k)
        if (sigma_[k] > sigma_[largest]) largest = k;
      if (largest == j) continue;
      std::swap(sigma_[j], sigma_[largest]);
      v_.col(j).swap(v_.col(largest));
    }
    return sweep + 1;
  }

  /// σ, descending.
  const Vector& singularValues() const { return sigma_; }
  /// V (orthogonal; column j belongs to σ_j).
  const Matrix& matrixV() const { return v_; }

  static constexpr int kMaxSweeps = 60;

 private:
  static void rotate(Matrix& x, int p, int q, const Scalar& c, const Scalar& s) {
    Scalar* xp = x.col(p).data();
    Scalar* xq = x.col(q).data();
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const Scalar a = xp[i], b = xq[i];
      xp[i] = c * a - s * b;
      xq[i] = s * a + c * b;
    }
  }

  Matrix columns_, v_;
  Vector sigma_, norms_;
};

}  // namespace vereshchagin::detail
