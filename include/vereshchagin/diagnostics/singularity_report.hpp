#pragma once
// The singularity report: what a solve revealed about the task — rank, status, the spectrum of the
// unit-scaled coupling matrix, the lost directions in constraint space and as wrenches at the
// constrained links, which constraint set lost which directions (in words), what could not be met,
// and where along the inward sweep the rank stopped growing.
// Built after compute() from the solver and its policy; allocates (not for the real-time loop).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "vereshchagin/solver/hybrid_dynamics.hpp"

namespace vereshchagin {

/// One lost direction as the wrench it puts on one constraint set's link (in that set's frame).
template <typename Scalar>
struct LostWrench {
  int direction;   ///< column of lost_combinations
  int constraint;  ///< constraint set index
  int link;
  Frame frame;
  Force<Scalar> wrench;  ///< A_k n_k: the combination's rows of this set, as a unit-force combination
};

/// What one constraint set lost: the part of the lost subspace that lies on this set's rows, and the
/// wrenches it puts on the set's link. A set appears in SingularityReport::lost_by_set only when some
/// lost combination touches its rows; a set with none lost nothing.
template <typename Scalar>
struct LostOnSet {
  int constraint = 0;  ///< constraint set index, in the order the sets were given
  int link = 0;
  Frame frame = Frame::Base;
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
  /// Orthonormal basis of the lost directions in constraint space (m × (m − rank)), rows in the
  /// order the constraints were given.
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

}  // namespace detail

/// A direction in words when it is (up to sign and scale) a coordinate axis — "linear z" — else empty.
template <typename Scalar>
std::string axisName(const Vector6<Scalar>& v, const Scalar& tolerance = Scalar(1e-6)) {
  static const char* const names[6] = {"linear x", "linear y", "linear z", "angular x", "angular y", "angular z"};
  using std::abs;
  const Scalar norm = v.norm();
  if (!(norm > Scalar(0))) return "";
  for (int k = 0; k < 6; ++k)
    if (abs(abs(v[k]) / norm - Scalar(1)) < tolerance) return names[k];
  return "";
}

/// The subspace spanned by the columns of `basis` (6 × k, orthonormal) in words: the coordinate axes
/// that span it ("linear y, linear z, angular x") when there are k of them, else an empty string.
template <typename Scalar>
std::string subspaceInWords(const Eigen::Matrix<Scalar, 6, Eigen::Dynamic>& basis, const Scalar& tolerance = Scalar(1e-6)) {
  static const char* const names[6] = {"linear x", "linear y", "linear z", "angular x", "angular y", "angular z"};
  if (basis.cols() == 0) return "none";
  std::string words;
  int count = 0;
  for (int k = 0; k < 6; ++k)
    if (basis.row(k).norm() > Scalar(1) - tolerance) words += (count++ ? ", " : "") + std::string(names[k]);
  return count == basis.cols() ? words : "";
}

/// The subspace spanned by the columns of `basis` (6 × k, orthonormal) for people: the coordinate axes
/// when they span it (subspaceInWords), else each basis vector, sign chosen so that its largest entry is
/// positive, to 3 digits: "[0 0.8 -0.6 0 0 0] [1 0 0 0 0 0]". "none" for k = 0. `axis_aligned` (optional)
/// tells which of the two it is.
template <typename Scalar>
std::string describeSubspace(const Eigen::Matrix<Scalar, 6, Eigen::Dynamic>& basis, bool* axis_aligned = nullptr,
                             const Scalar& tolerance = Scalar(1e-6)) {
  const std::string words = subspaceInWords(basis, tolerance);
  if (axis_aligned != nullptr) *axis_aligned = !words.empty();
  if (!words.empty()) return words;
  std::string vectors;
  char buffer[32];
  for (Eigen::Index j = 0; j < basis.cols(); ++j) {
    Eigen::Index largest = 0;
    basis.col(j).cwiseAbs().maxCoeff(&largest);
    const double sign = basis(largest, j) < Scalar(0) ? -1.0 : 1.0;
    vectors += j ? " [" : "[";
    for (Eigen::Index k = 0; k < 6; ++k) {
      const double x = sign * static_cast<double>(basis(k, j));
      std::snprintf(buffer, sizeof buffer, "%s%.3g", k ? " " : "", std::abs(x) < 5e-4 ? 0.0 : x);
      vectors += buffer;
    }
    vectors += "]";
  }
  return vectors;
}

namespace detail {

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
    Scalar column_scale(0);
    for (int j = 0; j < count; ++j) column_scale = std::max<Scalar>(column_scale, set.directions.col(j).norm());
    LostOnSet<Scalar> lost;
    lost.constraint = k;
    lost.link = set.link;
    lost.frame = set.frame;
    lost.wrenches = orthonormalSpan<Scalar>(MatrixX<Scalar>(set.directions * rows), Scalar(1e-9) * column_scale);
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

}  // namespace detail

/// The report of the last solver.compute(…, constraints) — pass the same constraints.
template <typename Scalar, typename Policy>
SingularityReport<Scalar> singularityReport(const HybridDynamics<Scalar, Policy>& solver,
                                            const AccelerationConstraints<Scalar>& constraints) {
  const int m = solver.constraintRows();
  const Policy& policy = solver.policy();
  SingularityReport<Scalar> r;
  r.constraints = m;
  r.unmet = solver.unmet();
  const Model<Scalar>& model = solver.model();
  r.rank_by_joint.assign(model.dof(), 0);
  if (m == 0) return r;
  r.rank = policy.rank();
  r.status = policy.status();

  const MatrixX<Scalar> l = solver.couplingMatrix();  // user order
  VectorX<Scalar> scale_user(m);
  for (int c = 0; c < m; ++c) scale_user[solver.internalToUserColumn(c)] = policy.scaling()[c];
  if constexpr (detail::HasScaledEigenvalues<Policy>::value) {
    r.singular_values = policy.scaledEigenvalues();
    r.singular_values_from_policy = true;
  } else {
    const MatrixX<Scalar> scaled = scale_user.cwiseInverse().asDiagonal() * l * scale_user.cwiseInverse().asDiagonal();
    Eigen::SelfAdjointEigenSolver<MatrixX<Scalar>> eig(scaled, Eigen::EigenvaluesOnly);
    r.singular_values = eig.eigenvalues().reverse().cwiseMax(Scalar(0));
  }
  if (r.rank > 0) r.condition_number = r.singular_values[0] / r.singular_values[r.rank - 1];
  Eigen::SelfAdjointEigenSolver<MatrixX<Scalar>> eig_l(l, Eigen::EigenvaluesOnly);
  r.inverse_effective_masses = eig_l.eigenvalues().reverse().cwiseMax(Scalar(0));

  // Lost directions, rows back in the user's order.
  const auto lost = policy.lostDirections();
  r.lost_combinations.setZero(m, lost.cols());
  for (int c = 0; c < m; ++c) r.lost_combinations.row(solver.internalToUserColumn(c)) = lost.row(c);
  for (int j = 0; j < lost.cols(); ++j) {
    int offset = 0;
    for (int k = 0; k < static_cast<int>(constraints.size()); ++k) {
      const auto& set = constraints[k];
      const int count = static_cast<int>(set.directions.cols());
      const VectorX<Scalar> part = r.lost_combinations.col(j).segment(offset, count);
      offset += count;
      if (!(part.norm() > Scalar(1e-9))) continue;
      r.lost_directions.push_back(
          LostWrench<Scalar>{j, k, set.link, set.frame, Force<Scalar>::fromVector(Vector6<Scalar>(set.directions * part))});
    }
  }
  r.lost_by_set = detail::lostBySet(r.lost_combinations, constraints);

  // Rank after each joint: the terms of the joint's subtree (bodies [i, end)) on its columns.
  const MatrixX<Scalar>& w = solver.couplingTerms();
  const VectorX<Scalar>& d = solver.jointArticulatedInertias();
  for (int i = 0; i < model.dof(); ++i) {
    const int cb = solver.subtreeColumnBegin(i), cc = solver.subtreeColumnEnd(i) - cb;
    if (cc == 0) continue;
    MatrixX<Scalar> partial = MatrixX<Scalar>::Zero(cc, cc);
    for (int j = i; j < solver.subtreeBodyEnd(i); ++j)
      partial += w.col(j).segment(cb, cc) * w.col(j).segment(cb, cc).transpose() / d[j];
    r.rank_by_joint[i] = detail::scaledRank(partial, policy.thresholds());
  }
  return r;
}

}  // namespace vereshchagin
