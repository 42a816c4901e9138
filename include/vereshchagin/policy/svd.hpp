#pragma once
// Svd: the accurate policy. It never forms L: each joint's term is appended as a row √σ wᵀ to an
// upper-triangular square-root factor R (RᵀR = L) with Givens rotations, and at the base the SVD of
// the unit-scaled R̃ = R S⁻¹ gives σ̃ = √λ̃ with full relative accuracy, down to λ̃/λ̃_max ≈ 1e-30 where
// an SVD of L itself fails below ≈ 1e-16. Rank, lost combinations and the minimum-norm solve come from
// it. The SVD is our one-sided Jacobi (one_sided_jacobi_svd.hpp): a full decomposition (Σ and V) on
// every call, at about half the cost of Eigen's two-sided JacobiSVD on the same 6 × 6 factor. A call
// of full rank is decomposed from the rows of R̃ (Jacobi on R̃ᵀ, whose rotated columns end as V Σ, so
// that no rotation is accumulated), with its pairs in round-robin order: a quarter less time for an
// m = 6 call on the KUKA (docs/benchmarks.md). A call that turns out singular or near singular, or
// whose |det R̃| says it may be, is decomposed from the columns with V accumulated, so that its lost
// combinations and its solve are bit for bit those of that one algorithm.
//
// setWarmStart(true) (off by default) starts each call's Jacobi sweeps from the previous call's right
// singular vectors: in a control loop successive factors are close, and the sweeps converge in about
// two thirds as many steps (3.9 against 6.1 on the KUKA trajectory). The stopping test is the same,
// so a full-rank result is the same to rounding (not bit for bit, which is why it is opt-in: by default
// a reused solver is bit-identical to a fresh one). Only a call whose R̃ lies within kWarmStartReach
// of the previous one (Frobenius norm; R̃ has unit columns) starts warm: from farther, the previous V
// saves no sweep, and the call is decomposed exactly as by a fresh solver. A singular call is
// decomposed cold (again, if the warm attempt found it singular; directly, if the previous call was
// singular too), so its lost combinations and projected solve are bit for bit a fresh solver's: that
// solve works in the rows' own units, where L's conditioning amplifies rounding in the lost basis (near
// the stretched KUKA, bases that agreed to 1e-15 gave ν differing by 1e-6 relative).

#include <cmath>
#include <type_traits>

#include "vereshchagin/policy/coupling_policy_base.hpp"
#include "vereshchagin/policy/one_sided_jacobi_svd.hpp"

namespace vereshchagin {

template <typename ScalarT, int MaxRowsT = Eigen::Dynamic>
class Svd : public CouplingPolicyBase<Svd<ScalarT, MaxRowsT>, ScalarT, MaxRowsT> {
  using Base = CouplingPolicyBase<Svd<ScalarT, MaxRowsT>, ScalarT, MaxRowsT>;
  friend Base;

 public:
  using typename Base::Matrix;
  using typename Base::Scalar;
  using typename Base::TermVector;
  using typename Base::Vector;
  static constexpr bool kKeepsDenseL = false;
  /// How far (‖R̃ − R̃_prev‖_F) a warm start reaches. On the KUKA at m = 6, the warm sweeps grow with
  /// the distance: 3.9 below 0.01 (every call of the 1 kHz trajectory is below 0.03), 4.3 at 0.06–0.1,
  /// 4.5 at 0.1–0.15 and 5.2–5.4 from 0.3 on, against 5.4 cold, and a warm sweep costs more (V is
  /// accumulated, and R̃ V_prev formed first).
  static constexpr double kWarmStartReach = 0.1;

  void resize(int m) {
    this->resizeBase(m);
    factor_.setZero(m, m);
    scaled_.setZero(m, m);
    sizePreviousFactor();
    row_.setZero(m);
    svd_.resize(m);
    last_singular_ = false;
    lambda_.setZero(m);
    tmp_.setZero(m);
    scaled_rhs_.setZero(m);
  }
  void setZero() {
    this->setZeroBase();
    factor_.setZero();
  }
  /// L += σ w wᵀ on the rows [begin, begin + w.size()).
  void rankUpdate(const TermVector& w, const Scalar& sigma, int begin) {
    using std::sqrt;
    this->addToDiagonal(w, sigma, begin);
    matchDerivativeSizes(factor_, this->like_);  // AutoDiff only (see coupling_policy_base.hpp)
    const int count = static_cast<int>(w.size());
    const int end = begin + count;
    const Scalar root_sigma = sqrt(sigma);
    for (int k = 0; k < count; ++k) row_[begin + k] = w[k] * root_sigma;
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
  /// SVD of R S⁻¹: rank, status and the lost combinations.
  void compute() {
    const int m = this->m_;
    this->matchSharedDerivatives();
    matchDerivativeSizes(factor_, this->like_);
    this->computeScaling();
    // AutoDiff scalars always decompose cold (one_sided_jacobi_svd.hpp), and the same way as without
    // the warm start.
    const bool near = formScaledFactor(warm_start_ && std::is_arithmetic<Scalar>::value);
    const bool warm = near && !last_singular_ && svd_.hasPrevious();
    const bool from_rows = !warm && mayBeFullRank();
    sweeps_ = warm ? svd_.computeWarm(scaled_, true) : from_rows ? svd_.computeFromRows(scaled_) : svd_.compute(scaled_);
    lambda_ = svd_.singularValues().cwiseAbs2();
    this->classify(lambda_);
    // Singular after a warm start, or not plainly of full rank from the rows: cold after all, so that
    // such a call is decomposed exactly as by a fresh solver (see the file comment).
    if ((warm && this->rank_ < m) || (from_rows && this->status_ != CouplingStatus::FullRank)) {
      sweeps_ += svd_.compute(scaled_);
      lambda_ = svd_.singularValues().cwiseAbs2();
      this->classify(lambda_);
    }
    last_singular_ = this->rank_ < m;
    const int k = m - this->rank_;
    for (int a = 0; a < k; ++a)
      this->null_.col(a) = this->scale_.cwiseInverse().cwiseProduct(svd_.matrixV().col(this->rank_ + a));
    this->finishLost(k);
  }
  /// Eigenvalues λ̃ of the unit-scaled L, descending (the squares of the singular values of R̃).
  const Vector& scaledEigenvalues() const {
    this->assertComputed("scaledEigenvalues");
    return lambda_;
  }
  /// The square-root factor R (upper triangular, RᵀR = L).
  const Matrix& squareRootFactor() const { return factor_; }

  /// Warm start (see the file comment): on, each compute() whose R̃ lies within kWarmStartReach of the
  /// previous call's starts from that call's right singular vectors. Either way the previous call is
  /// forgotten, so the next one is decomposed cold. Turning it on allocates the m × m copy of R̃ it
  /// compares with (the cold path does without it); compute() allocates nothing either way.
  void setWarmStart(bool on) {
    warm_start_ = on;
    last_singular_ = false;
    svd_.forgetPrevious();
    sizePreviousFactor();
  }
  bool warmStart() const { return warm_start_; }
  /// Jacobi sweeps the last compute() took (the last one finds every pair orthogonal; a warm attempt that
  /// found the task singular and the cold decomposition that followed are counted together).
  int sweeps() const { return sweeps_; }

 private:
  // L⁻¹ r = S⁻¹ Ṽ Σ̃⁻² Ṽᵀ S⁻¹ r (plain loops: two dynamic-size matrix-vector products were two
  // out-of-line calls whose set-up cost more than their 2 m² multiplications).
  void solveFullRank(const Vector& r, Vector& nu) {
    const int m = this->m_;
    const Matrix& v = svd_.matrixV();
    nu.resize(m);
    if (m == 0) return;
    for (int i = 0; i < m; ++i) scaled_rhs_[i] = r[i] / this->scale_[i];
    for (int j = 0; j < m; ++j) {
      Scalar sum = v(0, j) * scaled_rhs_[0];
      for (int i = 1; i < m; ++i) sum += v(i, j) * scaled_rhs_[i];
      tmp_[j] = sum / lambda_[j];
    }
    for (int i = 0; i < m; ++i) nu[i] = v(i, 0) * tmp_[0];
    for (int j = 1; j < m; ++j)  // by columns of V (contiguous; at m = 500 rows would miss the cache)
      for (int i = 0; i < m; ++i) nu[i] += v(i, j) * tmp_[j];
    for (int i = 0; i < m; ++i) nu[i] /= this->scale_[i];
  }
  void reconstruct(Matrix& l) const { l.noalias() = factor_.transpose() * factor_; }

  // previous_scaled_ is m × m with the warm start on and empty without it (only the warm start reads it).
  void sizePreviousFactor() {
    const int size = warm_start_ ? this->m_ : 0;
    if (previous_scaled_.rows() != size) previous_scaled_.setZero(size, size);
  }

  // R̃ = R S⁻¹, upper triangle only (the lower one stays zero from resize()). With `track` (the warm
  // start on), the same pass keeps R̃ for the next call and returns whether it lies within
  // kWarmStartReach of the previous call's; otherwise false. (Two loops: a test per entry cost the
  // cold path 50 instructions a call.)
  bool formScaledFactor(bool track) {
    Scalar moved_squared(0);
    for (int j = 0; j < this->m_; ++j) {
      const Scalar inverse = Scalar(1) / this->scale_[j];
      const Scalar* factor = &factor_(0, j);
      Scalar* scaled = &scaled_(0, j);
      if (!track) {
        for (int i = 0; i <= j; ++i) scaled[i] = factor[i] * inverse;
        continue;
      }
      Scalar* previous = &previous_scaled_(0, j);  // sized only with the warm start on
      for (int i = 0; i <= j; ++i) {
        scaled[i] = factor[i] * inverse;
        const Scalar d = scaled[i] - previous[i];
        moved_squared += d * d;
        previous[i] = scaled[i];
      }
    }
    return track && moved_squared <= Scalar(kWarmStartReach * kWarmStartReach);
  }

  // Whether R̃ can be of full rank and well conditioned: its singular values multiply to |det R̃| =
  // Π |R̃_jj|, and its unit columns make σ_max ≥ 1, so a task classified FullRank (every σ² ≥
  // near_singular σ_max²) has Π R̃_jj² ≥ near_singular^m. Below that, the decomposition from the rows
  // would be redone anyway. Underflow only makes the test pass (the bound) or fail (the product) when
  // it should not, which costs time, never accuracy.
  bool mayBeFullRank() const {
    Scalar product(1), bound(1);
    for (int j = 0; j < this->m_; ++j) {
      product *= scaled_(j, j) * scaled_(j, j);
      bound *= this->thresholds_.near_singular;
    }
    return !(product < bound);
  }

  Matrix factor_, scaled_;
  Matrix previous_scaled_;  // R̃ of the previous call with the warm start on (formScaledFactor)
  Vector row_, lambda_, tmp_, scaled_rhs_;
  detail::OneSidedJacobiSvd<Scalar, MaxRowsT> svd_;
  bool warm_start_ = false;
  bool last_singular_ = false;  // the previous compute() was singular: decompose cold directly
  int sweeps_ = 0;
};

}  // namespace vereshchagin
