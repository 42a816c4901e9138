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
// computeFromRows() rotates the columns of Aᵀ instead, which end as V Σ: V without accumulating a rotation.
// All three stop on the same test, so all return an SVD of A to working precision; only the number of
// sweeps depends on where they started. compute() takes the pairs in cyclic order, the other two in
// round-robin order (rounds of disjoint pairs, whose rotations can overlap in time).
// Storage is sized in resize(m); compute(), computeWarm() and computeFromRows() allocate nothing and never
// throw.

#include <algorithm>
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
    orderPairs(m);
  }

  /// Decomposes `a` (m × m, finite), starting from V = I. Returns the number of sweeps it took
  /// (kMaxSweeps + 1 if the pairs were still not all orthogonal then; the result is still a valid,
  /// slightly less accurate decomposition, since every step is an exact rotation).
  template <typename Derived>
  int compute(const Eigen::MatrixBase<Derived>& a) {
    columns_ = a;
    v_.setIdentity();
    return sweepAndSort(Sweeps::FromColumns);
  }

  /// The same decomposition by Jacobi on the rows of `a` (on aᵀ, from the identity): aᵀ = V Σ Uᵀ, so
  /// the rotated columns are V Σ, and V comes out as them normalised, without accumulating a single
  /// rotation (half of compute()'s work on small matrices). V is as accurate as compute()'s for a
  /// matrix of full rank; a column of V whose singular value is exactly zero comes out zero, so
  /// use compute() when the rank matters.
  template <typename Derived>
  int computeFromRows(const Eigen::MatrixBase<Derived>& a) {
    columns_ = a.transpose();
    return sweepAndSort(Sweeps::FromRows);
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
    return sweepAndSort(Sweeps::Warm);
  }

  /// Forgets the previous V: the next computeWarm() starts from V = I, exactly as compute().
  void forgetPrevious() { have_previous_ = false; }
  /// Whether there is a previous V to start from: the last decomposition converged with an orthonormal V.
  bool hasPrevious() const { return have_previous_; }

  /// σ, descending.
  const Vector& singularValues() const { return sigma_; }
  /// V (orthogonal; column j belongs to σ_j).
  const Matrix& matrixV() const { return v_; }

  static constexpr int kMaxSweeps = 60;

 private:
  // FromColumns is the original algorithm, which the policy keeps bit for bit for singular and
  // near-singular tasks: the pairs in cyclic order (row by row of the upper triangle), the test with
  // square roots, V the product of the rotations. Warm and FromRows take the pairs in round-robin
  // order, whose rounds are disjoint pairs: a rotation there does not wait for the one before it (the
  // latency of its divisions and square roots), and the test is squared. FromRows accumulates no V:
  // the columns end as V Σ.
  enum class Sweeps { FromColumns, Warm, FromRows };

  // Sweeps over all pairs until none needs a rotation, then σ = the column norms, descending.
  // Warm: columns of A V_prev at or below tol · the largest are rounding noise of that product (a
  // direction A annihilates); they are left alone, as compute() leaves exactly zero columns alone.
  // Rotating them would chase the noise for ever: each rotation against a large column makes them
  // smaller but no more orthogonal (relative to their own norm), and the sweeps do not converge.
  int sweepAndSort(Sweeps mode) {
    using std::abs;
    using std::sqrt;
    const int m = static_cast<int>(columns_.cols());
    const Scalar tol = Scalar(m) * std::numeric_limits<Scalar>::epsilon();
    const bool original = mode == Sweeps::FromColumns, accumulate = mode != Sweeps::FromRows;
    const PairList& pairs = original ? cyclic_ : round_robin_;
    int sweep = 0;
    for (; sweep < kMaxSweeps; ++sweep) {
      for (int j = 0; j < m; ++j) norms_[j] = columns_.col(j).squaredNorm();  // no drift across sweeps
      const Scalar floor = mode == Sweeps::Warm && m > 0 ? tol * tol * norms_.maxCoeff() : Scalar(0);
      bool rotated = false;
      for (Eigen::Index k = 0; k < pairs.cols(); ++k) {
        const int p = pairs(0, k), q = pairs(1, k);
        const Scalar alpha = norms_[p], beta = norms_[q];
        if (!(alpha > floor) || !(beta > floor)) continue;
        const Scalar gamma = columns_.col(p).dot(columns_.col(q));
        if (!pairNeedsRotation(alpha, beta, gamma, tol, !original)) continue;
        rotated = true;
        // The rotation (c, s) that makes the pair orthogonal, with |t| = |s/c| ≤ 1.
        const Scalar zeta = (beta - alpha) / (Scalar(2) * gamma);
        const Scalar t = (zeta >= Scalar(0) ? Scalar(1) : Scalar(-1)) / (abs(zeta) + sqrt(Scalar(1) + zeta * zeta));
        const Scalar c = Scalar(1) / sqrt(Scalar(1) + t * t), s = c * t;
        rotate(columns_, p, q, c, s);
        if (accumulate) rotate(v_, p, q, c, s);
        norms_[p] = alpha - t * gamma;
        norms_[q] = beta + t * gamma;
      }
      if (!rotated) break;
    }
    for (int j = 0; j < m; ++j) sigma_[j] = columns_.col(j).norm();
    bool v_orthonormal = true;
    if (!accumulate)
      for (int j = 0; j < m; ++j) {
        v_orthonormal = v_orthonormal && sigma_[j] > Scalar(0);
        const Scalar inverse = sigma_[j] > Scalar(0) ? Scalar(1) / sigma_[j] : Scalar(0);
        for (int i = 0; i < m; ++i) v_.coeffRef(i, j) = columns_.coeff(i, j) * inverse;
      }
    // Descending order (selection sort: m swaps of V's columns at most).
    for (int j = 0; j < m - 1; ++j) {
      int largest = j;
      for (int k = j + 1; k < m; ++k)
        if (sigma_[k] > sigma_[largest]) largest = k;
      if (largest == j) continue;
      std::swap(sigma_[j], sigma_[largest]);
      v_.col(j).swap(v_.col(largest));
    }
    have_previous_ = sweep < kMaxSweeps && v_orthonormal;  // a start for computeWarm()
    return sweep + 1;
  }

  // |γ| > tol √α √β, or squared, γ² > tol² α β, without the two square roots, where α β can neither
  // underflow nor overflow (at 1e-250 a pair that needs a rotation still has γ² ≥ 1e-280, so the
  // squared test stays exact; below, the roots). AutoDiff scalars always take the roots.
  static bool pairNeedsRotation(const Scalar& alpha, const Scalar& beta, const Scalar& gamma, const Scalar& tol,
                                bool squared) {
    using std::abs;
    using std::sqrt;
    if constexpr (std::is_arithmetic<Scalar>::value) {  // AutoDiff: constants and derivatives do not mix
      const Scalar product = alpha * beta;
      if (squared && product > Scalar(1e-250) && product < Scalar(1e250)) return gamma * gamma > tol * tol * product;
    }
    return abs(gamma) > tol * sqrt(alpha) * sqrt(beta);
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
  // Long columns take four rows per iteration: the one-row loop's speed there moved by 28 % with where
  // the compiler happened to place it (n = m = 500), the four-row one's did not; on short columns
  // (m ≤ 6) the four-row loop and its remainder cost more than they save. Every entry is computed by the
  // same two expressions either way. With the long loop's remainder written out as a copy of the short
  // loop, clang 14 stopped vectorising the short one (Svd at m = 6: 41.9k → 44.7k instructions a call);
  // calling the short loop for the remainder gives it back (42.2k), but costs gcc 12 2.4k there, so
  // each compiler gets its own remainder. (A vectorize(enable) pragma did it too, but fails the build
  // where the loop cannot be vectorised, as under AddressSanitizer with -Werror.)
  static void rotateColumns(Scalar* __restrict xp, Scalar* __restrict xq, Eigen::Index n, const Scalar c,
                            const Scalar s) {
    if (n >= kFourRowsFrom) return rotateLongColumns(xp, xq, n, c, s);
#if defined(__clang__)
#pragma clang loop unroll(disable)
#endif
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar a = xp[i], b = xq[i];
      xp[i] = c * a - s * b;
      xq[i] = s * a + c * b;
    }
  }
  static void rotateLongColumns(Scalar* __restrict xp, Scalar* __restrict xq, Eigen::Index n, const Scalar c,
                                const Scalar s) {
    Eigen::Index i = 0;
    for (; i + 4 <= n; i += 4) {
      const Scalar a0 = xp[i], a1 = xp[i + 1], a2 = xp[i + 2], a3 = xp[i + 3];
      const Scalar b0 = xq[i], b1 = xq[i + 1], b2 = xq[i + 2], b3 = xq[i + 3];
      xp[i] = c * a0 - s * b0;
      xp[i + 1] = c * a1 - s * b1;
      xp[i + 2] = c * a2 - s * b2;
      xp[i + 3] = c * a3 - s * b3;
      xq[i] = s * a0 + c * b0;
      xq[i + 1] = s * a1 + c * b1;
      xq[i + 2] = s * a2 + c * b2;
      xq[i + 3] = s * a3 + c * b3;
    }
#if defined(__clang__)
    rotateColumns(xp + i, xq + i, n - i, c, s);  // the last n mod 4 rows (see rotateColumns)
#else
    for (; i < n; ++i) {
      const Scalar a = xp[i], b = xq[i];
      xp[i] = c * a - s * b;
      xq[i] = s * a + c * b;
    }
#endif
  }

  // The m (m − 1) / 2 pairs (p < q) of a sweep, in cyclic order, and in round-robin order (the circle
  // method: player m − 1, or a bye for odd m, stays put while the others rotate, m − 1 or m rounds).
  void orderPairs(int m) {
    const int count = m * (m - 1) / 2, players = m + m % 2;
    cyclic_.resize(2, count);
    round_robin_.resize(2, count);
    int k = 0;
    for (int p = 0; p < m - 1; ++p)
      for (int q = p + 1; q < m; ++q, ++k) {
        cyclic_(0, k) = p;
        cyclic_(1, k) = q;
      }
    k = 0;
    for (int round = 0; round < players - 1; ++round)
      for (int i = 0; i < players / 2; ++i) {
        const int a = i == 0 ? players - 1 : (round + i) % (players - 1);
        const int b = (round + players - 1 - i) % (players - 1);
        if (a >= m || b >= m) continue;  // the bye
        round_robin_(0, k) = std::min(a, b);
        round_robin_(1, k) = std::max(a, b);
        ++k;
      }
  }

  static constexpr Eigen::Index kFourRowsFrom = 16;  // rows; see rotateColumns
  static constexpr int kMaxPairs = MaxRows == Eigen::Dynamic ? Eigen::Dynamic : std::max(1, MaxRows * (MaxRows - 1) / 2);
  using PairList = Eigen::Matrix<int, 2, Eigen::Dynamic, 0, 2, kMaxPairs>;

  Matrix columns_, v_;
  Vector sigma_, norms_;
  PairList cyclic_, round_robin_;
  bool have_previous_ = false;
};

}  // namespace vereshchagin::detail
