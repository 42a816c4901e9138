#pragma once
// The singularity report: what a solve revealed about the task — rank, status, the spectrum of the
// unit-scaled coupling matrix, the lost combinations of rows and the wrenches they put on the
// constrained links, which constraint set lost which directions (in words), what could not be met,
// and where along the inward sweep the rank stopped growing.
// Built after compute() from the solver and its policy; allocates (not for the real-time loop), and
// takes O(n m³) for n bodies and m rows.

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "vereshchagin/diagnostics/words.hpp"
#include "vereshchagin/solver/hybrid_dynamics.hpp"

namespace vereshchagin {

/// One lost combination as the wrench it puts on one constraint set's link (in that set's frame).
template <typename Scalar>
struct LostWrench {
  int direction;   ///< column of lost_combinations
  int constraint;  ///< constraint set index
  LinkIndex link;
  ReferenceFrame frame;
  /// A_k n_k: the combination's rows of this set, as a unit-force combination. Exactly zero when it
  /// is zero to rounding (rows of the set that repeat each other), and then named as nothing.
  Force<Scalar> wrench;
};

/// What one constraint set lost: the part of the lost subspace that lies on this set's rows, and the
/// wrenches it puts on the set's link. A set appears in SingularityReport::lost_by_set only when some
/// lost combination touches its rows; a set with none lost nothing.
template <typename Scalar>
struct LostOnSet {
  int constraint = 0;  ///< constraint set index, in the order the sets were given
  LinkIndex link;
  ReferenceFrame frame = ReferenceFrame::Base;
  /// Orthonormal basis (m_k × j) of the lost combinations restricted to this set's rows: the span of
  /// the rows of lost_combinations that belong to the set. j = how many of its rows take part in a loss.
  MatrixX<Scalar> rows;
  /// Orthonormal basis (6 × k, k ≤ j) of the wrenches A_k n those combinations put on the link, in the
  /// set's frame: the Cartesian directions the link cannot be driven along. k < j when rows of the set
  /// are linearly dependent (redundant rows lose a row but no wrench direction).
  Matrix6X<Scalar> wrenches;
  /// True when coordinate axes of the set's frame span `wrenches` (then `words` names them).
  bool axis_aligned = false;
  /// describeSubspace(wrenches): "linear y, linear z, angular x", else the basis vectors
  /// "[0 0.8 -0.6 0 0 0]"; for redundant rows only, "redundant rows (no wrench direction lost)".
  std::string words;
};

template <typename Scalar>
struct SingularityReport {
  int constraints = 0;  ///< m
  int rank = 0;
  CouplingStatus status = CouplingStatus::FullRank;
  /// Singular values (= eigenvalues) of the unit-scaled coupling matrix S⁻¹ L S⁻¹, descending.
  VectorX<Scalar> singular_values;
  /// True when the policy computed them during the solve (Svd); false when they were computed here
  /// afterwards because the policy does not reveal them (LdltRankOne, Rrqr).
  bool singular_values_from_policy = false;
  /// Largest / smallest kept singular value (1 when nothing is kept).
  Scalar condition_number = Scalar(1);
  /// Orthonormal basis of the lost combinations of rows (m × (m − rank)), rows in the order the
  /// constraints were given: the policy's lostCombinations().
  MatrixX<Scalar> lost_combinations;
  /// Each lost combination as the wrench it puts on each set it touches (one entry per pair).
  std::vector<LostWrench<Scalar>> lost_directions;
  /// Per constraint set that lost something, in set order: which directions, as a subspace and in
  /// words. The same information as lost_directions, but independent of how the lost basis is chosen.
  std::vector<LostOnSet<Scalar>> lost_by_set;
  /// directions[k] · a − b[k] after solving, per row.
  VectorX<Scalar> unmet;
  /// Rank of the coupling matrix of each joint's subtree once the inward sweep has passed that joint
  /// (model order). Recomputed from the rank-one terms the policy received, with the same thresholds.
  std::vector<int> rank_by_joint;
  /// Eigenvalues of L itself, descending: inverse effective masses along the constraint directions
  /// (the kinetic-energy-metric manipulability index, not Yoshikawa's J(MᵀM)⁻¹Jᵀ). Mixed units.
  VectorX<Scalar> inverse_effective_masses;
};

namespace detail {

template <typename P, typename = void>
struct HasScaledEigenvalues : std::false_type {};
template <typename P>
struct HasScaledEigenvalues<P, std::void_t<decltype(std::declval<const P&>().scaledEigenvalues())>> : std::true_type {};

// The helpers below depend on the Scalar only (not on the policy): vereshchagin/precompiled.hpp
// instantiates them once for double.

/// Eigenvalues of a symmetric matrix, descending, negative rounding clipped to zero.
template <typename Scalar>
VectorX<Scalar> descendingEigenvalues(const MatrixX<Scalar>& symmetric) {
  Eigen::SelfAdjointEigenSolver<MatrixX<Scalar>> eig(symmetric, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().reverse().cwiseMax(Scalar(0));
}

/// Rank of a PSD matrix under the policies' rule: rows at or below `lost` of the largest diagonal are
/// not amplified, the rest unit-scaled, eigenvalues at or below `lost` of the largest are lost.
template <typename Scalar>
int scaledRank(const MatrixX<Scalar>& l, const CouplingThresholds<Scalar>& t) {
  using std::sqrt;
  const int m = static_cast<int>(l.rows());
  if (m == 0) return 0;
  const Scalar max_diag = l.diagonal().maxCoeff();
  if (!(max_diag > Scalar(0))) return 0;
  VectorX<Scalar> inv_scale(m);
  for (int j = 0; j < m; ++j) inv_scale[j] = Scalar(1) / sqrt(l(j, j) > t.lost * max_diag ? l(j, j) : max_diag);
  const MatrixX<Scalar> scaled = inv_scale.asDiagonal() * l * inv_scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<MatrixX<Scalar>> eig(scaled, Eigen::EigenvaluesOnly);
  const VectorX<Scalar> lambda = eig.eigenvalues();
  const Scalar largest = lambda.maxCoeff();
  int rank = 0;
  for (int k = 0; k < m; ++k) rank += lambda[k] > t.lost * largest ? 1 : 0;
  return rank;
}

/// Orthonormal basis of the column span of `v` (rows × k): left singular vectors whose singular value
/// exceeds `tolerance` (absolute).
template <typename Scalar>
MatrixX<Scalar> orthonormalSpan(const MatrixX<Scalar>& v, const Scalar& tolerance) {
  if (v.cols() == 0 || v.rows() == 0) return MatrixX<Scalar>(v.rows(), 0);
  const Eigen::JacobiSVD<MatrixX<Scalar>> svd(v, Eigen::ComputeThinU);
  int rank = 0;
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) rank += svd.singularValues()[k] > tolerance ? 1 : 0;
  return svd.matrixU().leftCols(rank);
}

/// The largest column norm of a set's directions: the scale rounding is measured against.
template <typename Scalar>
Scalar columnScale(const AccelerationConstraint<Scalar>& set) {
  Scalar scale(0);
  for (Eigen::Index j = 0; j < set.directions.cols(); ++j) scale = std::max<Scalar>(scale, set.directions.col(j).norm());
  return scale;
}

/// Each lost combination as the wrench it puts on every set it touches (SingularityReport::lost_directions).
template <typename Scalar>
std::vector<LostWrench<Scalar>> lostWrenches(const MatrixX<Scalar>& lost_combinations,
                                             const AccelerationConstraints<Scalar>& constraints) {
  std::vector<LostWrench<Scalar>> out;
  for (Eigen::Index j = 0; j < lost_combinations.cols(); ++j) {
    int offset = 0;
    for (int k = 0; k < static_cast<int>(constraints.size()); ++k) {
      const auto& set = constraints[k];
      const int count = static_cast<int>(set.directions.cols());
      const VectorX<Scalar> part = lost_combinations.col(j).segment(offset, count);
      offset += count;
      // The basis is orthonormal: a part below 1e-9 is rounding left by the decomposition.
      if (!(part.norm() > Scalar(1e-9))) continue;
      Vector6<Scalar> wrench = set.directions * part;
      if (!(wrench.norm() > Scalar(1e-9) * columnScale(set) * part.norm())) wrench.setZero();
      out.push_back(LostWrench<Scalar>{static_cast<int>(j), k, set.link, set.frame, Force<Scalar>::fromVector(wrench)});
    }
  }
  return out;
}

/// Which directions each set lost (SingularityReport::lost_by_set) from the lost combinations (user order).
template <typename Scalar>
std::vector<LostOnSet<Scalar>> lostBySet(const MatrixX<Scalar>& lost_combinations,
                                         const AccelerationConstraints<Scalar>& constraints) {
  std::vector<LostOnSet<Scalar>> out;
  if (lost_combinations.cols() == 0) return out;
  int offset = 0;
  for (int k = 0; k < static_cast<int>(constraints.size()); ++k) {
    const auto& set = constraints[k];
    const int count = static_cast<int>(set.directions.cols());
    // The basis is orthonormal, so its restriction has singular values in [0, 1]: the same absolute
    // cut as lost_directions' (a part below 1e-9 is rounding left by the decomposition).
    MatrixX<Scalar> rows = orthonormalSpan<Scalar>(lost_combinations.middleRows(offset, count), Scalar(1e-9));
    offset += count;
    if (rows.cols() == 0) continue;
    LostOnSet<Scalar> lost;
    lost.constraint = k;
    lost.link = set.link;
    lost.frame = set.frame;
    lost.wrenches = orthonormalSpan<Scalar>(MatrixX<Scalar>(set.directions * rows), Scalar(1e-9) * columnScale(set));
    lost.rows = std::move(rows);
    if (lost.wrenches.cols() == 0) {
      lost.words = "redundant rows (no wrench direction lost)";
    } else {
      lost.words = describeSubspace<Scalar>(lost.wrenches, &lost.axis_aligned);
    }
    out.push_back(std::move(lost));
  }
  return out;
}

/// rank_by_joint: the terms w_j w_jᵀ / D_j are accumulated into one matrix from the last body to the
/// first. Terms of bodies outside body i's subtree never touch the subtree's column block (their
/// columns belong to other subtrees), so when the sweep reaches i that block is exactly the subtree's
/// coupling matrix: one pass, no sums per subtree. A joint of k DoF (k bodies) is one step: its rank
/// is read once the sweep has passed its first body. One entry per movable joint, in model order.
template <typename Scalar, typename Policy>
std::vector<int> rankByJoint(const HybridDynamics<Scalar, Policy>& solver) {
  const Model<Scalar>& model = solver.model();
  const int n = model.dof();
  const int m = solver.constraintRows();
  std::vector<int> ranks(n, 0);
  const MatrixX<Scalar>& w = solver.couplingTerms();
  const VectorX<Scalar>& d = solver.jointArticulatedInertias();
  MatrixX<Scalar> sum = MatrixX<Scalar>::Zero(m, m);
  for (BodyIndex i(n - 1); i >= 0; --i) {
    const int cb = solver.subtreeColumnBegin(i), cc = solver.subtreeColumnEnd(i) - cb;
    if (cc == 0) continue;
    sum.block(cb, cb, cc, cc).noalias() += w.col(i).segment(cb, cc) * (w.col(i).segment(cb, cc).transpose() / d[i]);
    if (model.bodyOfJoint(model.jointOfBody(i)) == i)
      ranks[i] = scaledRank(MatrixX<Scalar>(sum.block(cb, cb, cc, cc)), solver.policy().thresholds());
  }
  std::vector<int> by_joint;
  for (BodyIndex i(0); i < n; ++i)
    if (model.bodyOfJoint(model.jointOfBody(i)) == i) by_joint.push_back(ranks[i]);
  return by_joint;
}

}  // namespace detail

/// The report of the last solver.compute(…, constraints) — pass the same constraints. Throws
/// std::logic_error unless that compute succeeded (solver.solved()), and std::invalid_argument for
/// other constraints than that compute's (their rows would be read against its state).
template <typename Scalar, typename Policy>
SingularityReport<Scalar> singularityReport(const HybridDynamics<Scalar, Policy>& solver,
                                            const AccelerationConstraints<Scalar>& constraints) {
  if (!solver.solved())
    throw std::logic_error("singularityReport: the solver's last compute() did not succeed, or none ran: no solution to report on");
  if (!solver.isLastTask(constraints))
    throw std::invalid_argument("singularityReport: the constraints are not those of the solver's last compute()");
  const int m = solver.constraintRows();
  const Policy& policy = solver.policy();
  SingularityReport<Scalar> r;
  r.constraints = m;
  r.unmet = solver.unmet();
  r.rank_by_joint.assign(solver.model().movableJointCount(), 0);
  r.lost_combinations.setZero(m, 0);
  if (m == 0) return r;
  r.rank = policy.rank();
  r.status = policy.info();

  // The spectrum of L̃ (from the policy if it has it) and of L.
  const MatrixX<Scalar> l = solver.couplingMatrix();  // user order
  VectorX<Scalar> scale_user(m);
  for (int c = 0; c < m; ++c) scale_user[solver.internalToUserColumn(c)] = policy.scaling()[c];
  if constexpr (detail::HasScaledEigenvalues<Policy>::value) {
    r.singular_values = policy.scaledEigenvalues();
    r.singular_values_from_policy = true;
  } else {
    r.singular_values = detail::descendingEigenvalues<Scalar>(
        MatrixX<Scalar>(scale_user.cwiseInverse().asDiagonal() * l * scale_user.cwiseInverse().asDiagonal()));
  }
  if (r.rank > 0) r.condition_number = r.singular_values[0] / r.singular_values[r.rank - 1];
  r.inverse_effective_masses = detail::descendingEigenvalues<Scalar>(l);

  // Lost combinations, rows back in the user's order.
  const auto lost = policy.lostCombinations();
  r.lost_combinations.setZero(m, lost.cols());
  if (lost.cols() > 0)  // (a row of an m × 0 block would offset a null pointer)
    for (int c = 0; c < m; ++c) r.lost_combinations.row(solver.internalToUserColumn(c)) = lost.row(c);
  r.lost_directions = detail::lostWrenches(r.lost_combinations, constraints);
  r.lost_by_set = detail::lostBySet(r.lost_combinations, constraints);
  r.rank_by_joint = detail::rankByJoint(solver);
  return r;
}

}  // namespace vereshchagin
