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
    if (m > 0) qr_.compute(Matrix::Identity(m, m));  // sizes it (a copied QR(m, m) carries uninitialised members)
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
    for (int b = 0; b < count; ++b) addScaled(&this->dense_(begin, begin + b), w.data(), count, sigma * w[b]);
  }
  /// Pivoted QR of L̃: rank, status and the lost combinations.
  void compute() {
    const int m = this->m_;
    this->computeScaling();
    // L̃ = S⁻¹ L S⁻¹ (tmp_ keeps S⁻¹ for the lost combinations).
    for (int i = 0; i < m; ++i) tmp_[i] = Scalar(1) / this->scale_[i];
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) scaled_(i, j) = tmp_[i] * this->dense_(i, j) * tmp_[j];
    qr_.compute(scaled_);
    // |r_kk| estimate the eigenvalues of L̃ (to a modest factor): good for rank, reported as such.
    pivots_ = qr_.matrixQR().diagonal().cwiseAbs();
    this->classify(pivots_);
    const int k = m - this->rank_;
    if (k > 0) {  // Q only for the lost combinations: the full-rank solve applies the reflectors themselves
      qr_.householderQ().evalTo(q_, workspace_);
      for (int a = 0; a < k; ++a)
        this->null_.col(a) = tmp_.cwiseProduct(q_.col(this->rank_ + a));  // S⁻¹ q
    }
    this->finishLost(k);
  }
  /// |r_kk| of the pivoted QR of the unit-scaled L (pivot order): rank-revealing estimates, not
  /// eigenvalues.
  const Vector& pivotMagnitudes() const { return pivots_; }

 private:
  // L̃ = Q R Pᵀ: ν = S⁻¹ P R⁻¹ Qᵀ S⁻¹ r (by hand: QR::solve allocates; plain loops, since Eigen's
  // dynamic-size product and triangular solve are out-of-line calls that cost more than their m² flops).
  // Qᵀ = H_{m−1} ⋯ H_0 is applied reflector by reflector, H_j = I − τ_j v_j v_jᵀ with v_j = (0, …, 0, 1,
  // QR(j+1:m, j)): as many flops as a product with Q, without forming Q (which cost more than the solve).
  void solveFullRank(const Vector& r, Vector& nu) {
    const int m = this->m_;
    const Matrix& qr = qr_.matrixQR();
    const auto& tau = qr_.hCoeffs();
    for (int i = 0; i < m; ++i) workspace_[i] = r[i] / this->scale_[i];
    for (int j = 0; j < m; ++j) {  // Qᵀ S⁻¹ r
      Scalar projection = workspace_[j];
      for (int i = j + 1; i < m; ++i) projection += qr(i, j) * workspace_[i];
      projection *= tau[j];
      workspace_[j] -= projection;
      for (int i = j + 1; i < m; ++i) workspace_[i] -= projection * qr(i, j);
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
  // y += f x over `count` entries (a column of L and w never overlap: __restrict spares the compiler
  // its run-time overlap check before each of these short loops).
  static void addScaled(Scalar* __restrict y, const Scalar* __restrict x, int count, const Scalar f) {
    for (int a = 0; a < count; ++a) y[a] += x[a] * f;
  }

  Matrix scaled_, q_;
  Eigen::ColPivHouseholderQR<Matrix> qr_;
  Vector pivots_, workspace_, tmp_;
};

}  // namespace vereshchagin
