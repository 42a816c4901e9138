#pragma once
// The singular values and right singular vectors of a square matrix by one-sided (Hestenes) Jacobi:
// plane rotations applied on the right, A V = U Σ, until every pair of columns is orthogonal to
// working precision. Each rotation needs one dot product (the column norms are updated, not
// recomputed), so a sweep over the m(m−1)/2 pairs costs about 10 m³/2 flops and small problems
// converge in a handful of sweeps. The relative test |g_pᵀg_q| ≤ tol ‖g_p‖‖g_q‖ keeps small singular
// values relatively accurate (Demmel & Veselić 1992). U is never formed: the Svd policy needs Σ and V.
//
// compute() starts from V = I. computeWarm() starts from the previous call's V instead (re-orthonormalised,
// so rounding does not accumulate from call to call): when the matrix changed little, A V_prev is already
// nearly column-orthogonal and Jacobi's quadratic convergence needs a few sweeps instead of six or seven.
// Both stop on the same test, so both return an SVD of A to working precision; only the number of sweeps
// depends on where they started.
// Storage is sized in resize(m); compute() and computeWarm() allocate nothing and never throw.

#include <cmath>
#include <limits>
#include <type_traits>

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
    have_previous_ = false;
  }

  /// Decomposes `a` (m × m, finite), starting from V = I. Returns the number of sweeps it took
  /// (kMaxSweeps + 1 if the pairs were still not all orthogonal then; the result is still a valid,
  /// slightly less accurate decomposition, since every step is an exact rotation).
  template <typename Derived>
  int compute(const Eigen::MatrixBase<Derived>& a) {
    columns_ = a;
    v_.setIdentity();
    return sweepAndSort(false);
  }

  /// The same decomposition, starting from the right singular vectors of the previous compute() or
  /// computeWarm() of this object (from V = I when there is none, or when that one did not converge
  /// or was not finite). `upper_triangular`: only the upper triangle of `a` is read (the rest is taken
  /// as zero), which halves the cost of forming A V_prev.
  template <typename Derived>
  int computeWarm(const Eigen::MatrixBase<Derived>& a, bool upper_triangular) {
    // Only from a converged, finite V, so that a bad call cannot poison the following ones.
    if (!have_previous_ || !finiteV()) return compute(a);
    // AutoDiff scalars always start cold: entries of L with and without derivative vectors cannot be
    // combined with a constant guess in one product, and the derivatives are the same either way.
    if constexpr (!std::is_arithmetic<Scalar>::value) return compute(a);
    const int m = static_cast<int>(a.cols());
    startFromPrevious();
    // columns_ = A V_prev (plain loops: Eigen's dynamic-size expressions cost more than the flops here).
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const int first = upper_triangular ? i : 0;
        Scalar sum = a.coeff(i, first) * v_.coeff(first, j);
        for (int k = first + 1; k < m; ++k) sum += a.coeff(i, k) * v_.coeff(k, j);
        columns_.coeffRef(i, j) = sum;
      }
    return sweepAndSort(true);
  }

  /// Forgets the previous V: the next computeWarm() starts from V = I, exactly as compute().
  void forgetPrevious() { have_previous_ = false; }

  /// σ, descending.
  const Vector& singularValues() const { return sigma_; }
  /// V (orthogonal; column j belongs to σ_j).
  const Matrix& matrixV() const { return v_; }

  static constexpr int kMaxSweeps = 60;

 private:
  // Cyclic sweeps over all pairs until none needs a rotation, then σ = the column norms, descending.
  // `warm`: columns of A V_prev at or below tol · the largest are rounding noise of that product (a
  // direction A annihilates); they are left alone, as compute() leaves exactly zero columns alone.
  // Rotating them would chase the noise for ever: each rotation against a large column makes them
  // smaller but no more orthogonal (relative to their own norm), and the sweeps do not converge.
  int sweepAndSort(bool warm) {
    using std::abs;
    using std::sqrt;
    const int m = static_cast<int>(columns_.cols());
    const Scalar tol = Scalar(m) * std::numeric_limits<Scalar>::epsilon();
    int sweep = 0;
    for (; sweep < kMaxSweeps; ++sweep) {
      for (int j = 0; j < m; ++j) norms_[j] = columns_.col(j).squaredNorm();  // no drift across sweeps
      const Scalar floor = warm && m > 0 ? tol * tol * norms_.maxCoeff() : Scalar(0);
      bool rotated = false;
      for (int p = 0; p < m - 1; ++p)
        for (int q = p + 1; q < m; ++q) {
          const Scalar alpha = norms_[p], beta = norms_[q];
          if (!(alpha > floor) || !(beta > floor)) continue;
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
    have_previous_ = sweep < kMaxSweeps;
    return sweep + 1;
  }

  // The previous V, re-orthonormalised by one pass of modified Gram–Schmidt (it is orthogonal to
  // rounding, so one pass restores orthogonality to rounding): otherwise the rounding of each call's
  // rotations would accumulate in V over a long run.
  void startFromPrevious() {
    using std::sqrt;
    const int m = static_cast<int>(v_.cols());
    for (int j = 0; j < m; ++j) {
      Scalar* vj = v_.col(j).data();
      for (int i = 0; i < j; ++i) {
        const Scalar* vi = v_.col(i).data();
        Scalar d = vi[0] * vj[0];
        for (int r = 1; r < m; ++r) d += vi[r] * vj[r];
        for (int r = 0; r < m; ++r) vj[r] -= d * vi[r];
      }
      Scalar n2 = vj[0] * vj[0];
      for (int r = 1; r < m; ++r) n2 += vj[r] * vj[r];
      const Scalar inverse = Scalar(1) / sqrt(n2);
      for (int r = 0; r < m; ++r) vj[r] *= inverse;
    }
  }

  bool finiteV() const {
    using std::isfinite;  // AutoDiff: spatial/autodiff.hpp's overload, found by argument-dependent lookup
    const int m = static_cast<int>(v_.cols());
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        if (!isfinite(v_(i, j))) return false;
    return true;
  }

  static void rotate(Matrix& x, int p, int q, const Scalar& c, const Scalar& s) {
    rotateColumns(x.col(p).data(), x.col(q).data(), x.rows(), c, s);
  }
  // Two distinct columns never overlap: saying so (__restrict) spares the compiler the run-time overlap
  // check it ran before every rotation. clang also unrolled the vectorised loop twice, which on columns
  // of a few rows costs more in set-up and remainder than it saves (callgrind), hence the pragma.
  static void rotateColumns(Scalar* __restrict xp, Scalar* __restrict xq, Eigen::Index n, const Scalar c,
                            const Scalar s) {
#if defined(__clang__)
#pragma clang loop unroll(disable)
#endif
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar a = xp[i], b = xq[i];
      xp[i] = c * a - s * b;
      xq[i] = s * a + c * b;
    }
  }

  Matrix columns_, v_;
  Vector sigma_, norms_;
  bool have_previous_ = false;
};

}  // namespace vereshchagin::detail
