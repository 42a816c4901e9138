#pragma once
// What every coupling-matrix policy shares: the stream it is fed, unit scaling, the two relative
// thresholds, and the projected solve used once directions are lost.
//
// The coupling matrix L = Σ_i w_i w_iᵀ / D_i (m×m, positive semi-definite) arrives one rank-one term
// per joint during the solver's inward sweep. L mixes units (force rows against moment rows), so every
// rank decision is made on the unit-scaled L̃ = S⁻¹ L S⁻¹ with S = √diag(L), where eigenvalues λ̃ are
// compared with the largest one:
//   λ̃ ≤ lost · λ̃_max           the direction is lost: dropped, never enforced;
//   λ̃ < near_singular · λ̃_max  the direction is kept but the task is reported near singular;
// and each row's own diagonal is compared with the largest diagonal in the same way (see
// computeScaling), so a row whose mobility vanishes is not hidden by the scaling.
// Solves are Euclidean in the rows as written: ν = (P L P)⁺ r with P the projector off the lost
// directions, which is L⁺ r when L is exactly singular (the minimum-norm least-squares answer).

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

/// Relative thresholds on the eigenvalues of the unit-scaled coupling matrix (see coupling_common.hpp).
template <typename Scalar>
struct CouplingThresholds {
  Scalar lost = Scalar(1e-11);
  Scalar near_singular = Scalar(1e-6);
  /// Optional damped least squares instead of exact enforcement, on the unit-scaled L̃ = S⁻¹LS⁻¹:
  /// ν = S⁻¹ (L̃² + μ²)⁻¹ L̃ S⁻¹ r with μ = near_singular · λ̃_max. Continuous and bounded through
  /// singularities, at the price of meeting each direction only to within (μ/λ̃)² of its row. Rank
  /// and status are reported as without damping.
  bool damped = false;
};

enum class CouplingStatus {
  FullRank,      ///< every constraint direction is enforced and well conditioned
  NearSingular,  ///< every direction is enforced, but some only just (see near_singular)
  Singular,      ///< some directions are lost: they are dropped, and `unmet` says by how much
};

inline const char* couplingStatusName(CouplingStatus s) {
  switch (s) {
    case CouplingStatus::FullRank: return "full_rank";
    case CouplingStatus::NearSingular: return "near_singular";
    case CouplingStatus::Singular: return "singular";
  }
  return "?";
}

namespace detail {

/// State and helpers shared by the policies. All storage is sized in resize(m); nothing below
/// allocates afterwards as long as m stays the same.
template <typename Scalar>
class CouplingCommon {
 public:
  void setThresholds(const CouplingThresholds<Scalar>& t) { thresholds_ = t; }
  const CouplingThresholds<Scalar>& thresholds() const { return thresholds_; }
  int size() const { return m_; }
  int rank() const { return rank_; }
  CouplingStatus status() const { return status_; }
  /// The diagonal scaling S (S⁻¹ L S⁻¹ is what ranks are decided on).
  const VectorX<Scalar>& scaling() const { return scale_; }
  /// Orthonormal basis of the lost directions in constraint space (m × (m − rank)).
  Eigen::Block<const MatrixX<Scalar>, Eigen::Dynamic, Eigen::Dynamic, true> lostDirections() const {
    return null_.leftCols(m_ - rank_);
  }

 protected:
  void resizeCommon(int m) {
    m_ = m;
    diag_.setZero(m);
    scale_.setOnes(m);
    null_.setZero(m, m);
    dense_.setZero(m, m);
    projected_.setZero(m, m);
    // Sizes the LDLT's storage by factoring the identity once: LDLT(m) would leave its stored norm
    // uninitialised, and copying that into ldlt_ reads an indeterminate value.
    ldlt_.compute(MatrixX<Scalar>::Identity(m, m));
    scaled_svd_ = Eigen::JacobiSVD<MatrixX<Scalar>>(m, m, Eigen::ComputeFullV);
    rhs_.setZero(m);
    col_.setZero(m);
    work_.setZero(m);
    rank_ = m;
  }
  void resetCommon() {
    diag_.setZero();
    rank_ = m_;
    status_ = CouplingStatus::FullRank;
  }
  /// diag(L) += w² / d on the support [begin, begin + count).
  template <typename W>
  void addToDiagonal(const Eigen::MatrixBase<W>& w, const Scalar& d, int begin, int count) {
    diag_.segment(begin, count) += w.segment(begin, count).cwiseAbs2() / d;
  }
  /// S = √diag(L). Unit scaling alone would normalise away a row whose mobility vanishes (its
  /// diagonal, the inverse effective mass along that row, tends to zero), so each row is also judged
  /// by its own diagonal against the largest one: a row at or below `lost` of it is not amplified (it
  /// gets the largest S and so stays at the bottom of the spectrum), and one below `near_singular` of
  /// it makes the task near singular.
  void computeScaling() {
    using std::sqrt;
    const Scalar max_diag = m_ > 0 ? diag_.maxCoeff() : Scalar(0);
    const Scalar floor_scale = max_diag > Scalar(0) ? sqrt(max_diag) : Scalar(1);
    weak_row_ = false;
    for (int j = 0; j < m_; ++j) {
      const bool kept = diag_[j] > thresholds_.lost * max_diag;
      scale_[j] = kept ? sqrt(diag_[j]) : floor_scale;
      if (kept && diag_[j] < thresholds_.near_singular * max_diag) weak_row_ = true;
    }
  }
  /// Rank and status from scaled eigenvalue estimates (any order), largest = `largest`.
  template <typename V>
  void classify(const Eigen::MatrixBase<V>& lambda) {
    const Scalar largest = m_ > 0 ? lambda.maxCoeff() : Scalar(0);
    rank_ = 0;
    bool near = false;
    for (int k = 0; k < m_; ++k) {
      if (largest > Scalar(0) && lambda[k] > thresholds_.lost * largest) {
        ++rank_;
        if (lambda[k] < thresholds_.near_singular * largest) near = true;
      }
    }
    near = near || weak_row_;
    status_ = rank_ < m_ ? CouplingStatus::Singular : (near ? CouplingStatus::NearSingular : CouplingStatus::FullRank);
  }
  /// Orthonormalises the first k columns of null_ in place (modified Gram–Schmidt, twice for accuracy).
  void orthonormalizeLost(int k) {
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < j; ++i) null_.col(j) -= null_.col(i).dot(null_.col(j)) * null_.col(i);
        const Scalar n = null_.col(j).norm();
        if (n > Scalar(0)) null_.col(j) /= n;
      }
    }
  }
  /// ν = (P L P)⁺ r, P = 1 − N Nᵀ with N = lostDirections(); needs dense_ = L. Solved as
  /// (P L P + c N Nᵀ) ν = P r, which is positive definite when the lost set is complete; c = max diag L.
  template <typename R, typename Nu>
  void projectedSolve(const Eigen::MatrixBase<R>& r, Eigen::MatrixBase<Nu>& nu) {
    const int k = m_ - rank_;
    const auto n = null_.leftCols(k);
    const Scalar c = diag_.maxCoeff() > Scalar(0) ? diag_.maxCoeff() : Scalar(1);
    // projected_ = P L P + c N Nᵀ, built without temporaries: L − N(NᵀL) − (LN)Nᵀ + N(NᵀLN)Nᵀ + c NNᵀ.
    projected_ = dense_;
    rhs_.head(k).noalias() = n.transpose() * r;  // reuse rhs_ as scratch of size ≥ k
    for (int a = 0; a < k; ++a) {
      // L N_a
      col_.noalias() = dense_ * n.col(a);
      const Scalar nln = n.col(a).dot(col_);
      projected_.noalias() -= col_ * n.col(a).transpose();
      projected_.noalias() -= n.col(a) * col_.transpose();
      // + (nln + c) N_a N_aᵀ + Σ_{b<a} (N_bᵀ L N_a)(N_a N_bᵀ + N_b N_aᵀ) = N_a vᵀ + v N_aᵀ with
      // v = (nln + c)/2 N_a + Σ_{b<a} (N_bᵀ L N_a) N_b: two plain outer products. (A scaled or summed
      // outer product is evaluated into a heap temporary by Eigen.)
      work_ = ((nln + c) / Scalar(2)) * n.col(a);
      for (int b = 0; b < a; ++b) work_ += n.col(b).dot(col_) * n.col(b);
      projected_.noalias() += n.col(a) * work_.transpose();
      projected_.noalias() += work_ * n.col(a).transpose();
    }
    ldlt_.compute(projected_);
    col_ = r;
    for (int a = 0; a < k; ++a) col_ -= rhs_[a] * n.col(a);
    nu = ldlt_.solve(col_);
    for (int a = 0; a < k; ++a) nu -= n.col(a).dot(nu) * n.col(a);
  }

  /// Damped least squares (thresholds().damped) in the unit-scaled metric, so that the damping does
  /// not depend on units: with S⁻¹ L S⁻¹ = V Λ Vᵀ, ν = S⁻¹ V diag(λ / (λ² + μ²)) Vᵀ S⁻¹ r and
  /// μ = near_singular · λ_max. Needs dense_ = L and the scaling of finish().
  template <typename R, typename Nu>
  void dampedSolve(const Eigen::MatrixBase<R>& r, Eigen::MatrixBase<Nu>& nu) {
    projected_ = scale_.cwiseInverse().asDiagonal() * dense_ * scale_.cwiseInverse().asDiagonal();
    // L̃ is symmetric positive semi-definite, so its SVD is its eigendecomposition (V = eigenvectors,
    // σ = λ). JacobiSVD of a square matrix runs in preallocated storage; SelfAdjointEigenSolver does
    // not (forming its eigenvectors allocates a Householder workspace on every compute()).
    scaled_svd_.compute(projected_);
    const auto& lambda = scaled_svd_.singularValues();
    const Scalar mu = thresholds_.near_singular * (m_ > 0 ? lambda.maxCoeff() : Scalar(0));
    rhs_ = r.cwiseQuotient(scale_);
    col_.noalias() = scaled_svd_.matrixV().transpose() * rhs_;
    for (int k = 0; k < m_; ++k) {
      const Scalar l = lambda[k] > Scalar(0) ? lambda[k] : Scalar(0);
      const Scalar denominator = l * l + mu * mu;
      col_[k] = denominator > Scalar(0) ? col_[k] * l / denominator : Scalar(0);
    }
    nu.noalias() = scaled_svd_.matrixV() * col_;
    nu.array() /= scale_.array();
  }

  CouplingThresholds<Scalar> thresholds_;
  int m_ = 0;
  int rank_ = 0;
  bool weak_row_ = false;
  CouplingStatus status_ = CouplingStatus::FullRank;
  VectorX<Scalar> diag_, scale_, rhs_, col_, work_;
  MatrixX<Scalar> null_, dense_, projected_;
  Eigen::LDLT<MatrixX<Scalar>> ldlt_;
  Eigen::JacobiSVD<MatrixX<Scalar>> scaled_svd_;  // of the unit-scaled L, for the damped solve
};

}  // namespace detail
}  // namespace vereshchagin
