#pragma once
// Recursive Newton–Euler inverse dynamics (Featherstone, RBDA §5.3), with rotor inertia.

#include "vereshchagin/algorithms/external_wrench.hpp"

namespace vereshchagin {

/// τ = M(q) q̈ + C(q, q̇) q̇ + G(q) − Σ Jᵀ f_ext: the joint torques that realise q̈ under gravity
/// (a physical vector in the root frame, e.g. (0, 0, −9.81)) and the external wrenches.
/// Writes τ (dim dof) and the workspace's kinematics; allocates nothing.
template <typename Scalar, typename Derived>
void rnea(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
          const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& qdd, const Vector3<Scalar>& gravity,
          const LinkWrenches<Scalar>& wrenches, Eigen::MatrixBase<Derived> const& tau_out) {
  auto& tau = const_cast<Eigen::MatrixBase<Derived>&>(tau_out);
  forwardKinematics(model, ws, q, qd, qdd);
  gatherExternalWrenches(model, ws, wrenches);
  // Gravity enters as a fictitious upward acceleration of the base: a_0 = −g.
  const Motion<Scalar> a_base(-gravity, Vector3<Scalar>::Zero());
  for (int i = 0; i < model.dof(); ++i) {
    const Motion<Scalar> a_gravity = ws.x_base[i].applyInverse(a_base);
    const RigidBodyInertia<Scalar>& inertia = model.bodyInertia(i);
    ws.f[i] = inertia * Motion<Scalar>(ws.a[i] + a_gravity) + crossDual(ws.v[i], inertia * ws.v[i]) - ws.f_ext[i];
  }
  for (int i = model.dof() - 1; i >= 0; --i) {
    tau[i] = dot(model.motionSubspace(i), ws.f[i]) + model.rotorInertia(i) * qdd[i];
    const int p = model.parent(i);
    if (p != kRootBody) ws.f[p] += ws.x_parent[i] * ws.f[i];
  }
}

/// rnea without external wrenches.
template <typename Scalar, typename Derived>
void rnea(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
          const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& qdd, const Vector3<Scalar>& gravity,
          Eigen::MatrixBase<Derived> const& tau_out) {
  rnea(model, ws, q, qd, qdd, gravity, LinkWrenches<Scalar>(), tau_out);
}

}  // namespace vereshchagin
