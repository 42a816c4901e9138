#pragma once
// LdltRankOne: L = F D Fᵀ (F unit lower triangular) kept up to date by one positive rank-one update per
// joint during the inward sweep, starting from the zero matrix (Gill, Golub, Murray & Saunders 1974,
// method C1, with Sentana's 1999 rule for the semi-definite case: a column whose pivot entry is zero
// absorbs nothing and is skipped). Eigen's LDLT::rankUpdate cannot be used here: with d_j = 0 and
// w_j = 0 it computes 0/0 and silently drops the rest of the update.
//
// LDLᵀ without pivoting is not rank revealing: a small scaled pivot D̃_j = D_j / S_j² means a small
// eigenvalue, but a small eigenvalue need not produce a small pivot, so near-singular tasks can be
// reported full rank (false negatives; never false positives). Lost directions are F⁻ᵀ e_j for the
// lost pivots, orthonormalised; they are exact null vectors when those pivots are exactly zero.

#include <cmath>
#include <limits>

#include "vereshchagin/policy/coupling_common.hpp"

namespace vereshchagin {

template <typename ScalarT>
class LdltRankOne : public detail::CouplingCommon<ScalarT> {
 public:
  using Scalar = ScalarT;

  void resize(int m) {
    this->resizeCommon(m);
    lower_.setIdentity(m, m);
    scaled_lower_.setZero(m, m);
    pivots_.setZero(m);
    scaled_pivots_.setZero(m);
    z_.setZero(m);
  }
  void reset() {
    this->resetCommon();
    lower_.setIdentity();
    pivots_.setZero();
  }
  void addRankOne(const VectorX<Scalar>& w, const Scalar& d, int begin, int count) {
    this->addToDiagonal(w, d, begin, count);
    const int end = begin + count;
    z_.segment(begin, count) = w.segment(begin, count);
    // A pivot entry at rounding level of the update is treated as zero when its column holds nothing
    // yet; otherwise 1/p would fill the column with noise.
    // (Compared squared: |p| ≤ tiny ⇔ p² ≤ tiny², without a square root per joint.)
    const Scalar tiny_factor = Scalar(count) * std::numeric_limits<Scalar>::epsilon();
    const Scalar tiny_squared = tiny_factor * tiny_factor * z_.segment(begin, count).squaredNorm();
    Scalar alpha = Scalar(1) / d;
    for (int j = begin; j < end && alpha > Scalar(0); ++j) {
      const Scalar p = z_[j];
      const Scalar dj = pivots_[j];
      if (p == Scalar(0) || (p * p <= tiny_squared && !(dj > Scalar(0)))) continue;
      const Scalar d_new = dj + alpha * p * p;
      const Scalar d_new_inv = Scalar(1) / d_new;
      const Scalar beta = alpha * p * d_new_inv;
      alpha = alpha * dj * d_new_inv;  // becomes 0 when the column was empty: the update is fully absorbed
      pivots_[j] = d_new;
      for (int i = j + 1; i < end; ++i) {
        z_[i] -= p * lower_(i, j);
        lower_(i, j) += beta * z_[i];
      }
    }
  }
  void finish() {
    const int m = this->m_;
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
    this->orthonormalizeLost(k);
  }
  void solve(const VectorX<Scalar>& r, VectorX<Scalar>& nu) {
    if (this->thresholds_.damped) {
      reconstruct(this->dense_);
      this->dampedSolve(r, nu);
      return;
    }
    if (this->rank_ == this->m_) {
      nu = r;
      lower_.template triangularView<Eigen::UnitLower>().solveInPlace(nu);
      nu.array() /= pivots_.array();
      lower_.template triangularView<Eigen::UnitLower>().transpose().solveInPlace(nu);
      return;
    }
    reconstruct(this->dense_);
    this->projectedSolve(r, nu);
  }
  /// The pivots D (unscaled) and D̃ = D / S² (what rank is decided on).
  const VectorX<Scalar>& pivots() const { return pivots_; }
  const VectorX<Scalar>& scaledPivots() const { return scaled_pivots_; }
  const MatrixX<Scalar>& unitLower() const { return lower_; }
  void reconstruct(MatrixX<Scalar>& l) const {
    scaled_lower_ = lower_ * pivots_.asDiagonal();
    l.noalias() = scaled_lower_ * lower_.transpose();
  }

 private:
  MatrixX<Scalar> lower_;
  mutable MatrixX<Scalar> scaled_lower_;  // scratch of reconstruct()
  VectorX<Scalar> pivots_, scaled_pivots_, z_;
};

}  // namespace vereshchagin
