#pragma once
// Rrqr: L is accumulated densely (m²/2 per joint), unit-scaled at the base and factored by column-
// pivoted Householder QR, which reveals the rank in practice (|r_kk| decay tracks the eigenvalues of
// the symmetric L̃). For symmetric L̃ the trailing columns of Q span its null space. Full-rank tasks are
// solved through the QR; singular ones by the projected solve of coupling_common.hpp (Eigen's
// ColPivHouseholderQR::solve would ignore the threshold and enforce lost directions).

#include <Eigen/QR>

#include "vereshchagin/policy/coupling_common.hpp"

namespace vereshchagin {

template <typename ScalarT>
class Rrqr : public detail::CouplingCommon<ScalarT> {
 public:
  using Scalar = ScalarT;

  void resize(int m) {
    this->resizeCommon(m);
    scaled_.setZero(m, m);
    q_.setZero(m, m);
    qr_ = Eigen::ColPivHouseholderQR<MatrixX<Scalar>>(m, m);
    pivots_.setZero(m);
    workspace_.setZero(m);
    tmp_.setZero(m);
  }
  void reset() {
    this->resetCommon();
    this->dense_.setZero();
  }
  void addRankOne(const VectorX<Scalar>& w, const Scalar& d, int begin, int count) {
    this->addToDiagonal(w, d, begin, count);
    const auto ws = w.segment(begin, count);
    this->dense_.block(begin, begin, count, count).noalias() += (ws / d) * ws.transpose();
  }
  void finish() {
    const int m = this->m_;
    this->computeScaling();
    scaled_ = this->scale_.cwiseInverse().asDiagonal() * this->dense_ * this->scale_.cwiseInverse().asDiagonal();
    qr_.compute(scaled_);
    // |r_kk| estimate the eigenvalues of L̃ (to a modest factor): good for rank, reported as such.
    pivots_ = qr_.matrixQR().diagonal().cwiseAbs();
    this->classify(pivots_);
    const int k = m - this->rank_;
    qr_.householderQ().evalTo(q_, workspace_);
    for (int a = 0; a < k; ++a)
      this->null_.col(a) = this->scale_.cwiseInverse().cwiseProduct(q_.col(this->rank_ + a));
    this->orthonormalizeLost(k);
  }
  void solve(const VectorX<Scalar>& r, VectorX<Scalar>& nu) {
    if (this->thresholds_.damped) {
      this->dampedSolve(r, nu);
      return;
    }
    if (this->rank_ == this->m_) {  // L̃ = Q R Pᵀ: ν = S⁻¹ P R⁻¹ Qᵀ S⁻¹ r (by hand: QR::solve allocates)
      tmp_ = r.cwiseQuotient(this->scale_);
      workspace_.noalias() = q_.transpose() * tmp_;
      qr_.matrixQR().template triangularView<Eigen::Upper>().solveInPlace(workspace_);
      nu.noalias() = qr_.colsPermutation() * workspace_;
      nu.array() /= this->scale_.array();
      return;
    }
    this->projectedSolve(r, nu);
  }
  /// |r_kk| of the pivoted QR of the unit-scaled L (pivot order): rank-revealing estimates, not
  /// eigenvalues.
  const VectorX<Scalar>& pivotMagnitudes() const { return pivots_; }
  void reconstruct(MatrixX<Scalar>& l) const { l = this->dense_; }

 private:
  MatrixX<Scalar> scaled_, q_;
  Eigen::ColPivHouseholderQR<MatrixX<Scalar>> qr_;
  VectorX<Scalar> pivots_, workspace_, tmp_;
};

}  // namespace vereshchagin
