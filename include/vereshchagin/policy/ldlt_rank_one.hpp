#pragma once
// LdltRankOne: L = F D Fᵀ (F unit lower triangular) kept up to date by one positive rank-one update per
// joint during the inward sweep, starting from the zero matrix (Gill, Golub, Murray & Saunders 1974,
// method C1, with Sentana's 1999 rule for the semi-definite case: a column whose pivot entry is zero
// absorbs nothing and is skipped). Eigen's LDLT::rankUpdate cannot be used here: with d_j = 0 and
// w_j = 0 it computes 0/0 and silently drops the rest of the update.
//
// LDLᵀ without pivoting is not rank revealing: a small scaled pivot D̃_j = D_j / S_j² means a small
// eigenvalue, but a small eigenvalue need not produce a small pivot, so near-singular tasks can be
// reported full rank (false negatives; never false positives). Lost combinations are F⁻ᵀ e_j for the
// lost pivots, orthonormalised; they are exact null vectors when those pivots are exactly zero.

#include <cmath>
#include <limits>

#include "vereshchagin/policy/coupling_policy_base.hpp"

namespace vereshchagin {

template <typename ScalarT, int MaxRowsT = Eigen::Dynamic>
class LdltRankOne : public CouplingPolicyBase<LdltRankOne<ScalarT, MaxRowsT>, ScalarT, MaxRowsT> {
  using Base = CouplingPolicyBase<LdltRankOne<ScalarT, MaxRowsT>, ScalarT, MaxRowsT>;
  friend Base;

 public:
  using typename Base::Matrix;
  using typename Base::Scalar;
  using typename Base::TermVector;
  using typename Base::Vector;
  static constexpr bool kKeepsDenseL = false;

  void resize(int m) {
    this->resizeBase(m);
    lower_.setIdentity(m, m);
    scaled_lower_.setZero(m, m);
    pivots_.setZero(m);
    scaled_pivots_.setZero(m);
    z_.setZero(m);
    magnitude_.setZero(m);
  }
  void setZero() {
    this->setZeroBase();
    lower_.setIdentity();
    pivots_.setZero();
  }
  /// L += σ w wᵀ on the rows [begin, begin + w.size()).
  void rankUpdate(const TermVector& w, const Scalar& sigma, int begin) {
    this->addToDiagonal(w, sigma, begin);
    matchDerivativeSizes(pivots_, this->like_);  // AutoDiff only (see coupling_policy_base.hpp)
    matchDerivativeSizes(lower_, this->like_);
    using std::abs;
    const int count = static_cast<int>(w.size());
    const int end = begin + count;
    // A pivot entry at rounding level of the update is treated as zero when its column holds nothing
    // yet: an empty column absorbs the rest of the update, so a column of noise would take the update
    // away from the columns after it (and report a kept direction as lost). The rounding level of z_j
    // is that of everything that went into it: |w_j| plus the |p L_ij| subtracted by the columns
    // before (a cancellation leaves noise of that size, not of |w|), and at least ‖w‖. An entry L_ij
    // made by a small pivot carries the noise of z_i amplified by 1/p, which that sum does not see:
    // hence the margin of 64 (a planar base under rows that only it moves gave 30 ε |p L|; a real
    // pivot that small would be lost at any threshold). (Compared squared: no square root.)
    Scalar tiny_factor = Scalar(64 * count) * std::numeric_limits<Scalar>::epsilon();
    matchDerivativeSize(tiny_factor, this->like_);
    matchDerivativeSizes(magnitude_, this->like_);
    Scalar w_norm_squared(0);
    for (int k = 0; k < count; ++k) {
      z_[begin + k] = w[k];
      magnitude_[begin + k] = abs(w[k]);
      w_norm_squared += w[k] * w[k];
    }
    Scalar alpha = sigma;
    for (int j = begin; j < end && alpha > Scalar(0); ++j) {
      const Scalar p = z_[j];
      const Scalar dj = pivots_[j];
      if (p == Scalar(0)) continue;
      if (!(dj > Scalar(0))) {
        const Scalar level_squared = tiny_factor * tiny_factor * (w_norm_squared + magnitude_[j] * magnitude_[j]);
        if (p * p <= level_squared) continue;
      }
      const Scalar d_new = dj + alpha * p * p;
      const Scalar d_new_inv = Scalar(1) / d_new;
      const Scalar beta = alpha * p * d_new_inv;
      alpha = alpha * dj * d_new_inv;  // becomes 0 when the column was empty: the update is fully absorbed
      pivots_[j] = d_new;
      if (j + 1 < end) updateBelowPivot(&z_[j + 1], &magnitude_[j + 1], &lower_(j + 1, j), end - j - 1, p, beta);
    }
  }
  /// Scaled pivots: rank, status and the lost combinations (the factor itself is already complete).
  void compute() {
    const int m = this->m_;
    this->matchSharedDerivatives();
    matchDerivativeSizes(pivots_, this->like_);
    matchDerivativeSizes(lower_, this->like_);
    this->computeScaling();
    for (int j = 0; j < m; ++j) scaled_pivots_[j] = pivots_[j] / (this->scale_[j] * this->scale_[j]);
    this->classify(scaled_pivots_);
    const Scalar largest = m > 0 ? scaled_pivots_.maxCoeff() : Scalar(0);
    int k = 0;
    for (int j = 0; j < m; ++j) {
      const bool lost = !(largest > Scalar(0) && scaled_pivots_[j] > this->thresholds_.lost * largest);
      if (!lost) continue;
      // x = F⁻ᵀ e_j: L x = F D e_j D_j-scaled, i.e. zero when D_j is.
      auto x = this->null_.col(k++);
      x.setZero();
      x[j] = Scalar(1);
      lower_.template triangularView<Eigen::UnitLower>().transpose().solveInPlace(x);
    }
    this->finishLost(k);
  }
  /// The pivots D (unscaled) and D̃ = D / S² (what rank is decided on).
  const Vector& pivots() const { return pivots_; }
  const Vector& scaledPivots() const { return scaled_pivots_; }
  const Matrix& unitLower() const { return lower_; }

 private:
  // ν = F⁻ᵀ D⁻¹ F⁻¹ r by plain loops: for the few rows of a task, Eigen's general triangular solver
  // spends more in set-up than in arithmetic.
  void solveFullRank(const Vector& r, Vector& nu) {
    const int m = this->m_;
    nu = r;
    for (int j = 0; j < m; ++j)
      for (int i = j + 1; i < m; ++i) nu[i] -= lower_(i, j) * nu[j];
    for (int j = 0; j < m; ++j) nu[j] /= pivots_[j];
    for (int j = m - 1; j >= 0; --j)
      for (int i = j + 1; i < m; ++i) nu[j] -= lower_(i, j) * nu[i];
  }
  // C1's step below pivot j: z ← z − p F_·j (with |p F_·j| added to z's rounding level), then
  // F_·j += β z. The three never overlap; saying so (__restrict) spares the compiler the run-time
  // overlap checks it would run before every one of these short loops.
  static void updateBelowPivot(Scalar* __restrict z, Scalar* __restrict magnitude, Scalar* __restrict column,
                               int count, const Scalar p, const Scalar beta) {
    using std::abs;
    for (int i = 0; i < count; ++i) {
      const Scalar taken = p * column[i];
      z[i] -= taken;
      magnitude[i] += abs(taken);
      column[i] += beta * z[i];
    }
  }
  void reconstruct(Matrix& l) const {
    scaled_lower_ = lower_ * pivots_.asDiagonal();
    l.noalias() = scaled_lower_ * lower_.transpose();
  }

  Matrix lower_;
  mutable Matrix scaled_lower_;  // scratch of reconstruct()
  Vector pivots_, scaled_pivots_, z_;
  Vector magnitude_;  // scratch of rankUpdate: the rounding level of each entry of z_
};

}  // namespace vereshchagin
