#pragma once
// Svd: the accurate policy. It never forms L: each joint's term is appended as a row w/√D to an upper-
// triangular square-root factor R (RᵀR = L) with Givens rotations, and at the base the SVD of the
// unit-scaled R̃ = R S⁻¹ gives σ̃ = √λ̃ with full relative accuracy, down to λ̃/λ̃_max ≈ 1e-30 where an
// SVD of L itself fails below ≈ 1e-16. Rank, lost directions and the minimum-norm solve come from it.
// The SVD is our one-sided Jacobi (one_sided_jacobi_svd.hpp): a full decomposition on every call, at
// about half the cost of Eigen's two-sided JacobiSVD on the same 6 × 6 factor.

#include <cmath>

#include "vereshchagin/policy/coupling_common.hpp"
#include "vereshchagin/policy/one_sided_jacobi_svd.hpp"

namespace vereshchagin {

template <typename ScalarT>
class Svd : public detail::CouplingCommon<ScalarT> {
  using Base = detail::CouplingCommon<ScalarT>;

 public:
  using Scalar = ScalarT;

  void resize(int m) {
    this->resizeCommon(m);
    factor_.setZero(m, m);
    scaled_.setZero(m, m);
    row_.setZero(m);
    svd_.resize(m);
    lambda_.setZero(m);
    tmp_.setZero(m);
    scaled_rhs_.setZero(m);
  }
  void reset() {
    this->resetCommon();
    factor_.setZero();
  }
  void addRankOne(const VectorX<Scalar>& w, const Scalar& d, int begin, int count) {
    using std::sqrt;
    this->addToDiagonal(w, d, begin, count);
    const int end = begin + count;
    row_.segment(begin, count) = w.segment(begin, count) / sqrt(d);
    for (int j = begin; j < end; ++j) {
      const Scalar z = row_[j];
      if (z == Scalar(0)) continue;
      const Scalar rjj = factor_(j, j);
      const Scalar r = sqrt(rjj * rjj + z * z);
      const Scalar c = rjj / r, s = z / r;
      factor_(j, j) = r;
      for (int k = j + 1; k < end; ++k) {
        const Scalar t = c * factor_(j, k) + s * row_[k];
        row_[k] = c * row_[k] - s * factor_(j, k);
        factor_(j, k) = t;
      }
    }
  }
  void finish() {
    const int m = this->m_;
    this->computeScaling();
    scaled_ = factor_ * this->scale_.cwiseInverse().asDiagonal();
    svd_.compute(scaled_);
    lambda_ = svd_.singularValues().cwiseAbs2();
    this->classify(lambda_);
    const int k = m - this->rank_;
    for (int a = 0; a < k; ++a)
      this->null_.col(a) = this->scale_.cwiseInverse().cwiseProduct(svd_.matrixV().col(this->rank_ + a));
    this->orthonormalizeLost(k);
  }
  void solve(const VectorX<Scalar>& r, VectorX<Scalar>& nu) {
    if (this->thresholds_.damped) {
      reconstruct(this->dense_);
      this->dampedSolve(r, nu);
      return;
    }
    if (this->rank_ == this->m_) {  // L⁻¹ r = S⁻¹ Ṽ Σ̃⁻² Ṽᵀ S⁻¹ r
      scaled_rhs_ = r.cwiseQuotient(this->scale_);
      tmp_.noalias() = svd_.matrixV().transpose() * scaled_rhs_;
      tmp_.array() /= lambda_.array();
      nu.noalias() = svd_.matrixV() * tmp_;
      nu.array() /= this->scale_.array();
      return;
    }
    reconstruct(this->dense_);
    this->projectedSolve(r, nu);
  }
  /// Eigenvalues λ̃ of the unit-scaled L, descending (the squares of the singular values of R̃).
  const VectorX<Scalar>& scaledEigenvalues() const { return lambda_; }
  /// The square-root factor R (upper triangular, RᵀR = L).
  const MatrixX<Scalar>& squareRootFactor() const { return factor_; }
  void reconstruct(MatrixX<Scalar>& l) const { l.noalias() = factor_.transpose() * factor_; }

 private:
  MatrixX<Scalar> factor_, scaled_;
  VectorX<Scalar> row_, lambda_, tmp_, scaled_rhs_;
  detail::OneSidedJacobiSvd<Scalar> svd_;
};

}  // namespace vereshchagin
