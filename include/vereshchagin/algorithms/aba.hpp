#pragma once
// Articulated-body algorithm (Featherstone, RBDA §7.3): forward dynamics in O(n), with rotor inertia.
// The hybrid-dynamics solver with no constraints reduces to exactly these sweeps.

#include "vereshchagin/algorithms/external_wrench.hpp"

namespace vereshchagin {

/// q̈ = M⁻¹(τ − C q̇ − G + Σ Jᵀ f_ext). Writes q̈ (dim dof) and the workspace (ws.a holds the true
/// body accelerations afterwards); allocates nothing.
template <typename Scalar, typename Derived>
void aba(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
         const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& tau, const Vector3<Scalar>& gravity,
         const LinkWrenches<Scalar>& wrenches, Eigen::MatrixBase<Derived> const& qdd_out) {
  auto& qdd = const_cast<Eigen::MatrixBase<Derived>&>(qdd_out);
  forwardKinematics(model, ws, q, qd);
  gatherExternalWrenches(model, ws, wrenches);
  for (int i = 0; i < model.dof(); ++i) {
    const RigidBodyInertia<Scalar>& inertia = model.bodyInertia(i);
    ws.inertia_articulated[i] = ArticulatedBodyInertia<Scalar>(inertia);
    ws.bias_articulated[i] = crossDual(ws.v[i], inertia * ws.v[i]) - ws.f_ext[i];
  }
  for (int i = model.dof() - 1; i >= 0; --i) {
    const Motion<Scalar>& s = model.motionSubspace(i);
    ws.u_force[i] = ws.inertia_articulated[i] * s;
    ws.d[i] = dot(s, ws.u_force[i]) + model.rotorInertia(i);
    ws.u[i] = tau[i] - dot(s, ws.bias_articulated[i]);
    const int p = model.parent(i);
    if (p == kRootBody) continue;
    const Vector6<Scalar> u_vec = ws.u_force[i].toVector();
    ArticulatedBodyInertia<Scalar> ia(Matrix6<Scalar>(ws.inertia_articulated[i].matrix() - u_vec * u_vec.transpose() / ws.d[i]));
    const Force<Scalar> pa = ws.bias_articulated[i] + ia * ws.c[i] + ws.u_force[i] * (ws.u[i] / ws.d[i]);
    ws.inertia_articulated[p] += ia.transformed(ws.x_parent[i]);
    ws.bias_articulated[p] += ws.x_parent[i] * pa;
  }
  const Motion<Scalar> a_base(-gravity, Vector3<Scalar>::Zero());
  for (int i = 0; i < model.dof(); ++i) {
    const int p = model.parent(i);
    // Accelerations including the fictitious base acceleration −g.
    const Motion<Scalar> a_in = ws.x_parent[i].applyInverse(p == kRootBody ? a_base : ws.a[p]) + ws.c[i];
    qdd[i] = (ws.u[i] - dot(a_in, ws.u_force[i])) / ws.d[i];
    ws.a[i] = a_in + model.motionSubspace(i) * qdd[i];
  }
  // Remove gravity so that ws.a holds true accelerations, as forwardKinematics does.
  for (int i = 0; i < model.dof(); ++i) ws.a[i] -= ws.x_base[i].applyInverse(a_base);
}

/// aba without external wrenches.
template <typename Scalar, typename Derived>
void aba(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
         const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& tau, const Vector3<Scalar>& gravity,
         Eigen::MatrixBase<Derived> const& qdd_out) {
  aba(model, ws, q, qd, tau, gravity, LinkWrenches<Scalar>(), qdd_out);
}

}  // namespace vereshchagin
