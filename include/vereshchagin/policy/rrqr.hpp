#pragma once
// Rrqr: L is accumulated densely (m²/2 per joint), unit-scaled at the base and factored by column-
// pivoted Householder QR, which reveals the rank in practice (|r_kk| decay tracks the eigenvalues of
// the symmetric L̃). For symmetric L̃ the trailing columns of Q span its null space. Full-rank tasks are
// solved through the QR; singular ones by the projected solve of the base (Eigen's
// ColPivHouseholderQR::solve would ignore the threshold and enforce lost directions).

#include <Eigen/QR>

#include "vereshchagin/policy/coupling_policy_base.hpp"

namespace vereshchagin {

template <typename ScalarT, int MaxRowsT = Eigen::Dynamic>
class Rrqr : public CouplingPolicyBase<Rrqr<ScalarT, MaxRowsT>, ScalarT, MaxRowsT> {
  using Base = CouplingPolicyBase<Rrqr<ScalarT, MaxRowsT>, ScalarT, MaxRowsT>;
  friend Base;

 public:
  using typename Base::Matrix;
  using typename Base::Scalar;
  using typename Base::TermVector;
  using typename Base::Vector;
  /// dense_ is L itself (the projected and damped solves need not reconstruct it).
  static constexpr bool kKeepsDenseL = true;

  void resize(int m) {
    this->resizeBase(m);
    scaled_.setZero(m, m);
    q_.setZero(m, m);
    qr_.compute(Matrix::Identity(m, m));  // sizes it (a copied QR(m, m) carries uninitialised members)
    pivots_.setZero(m);
    workspace_.setZero(m);
    tmp_.setZero(m);
  }
  void setZero() {
    this->setZeroBase();
    this->dense_.setZero();
  }
  /// L += σ w wᵀ on the rows [begin, begin + w.size()).
  void rankUpdate(const TermVector& w, const Scalar& sigma, int begin) {
    this->addToDiagonal(w, sigma, begin);
    const int count = static_cast<int>(w.size());
    for (int b = 0; b < count; ++b) {
      const Scalar sigma_wb = sigma * w[b];
      for (int a = 0; a < count; ++a) this->dense_(begin + a, begin + b) += w[a] * sigma_wb;
    }
  }
  /// Pivoted QR of L̃: rank, status and the lost combinations.
  void compute() {
    const int m = this->m_;
    this->computeScaling();
    // L̃ = S⁻¹ L S⁻¹ (tmp_ holds S⁻¹ until the solve).
    for (int i = 0; i < m; ++i) tmp_[i] = Scalar(1) / this->scale_[i];
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) scaled_(i, j) = tmp_[i] * this->dense_(i, j) * tmp_[j];
    qr_.compute(scaled_);
    // |r_kk| estimate the eigenvalues of L̃ (to a modest factor): good for rank, reported as such.
    pivots_ = qr_.matrixQR().diagonal().cwiseAbs();
    this->classify(pivots_);
    const int k = m - this->rank_;
    qr_.householderQ().evalTo(q_, workspace_);
    for (int a = 0; a < k; ++a)
      this->null_.col(a) = tmp_.cwiseProduct(q_.col(this->rank_ + a));  // S⁻¹ q
    this->finishLost(k);
  }
  /// |r_kk| of the pivoted QR of the unit-scaled L (pivot order): rank-revealing estimates, not
  /// eigenvalues.
  const Vector& pivotMagnitudes() const { return pivots_; }

 private:
  // L̃ = Q R Pᵀ: ν = S⁻¹ P R⁻¹ Qᵀ S⁻¹ r (by hand: QR::solve allocates; plain loops, since Eigen's
  // dynamic-size product and triangular solve are out-of-line calls that cost more than their m² flops).
  void solveFullRank(const Vector& r, Vector& nu) {
    const int m = this->m_;
    const Matrix& qr = qr_.matrixQR();
    for (int i = 0; i < m; ++i) tmp_[i] = r[i] / this->scale_[i];
    for (int j = 0; j < m; ++j) {  // Qᵀ S⁻¹ r
      Scalar sum = q_(0, j) * tmp_[0];
      for (int i = 1; i < m; ++i) sum += q_(i, j) * tmp_[i];
      workspace_[j] = sum;
    }
    for (int j = m - 1; j >= 0; --j) {  // R⁻¹, by back substitution column by column (contiguous)
      workspace_[j] /= qr(j, j);
      for (int i = 0; i < j; ++i) workspace_[i] -= qr(i, j) * workspace_[j];
    }
    nu.resize(m);
    const auto& permutation = qr_.colsPermutation().indices();
    for (int j = 0; j < m; ++j) {
      const int i = static_cast<int>(permutation[j]);
      nu[i] = workspace_[j] / this->scale_[i];
    }
  }
  void reconstruct(Matrix& l) const { l = this->dense_; }

  Matrix scaled_, q_;
  Eigen::ColPivHouseholderQR<Matrix> qr_;
  Vector pivots_, workspace_, tmp_;
};

}  // namespace vereshchagin
