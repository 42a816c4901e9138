#pragma once
// Recursive Newton–Euler inverse dynamics (Featherstone, RBDA §5.3), with rotor inertia.

#include <type_traits>

#include "vereshchagin/algorithms/external_wrench.hpp"

namespace vereshchagin {

namespace detail {

/// The checks every dynamics call shares: the workspace, q, q̇, gravity and the wrenches; with AutoDiff
/// scalars also one derivative count for all of them, the model and `joint_input` (the call's τ or q̈,
/// whose own size and finiteness the caller checks).
template <typename Scalar>
Status checkDynamicsInput(const Model<Scalar>& model, const Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
                          const ConstVectorRef<Scalar>& qd, [[maybe_unused]] const ConstVectorRef<Scalar>& joint_input,
                          const Vector3<Scalar>& gravity, const LinkWrenches<Scalar>& wrenches) {
  Status s = checkConfiguration(model, ws, q);
  if (s.ok()) s = checkJointVector(qd, model.dof(), InputError::VelocitySize, InputError::NonFiniteVelocity);
  if (s.ok() && !gravity.allFinite()) s = Status::failure(InputError::NonFiniteGravity);
  if (s.ok()) s = checkWrenches(model, wrenches);
  if constexpr (!std::is_arithmetic<Scalar>::value) {
    if (s.ok()) {
      DerivativeCounts<Scalar> counts(model);
      counts.add(q);
      counts.add(qd);
      counts.add(joint_input);
      counts.add(gravity);
      for (const auto& w : wrenches) {
        counts.add(w.wrench.linear());
        counts.add(w.wrench.angular());
      }
      s = counts.status();
    }
  }
  return s;
}

}  // namespace detail

/// τ = M(q) q̈ + C(q, q̇) q̇ + G(q) − Σ Jᵀ f_ext: the joint torques that realise q̈ under gravity
/// (a physical vector in the root frame, e.g. (0, 0, −9.81)) and the external wrenches.
/// Writes τ (dim dof) and the workspace's kinematics (ws.a: the true accelerations); allocates nothing.
template <typename Scalar>
Status rnea(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
            const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& qdd, const Vector3<Scalar>& gravity,
            const LinkWrenches<Scalar>& wrenches, VectorRef<Scalar> tau) {
  Status s = detail::checkDynamicsInput(model, ws, q, qd, qdd, gravity, wrenches);
  if (s.ok()) s = detail::checkJointVector(qdd, model.dof(), InputError::AccelerationSize, InputError::NonFiniteAcceleration);
  if (s.ok()) s = detail::checkOutputSize(tau.size(), 1, model.dof(), 1);
  if (!s.ok()) return s;
  detail::positionSweep(model, ws, q);
  detail::velocitySweep(model, ws, qd);
  detail::accelerationSweep(model, ws, qdd);
  detail::gatherExternalWrenches(model, ws, wrenches);
  // Gravity enters as a fictitious upward acceleration of the base: a_0 = −g.
  const Motion<Scalar> a_base(-gravity, Vector3<Scalar>::Zero());
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const Motion<Scalar> a_gravity = ws.x_base[i].applyInverse(a_base);
    const RigidBodyInertia<Scalar>& inertia = model.bodyInertia(i);
    ws.f[i] = inertia * Motion<Scalar>(ws.a[i] + a_gravity) + crossDual(ws.v[i], inertia * ws.v[i]) - ws.f_ext[i];
  }
  for (BodyIndex i(model.dof() - 1); i >= 0; --i) {
    tau[i] = dot(model.motionSubspace(i), ws.f[i]) + model.rotorInertia(i) * qdd[i];
    const BodyIndex p = model.parent(i);
    if (p != kRootBody) ws.f[p] += ws.x_parent[i] * ws.f[i];
  }
  if (!detail::allEntriesFinite(tau)) return Status::failure(InputError::NonFiniteResult);
  return s;
}

/// rnea without external wrenches.
template <typename Scalar>
Status rnea(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
            const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& qdd, const Vector3<Scalar>& gravity,
            VectorRef<Scalar> tau) {
  return rnea(model, ws, q, qd, qdd, gravity, LinkWrenches<Scalar>(), tau);
}

}  // namespace vereshchagin
