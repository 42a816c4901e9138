#pragma once
// CouplingPolicyBase: what every coupling-matrix policy shares (a CRTP base, as Eigen's
// decompositions share SolverBase): the storage of the stream it is fed, unit scaling, the two
// relative thresholds, the solve skeleton (damped → full rank → projected), the projected solve used
// once directions are lost, and the damped solve. A policy derived from it implements only its
// factorisation (see policy/policy_contract.hpp and docs/solver.md).
//
// The coupling matrix L = Σ_i σ_i w_i w_iᵀ (m×m, positive semi-definite) arrives one rank-one term
// per joint during the solver's inward sweep. L mixes units (force rows against moment rows), so every
// rank decision is made on the unit-scaled L̃ = S⁻¹ L S⁻¹ with S = √diag(L), where eigenvalues λ̃ are
// compared with the largest one (CouplingThresholds), and each row's own diagonal is compared with
// the largest diagonal in the same way (computeScaling), so a row whose mobility vanishes is not hidden
// by the scaling. Solves are Euclidean in the rows as written: ν = (P L P)⁺ r with P the projector off
// the lost directions, which is L⁺ r when L is exactly singular (the minimum-norm least-squares answer).

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "vereshchagin/policy/coupling_thresholds.hpp"
#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

namespace detail {

/// The state and the computations every policy shares that do not depend on the policy (compiled
/// once per Scalar and MaxRows; vereshchagin/precompiled.hpp instantiates it for double).
template <typename ScalarT, int MaxRowsT>
class CouplingCore {
 public:
  using Scalar = ScalarT;
  /// The largest number of constraint rows (Eigen::Dynamic: any; a number: storage on the stack).
  static constexpr int MaxRows = MaxRowsT;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, MaxRows, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, 0, MaxRows, MaxRows>;
  /// The rank-one term's vector: a contiguous segment of any vector, not copied.
  using TermVector = Eigen::Ref<const VectorX<Scalar>>;

  /// Throws std::invalid_argument unless 0 ≤ lost < 1 and lost ≤ near_singular < 1: with a NaN every
  /// comparison would fail and every task come out of rank 0, without an error.
  void setThresholds(const CouplingThresholds<Scalar>& t) {
    if (!(t.lost >= Scalar(0) && t.lost < Scalar(1)))
      throw std::invalid_argument("CouplingThresholds: lost must be a relative threshold in [0, 1)");
    if (!(t.near_singular >= t.lost && t.near_singular < Scalar(1)))
      throw std::invalid_argument("CouplingThresholds: near_singular must be in [lost, 1)");
    thresholds_ = t;
  }
  const CouplingThresholds<Scalar>& thresholds() const { return thresholds_; }
  /// m, the number of constraint rows.
  int rows() const { return m_; }

 protected:
  void assertComputed(const char* what) const {
    (void)what;
    assert(computed_ && "coupling policy: compute() must run before rank(), info(), scaling(), lostCombinations(), "
                        "reconstructedMatrix() or solve()");
  }
  /// Sizes the shared storage (set-up; allocates unless MaxRows is fixed). Throws std::invalid_argument
  /// for m < 0 or m > MaxRows (HybridDynamics checks both before, with a ModelError).
  void resizeBase(int m);
  /// Starts a new matrix L = 0.
  void setZeroBase() {
    diag_.setZero();
    rank_ = m_;
    status_ = CouplingStatus::FullRank;
    computed_ = false;
  }
  /// diag(L) += σ w² on the rows [begin, begin + w.size()).
  void addToDiagonal(const TermVector& w, const Scalar& sigma, int begin) {
    // Every rankUpdate starts here; the loops below index raw pointers, past Eigen's own checks.
    assert(begin >= 0 && begin + w.size() <= m_ && "coupling policy: rankUpdate's rows lie outside [0, m)");
    noteDerivatives(sigma);
    matchDerivativeSizes(diag_, like_);
    addScaledSquares(diag_.data() + begin, w.data(), w.size(), sigma);
  }
  // d += σ w² entry by entry. A plain loop: for the few rows of a task, a dynamic-size Eigen expression
  // costs more in set-up than in arithmetic (callgrind); __restrict (d and w never overlap) spares it
  // the run-time overlap check before the loop.
  static void addScaledSquares(Scalar* __restrict d, const Scalar* __restrict w, Eigen::Index count,
                               const Scalar sigma) {
    for (Eigen::Index k = 0; k < count; ++k) d[k] += sigma * (w[k] * w[k]);
  }
  /// For AutoDiff scalars: remembers a value with the stream's derivative size, so that storage that
  /// started as plain zeros can be given derivatives of that size (matchDerivativeSize) before it is
  /// combined with the stream. Nothing for plain scalars.
  void noteDerivatives(const Scalar& x) {
    if constexpr (!std::is_arithmetic<Scalar>::value) {
      matchDerivativeSize(like_, x);
    } else {
      (void)x;
    }
  }
  /// Gives every shared matrix derivatives of the stream's size (AutoDiff; nothing for plain scalars).
  void matchSharedDerivatives() {
    matchDerivativeSizes(diag_, like_);
    matchDerivativeSizes(scale_, like_);
    matchDerivativeSizes(null_, like_);
    matchDerivativeSizes(dense_, like_);
  }
  /// S = √diag(L). Unit scaling alone would normalise away a row whose mobility vanishes (its
  /// diagonal, the inverse effective mass along that row, tends to zero), so each row is also judged
  /// by its own diagonal against the largest one: a row at or below `lost` of it is not amplified (it
  /// gets the largest S and so stays at the bottom of the spectrum), and one below `near_singular` of
  /// it makes the task near singular.
  void computeScaling();
  /// Rank and status from scaled eigenvalue estimates (any order).
  void classify(const Vector& lambda);
  /// Orthonormalises the first k columns of null_ in place (modified Gram–Schmidt, twice for accuracy),
  /// and marks the factorisation done: the last step of every policy's compute().
  void finishLost(int k);
  /// ν = (P L P)⁺ r, P = 1 − N Nᵀ with N the lost combinations; needs dense_ = L. Solved as
  /// (P L P + c N Nᵀ) ν = P r, which is positive definite when the lost set is complete; c = max diag L.
  void projectedSolve(const Vector& r, Vector& nu);
  /// Damped least squares (thresholds().damped) in the unit-scaled metric, so that the damping does
  /// not depend on units: with S⁻¹ L S⁻¹ = V Λ Vᵀ, ν = S⁻¹ V diag(λ / (λ² + μ²)) Vᵀ S⁻¹ r and
  /// μ = near_singular · λ_max. Needs dense_ = L and the scaling.
  void dampedSolve(const Vector& r, Vector& nu);

  CouplingThresholds<Scalar> thresholds_;
  Scalar like_ = Scalar(0);  // AutoDiff: a zero with the stream's derivative size (noteDerivatives)
  int m_ = 0;
  int rank_ = 0;
  bool weak_row_ = false;
  bool computed_ = false;
  CouplingStatus status_ = CouplingStatus::FullRank;
  Vector diag_, scale_, rhs_, col_, work_;
  Matrix null_, dense_, projected_;
  Eigen::LDLT<Matrix> ldlt_;
  Eigen::JacobiSVD<Matrix> scaled_svd_;  // of the unit-scaled L, for the damped solve
};

}  // namespace detail

template <typename Derived, typename ScalarT, int MaxRowsT>
class CouplingPolicyBase : public detail::CouplingCore<ScalarT, MaxRowsT> {
  using Core = detail::CouplingCore<ScalarT, MaxRowsT>;

 public:
  using typename Core::Matrix;
  using typename Core::Scalar;
  using typename Core::TermVector;
  using typename Core::Vector;

  /// Number of kept directions.
  int rank() const {
    this->assertComputed("rank");
    return this->rank_;
  }
  CouplingStatus info() const {
    this->assertComputed("info");
    return this->status_;
  }
  /// The diagonal scaling S (S⁻¹ L S⁻¹ is what ranks are decided on).
  const Vector& scaling() const {
    this->assertComputed("scaling");
    return this->scale_;
  }
  /// Orthonormal basis of the lost combinations of rows, in constraint space (m × (m − rank)).
  Eigen::Block<const Matrix, Eigen::Dynamic, Eigen::Dynamic, true> lostCombinations() const {
    this->assertComputed("lostCombinations");
    return this->null_.leftCols(this->m_ - this->rank_);
  }
  /// L itself, for diagnostics and tests (m × m).
  void reconstructedMatrix(Matrix& l) const {
    this->assertComputed("reconstructedMatrix");
    derived().reconstruct(l);
  }

  /// ν = (P L P)⁺ r: damped least squares if thresholds().damped, the policy's own solve when nothing
  /// is lost, else the projected solve. Never allocates.
  void solve(const Vector& r, Vector& nu) {
    this->assertComputed("solve");
    assert(r.size() == this->m_ && "coupling policy: solve's r must have m entries");
    if (this->thresholds_.damped) {
      prepareDense();
      this->dampedSolve(r, nu);
    } else if (this->rank_ == this->m_) {
      derived().solveFullRank(r, nu);
    } else {
      prepareDense();
      this->projectedSolve(r, nu);
    }
  }

 protected:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
  Derived& derived() { return static_cast<Derived&>(*this); }

  /// dense_ = L for the projected and damped solves (a policy that accumulates L densely keeps it there).
  void prepareDense() {
    if constexpr (!Derived::kKeepsDenseL) derived().reconstruct(this->dense_);
  }
};

// --- CouplingCore's members ---------------------------------------------------------------------------

template <typename Scalar, int MaxRows>
void detail::CouplingCore<Scalar, MaxRows>::resizeBase(int m) {
  if (m < 0 || (MaxRows != Eigen::Dynamic && m > MaxRows))
    throw std::invalid_argument("coupling policy: resize(" + std::to_string(m) + "): the row count must be in [0, " +
                                (MaxRows == Eigen::Dynamic ? std::string("any") : std::to_string(MaxRows)) + "]");
  m_ = m;
  diag_.setZero(m);
  scale_.setOnes(m);
  null_.setZero(m, m);
  dense_.setZero(m, m);
  projected_.setZero(m, m);
  // Sizes the LDLT's storage by factoring the identity once: LDLT(m) would leave its stored norm
  // uninitialised, and copying that into ldlt_ reads an indeterminate value. (Not for m = 0: Eigen's
  // SVD asserts on an empty matrix, and nothing reads either then.)
  if (m > 0) ldlt_.compute(Matrix::Identity(m, m));
  // Sized by decomposing the identity once, like ldlt_ (assigning a JacobiSVD(m, m, options) copies
  // members it leaves uninitialised: gcc warns for fixed maximum sizes).
  if (m > 0) scaled_svd_.compute(Matrix::Identity(m, m), Eigen::ComputeFullV);
  rhs_.setZero(m);
  col_.setZero(m);
  work_.setZero(m);
  rank_ = m;
  computed_ = false;
}

template <typename Scalar, int MaxRows>
void detail::CouplingCore<Scalar, MaxRows>::computeScaling() {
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

template <typename Scalar, int MaxRows>
void detail::CouplingCore<Scalar, MaxRows>::classify(const Vector& lambda) {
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

template <typename Scalar, int MaxRows>
void detail::CouplingCore<Scalar, MaxRows>::finishLost(int k) {
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 0; j < k; ++j) {
      for (int i = 0; i < j; ++i) null_.col(j) -= null_.col(i).dot(null_.col(j)) * null_.col(i);
      const Scalar n = null_.col(j).norm();
      if (n > Scalar(0)) null_.col(j) /= n;
    }
  }
  computed_ = true;
}

template <typename Scalar, int MaxRows>
void detail::CouplingCore<Scalar, MaxRows>::projectedSolve(const Vector& r, Vector& nu) {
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

template <typename Scalar, int MaxRows>
void detail::CouplingCore<Scalar, MaxRows>::dampedSolve(const Vector& r, Vector& nu) {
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

}  // namespace vereshchagin
