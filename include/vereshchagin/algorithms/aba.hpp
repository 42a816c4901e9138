#pragma once
// Articulated-body algorithm (Featherstone, RBDA §7.3): forward dynamics in O(n), with rotor inertia.
// The hybrid-dynamics solver runs the same three steps (detail::initArticulatedBody,
// articulatedInwardStep, articulatedOutwardStep) with its constraint terms added; with no constraints
// it is exactly these sweeps.

#include "vereshchagin/algorithms/rnea.hpp"

namespace vereshchagin {

namespace detail {

/// ABA's first outward step for body i (needs the velocities): I^A_i = I_i, p^A_i = v_i ×* I_i v_i − f_ext_i.
template <typename Scalar>
void initArticulatedBody(const Model<Scalar>& model, Workspace<Scalar>& ws, BodyIndex i) {
  ws.inertia_articulated[i].matrix() = model.bodyInertiaMatrix(i);
  ws.bias_articulated[i] = crossDual(ws.v[i], model.bodyInertia(i) * ws.v[i]) - ws.f_ext[i];
}

/// ABA's inward step at joint i: U_i = I^A_i S_i, D_i = S_iᵀ U_i + rotor inertia, u_i = τ_i − S_iᵀ p^A_i,
/// then the parent receives X*(I^A_i − U Uᵀ/D) X⁻¹ and X*(p^A_i + I^a c_i + U u_i/D).
/// S is ±e_k (a coordinate-axis kind: U is one column of I^A, D one entry) or one general axis in the
/// linear or the angular half (U is three columns of I^A times the axis).
template <typename Scalar>
void articulatedInwardStep(const Model<Scalar>& model, Workspace<Scalar>& ws, BodyIndex i, const Scalar& tau_i) {
  const Matrix6<Scalar>& inertia = ws.inertia_articulated[i].matrix();
  const Vector3<Scalar>& axis = model.bodyJointAxis(i);
  const Force<Scalar>& bias = ws.bias_articulated[i];
  const int entry = model.motionSubspaceEntry(i);
  Vector6<Scalar> u_vec;
  if (entry >= 0) {
    const Scalar& sign = axis[entry % 3];
    u_vec = inertia.col(entry) * sign;
    ws.d[i] = inertia(entry, entry) + model.rotorInertia(i);
    ws.u[i] = tau_i - sign * (entry < 3 ? bias.linear()[entry] : bias.angular()[entry - 3]);
  } else {
    const bool prismatic = isPrismaticKind(model.bodyJointKind(i));
    if (prismatic)
      u_vec.noalias() = inertia.template leftCols<3>() * axis;
    else
      u_vec.noalias() = inertia.template rightCols<3>() * axis;
    ws.d[i] = axis.dot(prismatic ? u_vec.template head<3>() : u_vec.template tail<3>()) + model.rotorInertia(i);
    ws.u[i] = tau_i - axis.dot(prismatic ? bias.linear() : bias.angular());
  }
  ws.u_force[i] = Force<Scalar>::fromVector(u_vec);
  const BodyIndex p = model.parent(i);
  if (p == kRootBody) return;
  const Vector6<Scalar> u_over_d = u_vec * (Scalar(1) / ws.d[i]);  // one division, not six
  const ArticulatedBodyInertia<Scalar> ia(Matrix6<Scalar>(inertia - u_over_d * u_vec.transpose()));
  const Force<Scalar> pa = bias + ia * ws.c[i] + Force<Scalar>::fromVector(Vector6<Scalar>(u_over_d * ws.u[i]));
  ws.inertia_articulated[p] += ia.transformed(ws.x_parent[i]);
  ws.bias_articulated[p] += ws.x_parent[i] * pa;
}

/// ABA's last outward step at joint i, with `a_base` = −g the fictitious base acceleration:
/// a'_i = X a_λ + c_i, q̈_i = (u_i − U_iᵀ a'_i − extra) / D_i, ws.a[i] = a'_i + S_i q̈_i (gravity
/// included until removeGravity). `extra` is the solver's constraint term w_iᵀ ν (0 for ABA).
template <typename Scalar>
Scalar articulatedOutwardStep(const Model<Scalar>& model, Workspace<Scalar>& ws, BodyIndex i,
                              const Motion<Scalar>& a_base, const Scalar& extra) {
  const BodyIndex p = model.parent(i);
  const Motion<Scalar> a_in = ws.x_parent[i].applyInverse(p == kRootBody ? a_base : ws.a[p]) + ws.c[i];
  const Scalar qdd = (ws.u[i] - dot(a_in, ws.u_force[i]) - extra) / ws.d[i];
  ws.a[i] = a_in + model.motionSubspace(i) * qdd;
  return qdd;
}

/// The base acceleration a_0 = −g seen in body i: purely linear, R_0iᵀ (−g).
template <typename Scalar>
Motion<Scalar> baseAccelerationInBody(const Workspace<Scalar>& ws, BodyIndex i, const Vector3<Scalar>& gravity) {
  return Motion<Scalar>(-(ws.x_base[i].rotation().transpose() * gravity), Vector3<Scalar>::Zero());
}

/// After the inward sweep: every articulated inertia D is positive (the mass matrix is positive
/// definite), or the body where it is not.
template <typename Scalar>
Status checkArticulatedInertias(const Model<Scalar>& model, const Workspace<Scalar>& ws) {
  for (BodyIndex i(0); i < model.dof(); ++i)
    if (!(ws.d[i] > Scalar(0)) || !isFiniteScalar(ws.d[i])) return Status::failure(InputError::IndefiniteMassMatrix, i);
  return Status::success();
}

/// Turns the accelerations of articulatedOutwardStep into true ones (as forwardKinematics writes them).
template <typename Scalar>
void removeGravity(const Model<Scalar>& model, Workspace<Scalar>& ws, const Vector3<Scalar>& gravity) {
  for (BodyIndex i(0); i < model.dof(); ++i) ws.a[i] -= baseAccelerationInBody(ws, i, gravity);
}

}  // namespace detail

/// q̈ = M⁻¹(τ − C q̇ − G + Σ Jᵀ f_ext). Writes q̈ (dim dof) and the workspace (ws.a holds the true
/// body accelerations afterwards); allocates nothing.
template <typename Scalar>
Status aba(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
           const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& tau, const Vector3<Scalar>& gravity,
           const LinkWrenches<Scalar>& wrenches, VectorRef<Scalar> qdd) {
  Status s = detail::checkDynamicsInput(model, ws, q, qd, gravity, wrenches);
  if (s.ok()) s = detail::checkJointVector(tau, model.dof(), InputError::TorqueSize, InputError::NonFiniteTorque);
  if (s.ok()) s = detail::checkOutputSize(qdd.size(), 1, model.dof(), 1);
  if (!s.ok()) return s;
  detail::positionSweep(model, ws, q);
  detail::velocitySweep(model, ws, qd);
  detail::gatherExternalWrenches(model, ws, wrenches);
  for (BodyIndex i(0); i < model.dof(); ++i) detail::initArticulatedBody(model, ws, i);
  for (BodyIndex i(model.dof() - 1); i >= 0; --i) detail::articulatedInwardStep(model, ws, i, tau[i]);
  s = detail::checkArticulatedInertias(model, ws);
  if (!s.ok()) return s;
  const Motion<Scalar> a_base(-gravity, Vector3<Scalar>::Zero());
  for (BodyIndex i(0); i < model.dof(); ++i) qdd[i] = detail::articulatedOutwardStep(model, ws, i, a_base, Scalar(0));
  detail::removeGravity(model, ws, gravity);
  if (!qdd.allFinite()) return Status::failure(InputError::NonFiniteResult);
  return s;
}

/// aba without external wrenches.
template <typename Scalar>
Status aba(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
           const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& tau, const Vector3<Scalar>& gravity,
           VectorRef<Scalar> qdd) {
  return aba(model, ws, q, qd, tau, gravity, LinkWrenches<Scalar>(), qdd);
}

}  // namespace vereshchagin
