#pragma once
// Per-call results and scratch space of the algorithms (Pinocchio's Model/Data split): sized once from
// a model, then reused by every call without allocating. One workspace per thread. A workspace
// remembers the topology fingerprint of the model it was sized for; every algorithm checks it.
//
// Body quantities are in body coordinates (the frame of the body's own link, Model::linkOfBody),
// except the articulated-body quantities of ABA and the solver, which are in each body's root-aligned
// frame (the root's axes at the body's origin; see algorithms/aba.hpp).

#include <cmath>
#include <cstdint>
#include <vector>

#include "vereshchagin/algorithms/status.hpp"
#include "vereshchagin/model/model.hpp"
#include "vereshchagin/spatial/articulated_body_inertia.hpp"

namespace vereshchagin {

namespace detail {
template <typename Scalar>
struct RefsOf {
  using ConstVector = Eigen::Ref<const VectorX<Scalar>>;
  using Vector = Eigen::Ref<VectorX<Scalar>>;
  using Matrix = Eigen::Ref<MatrixX<Scalar>>;
};
}  // namespace detail

// Argument types of the algorithms: they bind to VectorX / MatrixX, Maps and contiguous blocks
// without copying. (Written through a nested type so that Scalar is deduced from the model, never
// from the vector.)
/// Read-only joint-space vector.
template <typename Scalar>
using ConstVectorRef = typename detail::RefsOf<Scalar>::ConstVector;
/// Joint-space output vector (sized by the caller; the algorithms check the size, never resize).
template <typename Scalar>
using VectorRef = typename detail::RefsOf<Scalar>::Vector;
/// Output matrix (sized by the caller).
template <typename Scalar>
using MatrixRef = typename detail::RefsOf<Scalar>::Matrix;

template <typename Scalar>
struct Workspace {
  explicit Workspace(const Model<Scalar>& model)
      : dof(model.dof()), link_count(model.linkCount()), model_fingerprint(model.fingerprint()),
        x_parent(dof), x_base(dof), v(dof), a(dof), c(dof), f(dof), f_ext(dof),
        inertia_composite(dof), subspace_aligned(dof), c_aligned(dof), a_aligned(dof), inertia_articulated(dof),
        bias_articulated(dof), u_force(dof), d(VectorX<Scalar>::Zero(dof)), d_inverse(VectorX<Scalar>::Zero(dof)),
        u(VectorX<Scalar>::Zero(dof)) {}

  /// True when the workspace was sized for a model of this topology.
  bool fits(const Model<Scalar>& model) const {
    return model.fingerprint() == model_fingerprint && model.dof() == dof && model.linkCount() == link_count;
  }

  int dof;
  int link_count;
  std::uint64_t model_fingerprint;
  // Written by forwardKinematics (and by every algorithm that needs them):
  std::vector<Transform<Scalar>> x_parent;  ///< pose of body i in its parent body's frame at q
  std::vector<Transform<Scalar>> x_base;    ///< pose of body i in the root frame at q
  std::vector<Motion<Scalar>> v;            ///< body velocity, body coordinates
  /// True body acceleration (no gravity), body coordinates: written by forwardKinematics(q, q̇, q̈),
  /// rnea, aba and HybridDynamics::compute.
  std::vector<Motion<Scalar>> a;
  std::vector<Motion<Scalar>> c;            ///< velocity-product acceleration v × S q̇, body coordinates
  // Scratch of RNEA, CRBA and ABA:
  std::vector<Force<Scalar>> f;                                ///< RNEA: body force transmitted by the joint
  std::vector<Force<Scalar>> f_ext;                            ///< external wrenches, body coordinates
  std::vector<RigidBodyInertia<Scalar>> inertia_composite;     ///< CRBA: composite inertia of the subtree
  // ABA and the solver, body i's root-aligned frame:
  std::vector<Motion<Scalar>> subspace_aligned;                ///< S_i
  std::vector<Motion<Scalar>> c_aligned;                       ///< c_i
  std::vector<Motion<Scalar>> a_aligned;                       ///< a_i with the base at −g (gravity included)
  std::vector<ArticulatedBodyInertia<Scalar>> inertia_articulated;  ///< I^A; after the inward step I^a (bodies with a parent)
  std::vector<Force<Scalar>> bias_articulated;                 ///< p^A
  std::vector<Force<Scalar>> u_force;                          ///< U = I^A S
  VectorX<Scalar> d;                                           ///< ABA: D = Sᵀ I^A S + rotor inertia
  VectorX<Scalar> d_inverse;                                   ///< ABA: 1 / D (one division per joint)
  VectorX<Scalar> u;                                           ///< ABA: u = τ − Sᵀ p^A
};

namespace detail {

template <typename T>
bool isFiniteScalar(const T& x) {
  using std::isfinite;
  return isfinite(x);
}

/// Every entry finite: a plain loop, where Eigen's allFinite spends about 13 instructions an entry on the
/// short dynamic-size vectors of one call (callgrind).
template <typename V>
bool allEntriesFinite(const V& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!isFiniteScalar(v[k])) return false;
  return true;
}

inline Status checkWorkspace(bool fits) { return fits ? Status::success() : Status::failure(InputError::WorkspaceMismatch); }

/// Length `n` and finite entries, or the given errors (row = the first non-finite entry).
template <typename V>
Status checkJointVector(const V& v, int n, InputError size_error, InputError finite_error) {
  using std::isfinite;
  if (v.size() != n) return Status::failure(size_error, -1, -1, n, static_cast<int>(v.size()));
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!isfinite(v[k])) return Status::failure(finite_error, -1, static_cast<int>(k));
  return Status::success();
}

inline Status checkOutputSize(Eigen::Index rows, Eigen::Index cols, Eigen::Index expected_rows, Eigen::Index expected_cols) {
  if (rows == expected_rows && cols == expected_cols) return Status::success();
  Status s = Status::failure(InputError::OutputSize, -1, -1, static_cast<int>(expected_rows), static_cast<int>(rows));
  s.expected_cols = static_cast<int>(expected_cols);
  s.actual_cols = static_cast<int>(cols);
  return s;
}

template <typename Scalar>
Status checkLink(const Model<Scalar>& model, LinkIndex link, int item = -1) {
  if (link.isValid() && link < model.linkCount()) return Status::success();
  return Status::failure(InputError::LinkOutOfRange, item, -1, model.linkCount(), link.value());
}

}  // namespace detail

}  // namespace vereshchagin
