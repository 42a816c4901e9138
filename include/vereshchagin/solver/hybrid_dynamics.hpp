#pragma once
// The Popov–Vereshchagin hybrid-dynamics solver (acceleration-constrained hybrid dynamics) in O(n):
// given q, q̇, feed-forward τ, gravity, external wrenches and acceleration constraints Aᵀ a = b on any
// links, it returns q̈, the minimum-norm constraint forces ν, the torques that realise q̈, the constraint
// wrenches and every link's acceleration. How the m×m coupling matrix L is factored is the compile-time
// Policy (Svd, LdltRankOne, Rrqr, or your own: policy/policy_contract.hpp). See docs/solver.md.
//
// Sweeps (the articulated quantities in root-aligned frames at each body, as in algorithms/aba.hpp,
// the constraint columns in root coordinates; a_0 = −g is the fictitious base acceleration that
// realises gravity):
//   outward  X_i(q), v_i, c_i = v_i × S_i q̇_i, I^A_i = I_i, p^A_i = v_i ×* I_i v_i − f_ext_i
//   inward   D_i = d_i + S_iᵀ I^A_i S_i, u_i = τ_i − S_iᵀ p^A_i, w_i = A_iᵀ S_i, L += w_i w_iᵀ / D_i,
//            A^a_i = A_i − I^A_i S_i w_iᵀ / D_i (unit constraint forces seen through joint i),
//            parent gets I^A_i − U Uᵀ/D and p^A_i + I^a c_i + U u_i/D (moved by a translation), A^a_i
//            and the acceleration energy e_i + A^aᵀ c_i + w_i u_i / D_i (root coordinates: these
//            pass from child to parent untransformed)
//   base     L ν = A_0ᵀ a_0 + e_0 − b'   (b' = b plus the gravity and classical corrections)
//   outward  q̈_i = (u_i − U_iᵀ a'_i − w_iᵀ ν) / D_i with a'_i = X a_λ + c_i, a_i = a'_i + S_i q̈_i.
// The articulated-body parts are ABA's own steps (algorithms/aba.hpp). Constraint columns are ordered
// by body internally, so every subtree owns a contiguous column range and a joint touches only the
// constraints below it.

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "vereshchagin/algorithms/aba.hpp"
#include "vereshchagin/algorithms/kinematics.hpp"
#include "vereshchagin/policy/policy_contract.hpp"
#include "vereshchagin/solver/acceleration_constraint.hpp"
#include "vereshchagin/spatial/products.hpp"

namespace vereshchagin {

template <typename ScalarT, typename Policy>
class HybridDynamics {
  static_assert(detail::checkCouplingPolicy<Policy>(), "HybridDynamics: the Policy does not meet the contract");
  static_assert(std::is_same<typename Policy::Scalar, ScalarT>::value,
                "HybridDynamics: the Policy's Scalar must be the solver's Scalar, e.g. "
                "HybridDynamics<double, Svd<double>>.");

 public:
  using Scalar = ScalarT;
  using ConstraintVector = typename Policy::Vector;
  /// 6 × m constraint columns, on the stack when the policy has a compile-time maximum of rows.
  using ColumnMatrix = Eigen::Matrix<Scalar, 6, Eigen::Dynamic, 0, 6, Policy::MaxRows>;

  /// Allocates everything for `model` (copied: the solver never refers to the caller's model) and
  /// exactly `constraint_rows` constraint rows in total (at most Policy::MaxRows). Throws ModelError
  /// for a negative or too large count.
  HybridDynamics(const Model<Scalar>& model, int constraint_rows);

  /// Solves one instant. Allocates nothing and never throws; when an input is wrong it computes
  /// nothing and the Status says which input (and which constraint set and row). A model whose
  /// inertias are not physical can make the mass matrix indefinite (IndefiniteMassMatrix), and
  /// extreme inputs can overflow (NonFiniteResult): then the outputs are not valid.
  Status compute(const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& tau,
                 const Vector3<Scalar>& gravity, const LinkWrenches<Scalar>& wrenches,
                 const AccelerationConstraints<Scalar>& constraints) noexcept;

  /// The Status of the last compute.
  Status info() const { return status_; }
  /// True when `constraints` are those of the last compute: the same sets in the same order, with the
  /// same links, frames, kinds and directions (what the singularity report reads with the solver's state).
  bool isLastTask(const AccelerationConstraints<Scalar>& constraints) const {
    if (static_cast<int>(constraints.size()) != std::max(set_count_, 0) || constraintRowCount(constraints) != m_) return false;
    for (int k = 0; k < set_count_; ++k) {
      const auto& set = constraints[k];
      const int begin = set_offset_[k];
      if (set.link != layout_link_[k] || set.directions.cols() != layout_rows_[k] || set.frame != layout_frame_[k] ||
          set.kind != layout_kind_[k] || !(set.directions == directions_.middleCols(begin, layout_rows_[k])))
        return false;
    }
    return true;
  }
  /// True when the last compute succeeded (and one ran): only then do the outputs, couplingMatrix()
  /// and the singularity report describe a solution.
  bool solved() const { return solved_; }
  int constraintRows() const { return m_; }
  const Model<Scalar>& model() const { return model_; }

  /// q̈ (dim dof, model order).
  const VectorX<Scalar>& jointAccelerations() const { return qdd_; }
  /// ν, one per constraint row, sets in the order given and rows in their order (minimum norm).
  const ConstraintVector& constraintForces() const { return nu_; }
  /// The joint torques the constraints require on top of τ: commanding τ + tauConstraint() realises
  /// q̈ exactly (= RNEA(q, q̇, q̈, f_ext) − τ = Jᵀ F_c). Not KDL's constraint_torques.
  const VectorX<Scalar>& tauConstraint() const { return tau_constraint_; }
  /// directions[k] · a − b[k] per row after solving (zero where the task is feasible).
  const ConstraintVector& unmet() const { return unmet_; }
  /// The wrench constraint set `set` exerts on its link, −A ν_k, in that set's frame. Throws
  /// std::logic_error unless solved(), and std::out_of_range for a set the last compute did not
  /// have (programming errors, as a link index past the end is for linkPose).
  Force<Scalar> constraintWrench(int set) const {
    if (!solved_) throw std::logic_error("HybridDynamics::constraintWrench: the last compute() did not succeed, or none ran");
    if (set < 0 || set >= set_count_)
      throw std::out_of_range("HybridDynamics::constraintWrench: set " + std::to_string(set) + " out of range (the last " +
                              "compute had " + std::to_string(std::max(set_count_, 0)) + " constraint sets)");
    const int begin = set_offset_[set];
    const int count = set_offset_[set + 1] - begin;
    return Force<Scalar>::fromVector(Vector6<Scalar>(-(directions_.middleCols(begin, count) * nu_.segment(begin, count))));
  }
  /// True acceleration of any link in `frame` (gravity is not an acceleration): the kinematics'
  /// linkAcceleration on workspace().
  Motion<Scalar> linkAcceleration(LinkIndex link, ReferenceFrame frame, AccelerationKind kind) const {
    return vereshchagin::linkAcceleration(model_, ws_, link, frame, kind);
  }
  /// The workspace of the last compute: poses, velocities, true accelerations ws.a, articulated terms.
  const Workspace<Scalar>& workspace() const { return ws_; }
  /// The policy after the last compute: rank(), info(), lostCombinations() in INTERNAL column order
  /// (see internalToUserColumn), and its own factors.
  const Policy& policy() const { return policy_; }
  Policy& policy() { return policy_; }
  /// The user's row index of internal column c (columns are sorted by body internally). This and the
  /// index accessors below throw std::out_of_range for a column outside [0, m) or a body outside
  /// [0, dof) (diagnostics: not for the real-time loop).
  int internalToUserColumn(int c) const { return column_user_[requireColumn(c, "internalToUserColumn")]; }
  /// L in the user's row order (allocates: for diagnostics and tests). Throws std::logic_error
  /// unless solved().
  MatrixX<Scalar> couplingMatrix() const;
  /// w_i = A_iᵀ S_i per joint (internal column order, zero outside the joint's subtree columns), and
  /// D_i per joint: the rank-one stream the policy saw.
  const MatrixX<Scalar>& couplingTerms() const { return w_; }
  const VectorX<Scalar>& jointArticulatedInertias() const { return ws_.d; }
  /// Bodies [i, subtreeBodyEnd(i)) form the subtree of body i (model order is depth-first).
  BodyIndex subtreeBodyEnd(BodyIndex body) const { return subtree_end_[requireBody(body, "subtreeBodyEnd")]; }
  /// The constraint set of internal column c.
  int setOfInternalColumn(int c) const { return set_of_column_[requireColumn(c, "setOfInternalColumn")]; }
  /// The columns [begin, end) of the constraints in the subtree of body i (internal order).
  int subtreeColumnBegin(BodyIndex body) const { return col_begin_[requireBody(body, "subtreeColumnBegin")]; }
  int subtreeColumnEnd(BodyIndex body) const { return col_end_[requireBody(body, "subtreeColumnEnd")]; }

 private:
  int requireColumn(int c, const char* function) const {
    if (c < 0 || c >= m_)
      throw std::out_of_range(std::string("HybridDynamics::") + function + ": column " + std::to_string(c) +
                              " out of range (the solver has " + std::to_string(m_) + " rows)");
    return c;
  }
  int requireBody(BodyIndex body, const char* function) const {
    if (!body.isValid() || body >= model_.dof())
      throw std::out_of_range(std::string("HybridDynamics::") + function + ": body " + std::to_string(body.value()) +
                              " out of range (the model has " + std::to_string(model_.dof()) + " bodies)");
    return body.value();
  }
  static int checkedRowCount(int rows);
  Status validate(const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& tau,
                  const Vector3<Scalar>& gravity, const LinkWrenches<Scalar>& wrenches,
                  const AccelerationConstraints<Scalar>& constraints) const;
  void layoutColumns(const AccelerationConstraints<Scalar>& constraints);
  void loadConstraints(const AccelerationConstraints<Scalar>& constraints, const Vector3<Scalar>& gravity);
  void inwardStep(BodyIndex i, const ConstVectorRef<Scalar>& tau);
  void solveAtBase(const Vector3<Scalar>& gravity);
  void outwardSweep(const Vector3<Scalar>& gravity);
  void constraintTorques();
  void residuals(const AccelerationConstraints<Scalar>& constraints);

  Model<Scalar> model_;
  Workspace<Scalar> ws_;
  int m_;
  Policy policy_;
  Status status_;
  bool solved_ = false;
  std::vector<BodyIndex> subtree_end_;
  std::vector<int> col_begin_, col_end_;
  // The constraint columns live in root coordinates for the whole call: a column belongs to one body
  // and flows along one path to the root, so one 6 × m matrix, updated in place by each joint it
  // passes, holds A_i of every body at once, and no joint has to transform it (see inwardStep).
  ColumnMatrix unit_forces_;                    // A_i → A^a_i → … → A_0, root coordinates
  ConstraintVector energy_;                     // e_i → … → e_0, in place likewise
  ColumnMatrix columns_root_;                   // each constraint column as loaded, root coordinates
  std::vector<Motion<Scalar>> subspace_root_;   // S_i in root coordinates (bodies with constraints below)
  MatrixX<Scalar> w_;                           // w_i per joint (m × n)
  Matrix6X<Scalar> directions_;                 // as given, user order
  std::vector<BodyIndex> column_body_;
  std::vector<int> column_user_, set_of_column_, set_order_, set_offset_;
  int set_count_ = -1;                          // sets of the last layout (−1: none yet)
  std::vector<LinkIndex> layout_link_;          // link and row count of each set of the last layout
  std::vector<int> layout_rows_;
  std::vector<ReferenceFrame> layout_frame_;    // frame and kind of each set of the last compute
  std::vector<AccelerationKind> layout_kind_;
  ConstraintVector rhs_, b_spatial_, nu_internal_, nu_, unmet_;
  VectorX<Scalar> qdd_, tau_constraint_;
  std::vector<Force<Scalar>> body_constraint_force_;
};

// --- set-up ----------------------------------------------------------------------------------------

template <typename Scalar, typename Policy>
int HybridDynamics<Scalar, Policy>::checkedRowCount(int rows) {
  if (rows < 0) throw ModelError("HybridDynamics: negative constraint count (" + std::to_string(rows) + ")");
  if (Policy::MaxRows != Eigen::Dynamic && rows > Policy::MaxRows)
    throw ModelError("HybridDynamics: " + std::to_string(rows) + " constraint rows, but the policy holds at most " +
                     std::to_string(Policy::MaxRows));
  return rows;
}

template <typename Scalar, typename Policy>
HybridDynamics<Scalar, Policy>::HybridDynamics(const Model<Scalar>& model, int constraint_rows)
    : model_(model), ws_(model_), m_(checkedRowCount(constraint_rows)) {
  const int n = model_.dof();
  subtree_end_.assign(n, BodyIndex(0));
  for (BodyIndex i(n - 1); i >= 0; --i) {
    subtree_end_[i] = std::max(subtree_end_[i], BodyIndex(i + 1));
    const BodyIndex p = model_.parent(i);
    if (p != kRootBody) subtree_end_[p] = std::max(subtree_end_[p], subtree_end_[i]);
  }
  unit_forces_.setZero(6, m_);
  energy_.setZero(m_);
  columns_root_.setZero(6, m_);
  subspace_root_.assign(n, Motion<Scalar>());
  w_.setZero(m_, n);
  col_begin_.assign(n, 0);
  col_end_.assign(n, 0);
  directions_.setZero(6, m_);
  column_body_.assign(m_, kRootBody);
  column_user_.assign(m_, 0);
  set_of_column_.assign(m_, 0);
  // At most m sets (each has a row): sized once, so that copies of the solver allocate nothing either.
  set_order_.assign(m_, 0);
  set_offset_.assign(m_ + 1, 0);
  layout_link_.assign(m_, LinkIndex(0));
  layout_rows_.assign(m_, 0);
  layout_frame_.assign(m_, ReferenceFrame::Base);
  layout_kind_.assign(m_, AccelerationKind::Spatial);
  rhs_.setZero(m_);
  b_spatial_.setZero(m_);
  nu_internal_.setZero(m_);
  nu_.setZero(m_);
  unmet_.setZero(m_);
  qdd_.setZero(n);
  tau_constraint_.setZero(n);
  body_constraint_force_.assign(n, Force<Scalar>());
  if (m_ > 0) policy_.resize(m_);
}

// --- one instant -----------------------------------------------------------------------------------

template <typename Scalar, typename Policy>
Status HybridDynamics<Scalar, Policy>::compute(const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& qd,
                                               const ConstVectorRef<Scalar>& tau, const Vector3<Scalar>& gravity,
                                               const LinkWrenches<Scalar>& wrenches,
                                               const AccelerationConstraints<Scalar>& constraints) noexcept {
  solved_ = false;
  status_ = validate(q, qd, tau, gravity, wrenches, constraints);
  if (!status_.ok()) return status_;
  const int n = model_.dof();
  detail::positionSweep(model_, ws_, q);
  detail::velocitySweep(model_, ws_, qd);
  detail::gatherExternalWrenches(model_, ws_, wrenches);
  if (m_ > 0) {  // with m = 0 every column range stays empty, as the constructor left it
    layoutColumns(constraints);
    loadConstraints(constraints, gravity);
    policy_.setZero();
  }
  for (BodyIndex i(0); i < n; ++i) detail::initArticulatedBody(model_, ws_, i);
  for (BodyIndex i(n - 1); i >= 0; --i) inwardStep(i, tau);
  status_ = detail::checkArticulatedInertias(model_, ws_);
  if (!status_.ok()) return status_;
  if (m_ > 0) solveAtBase(gravity);  // with no constraints this is exactly ABA
  outwardSweep(gravity);
  if (m_ > 0) {
    for (int c = 0; c < m_; ++c) nu_[column_user_[c]] = nu_internal_[c];
    constraintTorques();
    residuals(constraints);
  } else {
    tau_constraint_.setZero();
  }
  // An overflowed coupling matrix (rows of extreme size) has an infinite scaling: its rows would be
  // classified as lost and ν come out finite, so the scaling is checked too.
  if (!detail::allEntriesFinite(qdd_) || !detail::allEntriesFinite(nu_) || !detail::allEntriesFinite(tau_constraint_) ||
      !detail::allEntriesFinite(unmet_) || (m_ > 0 && !detail::allEntriesFinite(policy_.scaling())))
    status_ = Status::failure(InputError::NonFiniteResult);
  solved_ = status_.ok();
  return status_;
}

template <typename Scalar, typename Policy>
Status HybridDynamics<Scalar, Policy>::validate(const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& qd,
                                                const ConstVectorRef<Scalar>& tau, const Vector3<Scalar>& gravity,
                                                const LinkWrenches<Scalar>& wrenches,
                                                const AccelerationConstraints<Scalar>& constraints) const {
  Status s = detail::checkDynamicsInput(model_, ws_, q, qd, tau, gravity, wrenches);
  if (s.ok()) s = detail::checkJointVector(tau, model_.dof(), InputError::TorqueSize, InputError::NonFiniteTorque);
  if (!s.ok()) return s;
  int m = 0;
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const auto& set = constraints[k];
    const int item = static_cast<int>(k);
    s = detail::checkLink(model_, set.link, item);
    if (!s.ok()) return s;
    if (!isKnownFrame(set.frame) || !isKnownKind(set.kind)) return Status::failure(InputError::UnknownFrame, item);
    const int rows = static_cast<int>(set.directions.cols());
    if (rows == 0 || set.acceleration_energy.size() != rows)
      return Status::failure(InputError::ConstraintShape, item, -1, rows, static_cast<int>(set.acceleration_energy.size()));
    for (int row = 0; row < rows; ++row)
      if (!detail::allEntriesFinite(set.directions.col(row)) || !detail::isFiniteScalar(set.acceleration_energy[row]))
        return Status::failure(InputError::NonFiniteConstraint, item, row);
    m += rows;
  }
  if (m != m_) return Status::failure(InputError::ConstraintRowCount, -1, -1, m_, m);
  // policy() hands out the policy itself, resize() included: a policy of other rows would be read past.
  if (policy_.rows() != m_) return Status::failure(InputError::PolicySize, -1, -1, m_, policy_.rows());
  if constexpr (!std::is_arithmetic<Scalar>::value) {  // the constraints' derivative count: q's and the model's
    detail::DerivativeCounts<Scalar> counts(model_);
    counts.add(q);
    for (const auto& set : constraints) {
      counts.add(set.directions);
      counts.add(set.acceleration_energy);
    }
    s = counts.status();
  }
  return s;
}

// Internal column order: sets sorted (stably) by body, so each subtree's columns are contiguous.
template <typename Scalar, typename Policy>
void HybridDynamics<Scalar, Policy>::layoutColumns(const AccelerationConstraints<Scalar>& constraints) {
  const int sets = static_cast<int>(constraints.size());
  // A controller sends the same sets every call: then the layout of the last call still holds.
  bool same = sets == set_count_;
  for (int k = 0; same && k < sets; ++k)
    same = constraints[k].link == layout_link_[k] && constraints[k].directions.cols() == layout_rows_[k];
  if (same) return;
  set_count_ = sets;
  for (int k = 0; k < sets; ++k) {
    layout_link_[k] = constraints[k].link;
    layout_rows_[k] = static_cast<int>(constraints[k].directions.cols());
  }
  int offset = 0;
  for (int k = 0; k < sets; ++k) {
    set_order_[k] = k;
    set_offset_[k] = offset;
    offset += static_cast<int>(constraints[k].directions.cols());
  }
  set_offset_[sets] = offset;
  auto body_of = [&](int k) { return model_.bodyOfLink(constraints[k].link); };
  for (int a = 1; a < sets; ++a)  // insertion sort: stable, allocation-free, sets are few
    for (int b = a; b > 0 && body_of(set_order_[b - 1]) > body_of(set_order_[b]); --b)
      std::swap(set_order_[b - 1], set_order_[b]);
  int c = 0;
  for (int s = 0; s < sets; ++s)
    for (int k = set_order_[s], j = 0; j < constraints[k].directions.cols(); ++j, ++c) {
      column_body_[c] = body_of(k);
      column_user_[c] = set_offset_[k] + j;
      set_of_column_[c] = k;
    }
  // Subtree column ranges: bodies [i, subtree_end_i) own columns [col_begin_i, col_end_i).
  for (BodyIndex i(0); i < model_.dof(); ++i) {
    col_begin_[i] = static_cast<int>(std::lower_bound(column_body_.begin(), column_body_.end(), i) - column_body_.begin());
    col_end_[i] =
        static_cast<int>(std::lower_bound(column_body_.begin(), column_body_.end(), subtree_end_[i]) - column_body_.begin());
  }
}

// Constraint columns in root coordinates, and b' = b + gravity and classical corrections.
template <typename Scalar, typename Policy>
void HybridDynamics<Scalar, Policy>::loadConstraints(const AccelerationConstraints<Scalar>& constraints,
                                                     const Vector3<Scalar>& gravity) {
  energy_.setZero();
  int c = 0;  // internal column
  for (int s = 0; s < set_count_; ++s) {
    const int k = set_order_[s];
    const auto& set = constraints[k];
    layout_frame_[k] = set.frame;
    layout_kind_[k] = set.kind;
    const BodyIndex body = model_.bodyOfLink(set.link);
    const Transform<Scalar> x = frameInBody(model_, ws_, set.link, set.frame);
    const Motion<Scalar> v = body == kRootBody ? Motion<Scalar>() : x.applyInverse(ws_.v[body]);
    const Vector3<Scalar> classical = v.angular().cross(v.linear());
    // The set's frame in root coordinates, where the columns live: one transform per row.
    const Transform<Scalar> x_root = body == kRootBody ? x : ws_.x_base[body] * x;
    for (int row = 0; row < set.directions.cols(); ++row, ++c) {
      directions_.col(column_user_[c]) = set.directions.col(row);
      const Force<Scalar> a_f = Force<Scalar>::fromVector(set.directions.col(row));
      const Force<Scalar> a_root = x_root * a_f;
      // The base acceleration −g (root coordinates): cancels the gravity the inward sweep puts into e.
      Scalar b = set.acceleration_energy[row] - gravity.dot(a_root.linear());
      if (set.kind == AccelerationKind::Classical) b -= a_f.linear().dot(classical);
      // Rigid with the base (body −1): Aᵀ a = 0 always; L has a zero row, and r = −b is what is left.
      columns_root_.col(c) = a_root.toVector();
      b_spatial_[c] = b;
    }
  }
  unit_forces_ = columns_root_;
}

template <typename Scalar, typename Policy>
void HybridDynamics<Scalar, Policy>::inwardStep(BodyIndex i, const ConstVectorRef<Scalar>& tau) {
  detail::articulatedInwardStep(model_, ws_, i, tau[i]);
  if (m_ == 0) return;
  // Entries outside this joint's columns stay zero, so that the report can sum whole subtree ranges
  // (plain loops, as everywhere on the few rows of a task).
  const int cb = col_begin_[i], cc = col_end_[i] - col_begin_[i];
  for (int c = 0; c < cb; ++c) w_(c, i) = Scalar(0);
  for (int c = cb + cc; c < m_; ++c) w_(c, i) = Scalar(0);
  if (cc == 0) return;
  // S_i, U_i / D_i and c_i moved from the body's root-aligned frame (algorithms/aba.hpp) to the root's
  // origin, where the columns are (a translation: one cross product each), so that the columns need
  // no transform: w_i = A_iᵀ S_i, A^a_i = A_i − (U_i / D_i) w_iᵀ (what the parent sees, already in
  // its coordinates) and e += A^aᵀ c_i + w_i u_i / D_i are a product, a rank-one update and a product.
  const Vector3<Scalar>& origin = ws_.x_base[i].translation();
  const Scalar& d_inv = ws_.d_inverse[i];
  const Motion<Scalar>& s_aligned = ws_.subspace_aligned[i];
  const Motion<Scalar>& c_aligned = ws_.c_aligned[i];
  const Force<Scalar>& u_aligned = ws_.u_force[i];
  subspace_root_[i] = Motion<Scalar>(s_aligned.linear() + origin.cross(s_aligned.angular()), s_aligned.angular());
  const Vector6<Scalar> s_root = subspace_root_[i].toVector();
  const Vector6<Scalar> u_over_d =
      Force<Scalar>(u_aligned.linear(), u_aligned.angular() + origin.cross(u_aligned.linear())).toVector() * d_inv;
  const Vector6<Scalar> c_root =
      Motion<Scalar>(c_aligned.linear() + origin.cross(c_aligned.angular()), c_aligned.angular()).toVector();
  const Scalar u_scaled = ws_.u[i] * d_inv;
  // A pairing at the level of its own rounding (|w| ≤ 32 ε |S| |A_c|) is zero: in root coordinates a
  // direction orthogonal to the joint axis gives 1e-17 where body coordinates gave an exact 0, and
  // the policies (LDLᵀ without pivoting above all) must see the zero to skip it.
  using Literal = typename Eigen::NumTraits<Scalar>::Literal;  // a plain number also for AutoDiff
  const Literal noise = Literal(32) * std::numeric_limits<Literal>::epsilon();
  const Scalar noise_squared = s_root.squaredNorm() * (noise * noise);
  // Where the level itself overflows (rows of size 1e155 and more) nothing is taken for noise (w ≤ inf
  // would always be): w is kept, and the coupling matrix it overflows makes the call NonFiniteResult.
  const Literal largest = (std::numeric_limits<Literal>::max)();
  // e_c += cᵀ(A_c − (U/D) w_c) + w_c u/D, with cᵀ(U/D) taken out of the loop.
  const Scalar energy_factor = u_scaled - c_root.dot(u_over_d);
  // Column by column with fixed-size 6-vectors: a few packets each, where a dynamic-size product of
  // these small blocks costs more in dispatch than in arithmetic.
  for (int c = cb; c < cb + cc; ++c) {
    auto column = unit_forces_.col(c);
    Scalar w_c = s_root.dot(column);
    const Scalar level = noise_squared * column.squaredNorm();
    if (w_c * w_c <= level && level <= largest) zeroValue(w_c);
    const Scalar e = c_root.dot(column) + w_c * energy_factor;
    matchDerivativeSize(energy_[c], e);  // AutoDiff: the zeros set by loadConstraints take e's size
    energy_[c] += e;
    column -= u_over_d * w_c;
    w_(c, i) = w_c;
  }
  policy_.rankUpdate(w_.col(i).segment(cb, cc), d_inv, cb);
}

// L ν = A_0ᵀ a_0 + e_0 − b'.
template <typename Scalar, typename Policy>
void HybridDynamics<Scalar, Policy>::solveAtBase(const Vector3<Scalar>& gravity) {
  const Motion<Scalar> a_base(-gravity, Vector3<Scalar>::Zero());
  policy_.compute();
  for (int c = 0; c < m_; ++c)
    rhs_[c] = dot(a_base, Force<Scalar>::fromVector(unit_forces_.col(c))) + energy_[c] - b_spatial_[c];
  policy_.solve(rhs_, nu_internal_);
}

// Joint and link accelerations: ABA's outward step with the constraint term w_iᵀ ν.
template <typename Scalar, typename Policy>
void HybridDynamics<Scalar, Policy>::outwardSweep(const Vector3<Scalar>& gravity) {
  const Motion<Scalar> a_base(-gravity, Vector3<Scalar>::Zero());
  for (BodyIndex i(0); i < model_.dof(); ++i) {
    const int cb = col_begin_[i], cc = col_end_[i] - col_begin_[i];
    const Scalar constraint_term = cc > 0 ? Scalar(w_.col(i).segment(cb, cc).dot(nu_internal_.segment(cb, cc))) : Scalar(0);
    qdd_[i] = detail::articulatedOutwardStep(model_, ws_, i, a_base, constraint_term);
  }
}

// The wrenches −A ν on the bodies, accumulated inward in root coordinates and projected on S.
template <typename Scalar, typename Policy>
void HybridDynamics<Scalar, Policy>::constraintTorques() {
  const int n = model_.dof();
  for (int i = 0; i < n; ++i) body_constraint_force_[i] = Force<Scalar>();
  for (int c = 0; c < m_; ++c)
    if (column_body_[c] != kRootBody)
      body_constraint_force_[column_body_[c]] -= Force<Scalar>::fromVector(columns_root_.col(c)) * nu_internal_[c];
  for (BodyIndex i(n - 1); i >= 0; --i) {
    if (col_end_[i] == col_begin_[i]) {  // no constraint below: no force either
      tau_constraint_[i] = Scalar(0);
      continue;
    }
    tau_constraint_[i] = dot(subspace_root_[i], body_constraint_force_[i]);
    const BodyIndex p = model_.parent(i);
    if (p != kRootBody) body_constraint_force_[p] += body_constraint_force_[i];
  }
}

// Residuals of the rows as written (one link acceleration per set).
template <typename Scalar, typename Policy>
void HybridDynamics<Scalar, Policy>::residuals(const AccelerationConstraints<Scalar>& constraints) {
  for (int k = 0; k < static_cast<int>(constraints.size()); ++k) {
    const auto& set = constraints[k];
    const Motion<Scalar> a = linkAcceleration(set.link, set.frame, set.kind);
    for (int row = 0; row < set.directions.cols(); ++row)
      unmet_[set_offset_[k] + row] = dot(a, Force<Scalar>::fromVector(set.directions.col(row))) - set.acceleration_energy[row];
  }
}

template <typename Scalar, typename Policy>
MatrixX<Scalar> HybridDynamics<Scalar, Policy>::couplingMatrix() const {
  // Before a solution the policy holds no factor (or one of an earlier task), and the columns no layout.
  if (!solved_) throw std::logic_error("HybridDynamics::couplingMatrix: the last compute() did not succeed, or none ran");
  typename Policy::Matrix internal(m_, m_);
  MatrixX<Scalar> user(m_, m_);
  if (m_ == 0) return user;
  policy_.reconstructedMatrix(internal);
  for (int a = 0; a < m_; ++a)
    for (int b = 0; b < m_; ++b) user(column_user_[a], column_user_[b]) = internal(a, b);
  return user;
}

}  // namespace vereshchagin
