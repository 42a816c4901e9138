#pragma once
// Articulated-body algorithm (Featherstone, RBDA §7.3): forward dynamics in O(n), with rotor inertia.
// The hybrid-dynamics solver runs the same three steps (detail::initArticulatedBody,
// articulatedInwardStep, articulatedOutwardStep) with its constraint terms added; with no constraints
// it is exactly these sweeps.
//
// The articulated-body quantities of body i live in its root-aligned frame: the root's axes, origin at
// body i's origin. A joint's rotation is then already applied (each body's inertia, S and c are
// rotated once), and the parent's frame differs by a translation only: the inward step moves I^a to
// the parent with the translation part of the congruence, without the rotations of the 6×6 transform
// a body-coordinate sweep needs at every joint (RBDA §7.3 leaves the frames free). Frames at the
// bodies' own origins keep ABA's accuracy: root coordinates would carry the moment arms to the root
// origin in every inertia and lose up to three digits on light distal links (a long-double reference
// on the KUKA LWR: 1e-13 relative against 1e-16). Poses and velocities stay in body coordinates, and
// each ws.a is turned back into them as its outward step ends.

#include "vereshchagin/algorithms/rnea.hpp"

namespace vereshchagin {

namespace detail {

/// The origin of body i's frame in the parent's root-aligned frame (they differ by this translation).
template <typename Scalar>
Vector3<Scalar> alignedOffset(const Model<Scalar>& model, const Workspace<Scalar>& ws, BodyIndex i) {
  const BodyIndex p = model.parent(i);
  return p == kRootBody ? ws.x_base[i].translation() : Vector3<Scalar>(ws.x_base[i].translation() - ws.x_base[p].translation());
}

/// S_i in body i's root-aligned frame, R S, written into `out` (once per body per call). For a
/// coordinate-axis kind S = ±e_k, so that is ± column k of R in the linear or the angular half.
template <typename Scalar>
void setAlignedSubspace(const Model<Scalar>& model, const Matrix3<Scalar>& r, BodyIndex i, Motion<Scalar>& out) {
  const int entry = model.motionSubspaceEntry(i);
  if (entry < 0) {
    const Motion<Scalar>& s = model.motionSubspace(i);
    out = Motion<Scalar>(r * s.linear(), r * s.angular());
    return;
  }
  const int k = entry < 3 ? entry : entry - 3;
  const Scalar& sign = model.bodyJointAxis(i)[k];
  Vector3<Scalar>& column = entry < 3 ? out.linear() : out.angular();
  Vector3<Scalar>& zero = entry < 3 ? out.angular() : out.linear();
  column = r.col(k) * sign;
  zero.setZero();
}

/// ABA's first step for body i (needs poses and velocities), in its root-aligned frame: S_i, c_i,
/// I^A_i = I_i and p^A_i = v_i ×* I_i v_i − f_ext_i, rotated by R_0i.
template <typename Scalar>
void initArticulatedBody(const Model<Scalar>& model, Workspace<Scalar>& ws, BodyIndex i) {
  const Matrix3<Scalar>& r = ws.x_base[i].rotation();
  const RigidBodyInertia<Scalar>& inertia = model.bodyInertia(i);
  setAlignedSubspace(model, r, i, ws.subspace_aligned[i]);
  ws.c_aligned[i] = Motion<Scalar>(r * ws.c[i].linear(), r * ws.c[i].angular());
  inertia.rotatedMatrix(r, ws.inertia_articulated[i].matrix());
  const Force<Scalar> bias = crossDual(ws.v[i], inertia * ws.v[i]) - ws.f_ext[i];
  ws.bias_articulated[i] = Force<Scalar>(r * bias.linear(), r * bias.angular());
}

/// ABA's inward step at joint i: U_i = I^A_i S_i, D_i = S_iᵀ U_i + rotor inertia, u_i = τ_i − S_iᵀ p^A_i,
/// then the parent receives I^a = I^A_i − U Uᵀ/D and p^A_i + I^a c_i + U u_i/D, moved by the offset
/// of the two frames.
template <typename Scalar>
void articulatedInwardStep(const Model<Scalar>& model, Workspace<Scalar>& ws, BodyIndex i, const Scalar& tau_i) {
  const Matrix6<Scalar>& inertia = ws.inertia_articulated[i].matrix();
  const Motion<Scalar>& s = ws.subspace_aligned[i];
  const Vector6<Scalar> bias = ws.bias_articulated[i].toVector();
  // A one-DoF joint's S lies in one half (linear for a prismatic body, angular for a revolute one), so
  // U = I^A S is three columns of I^A times it, and D and u are 3-vector products.
  Vector6<Scalar> u_vec;
  if (isPrismaticKind(model.bodyJointKind(i))) {
    u_vec.noalias() = inertia.template leftCols<3>() * s.linear();
    ws.d[i] = s.linear().dot(u_vec.template head<3>()) + model.rotorInertia(i);
    ws.u[i] = tau_i - s.linear().dot(bias.template head<3>());
  } else {
    u_vec.noalias() = inertia.template rightCols<3>() * s.angular();
    ws.d[i] = s.angular().dot(u_vec.template tail<3>()) + model.rotorInertia(i);
    ws.u[i] = tau_i - s.angular().dot(bias.template tail<3>());
  }
  ws.u_force[i] = Force<Scalar>::fromVector(u_vec);
  ws.d_inverse[i] = Scalar(1) / ws.d[i];  // the outward step and the solver multiply by it
  const BodyIndex p = model.parent(i);
  if (p == kRootBody) return;
  const Vector6<Scalar> u_over_d = u_vec * ws.d_inverse[i];
  const Vector6<Scalar> c = ws.c_aligned[i].toVector();
  // I^a = I^A − U Uᵀ/D in place: I^A_i is not needed again, and there is no 6 × 6 temporary.
  ArticulatedBodyInertia<Scalar>& ia = ws.inertia_articulated[i];
  ia.matrix().noalias() -= u_over_d * u_vec.transpose();
  const Force<Scalar> pa = Force<Scalar>::fromVector(Vector6<Scalar>(bias + ia.matrix() * c + u_over_d * ws.u[i]));
  const Vector3<Scalar> offset = alignedOffset(model, ws, i);
  ws.inertia_articulated[p].addTranslated(ia, offset);
  ws.bias_articulated[p] += Force<Scalar>(pa.linear(), pa.angular() + offset.cross(pa.linear()));
}

/// ABA's last outward step at joint i, with `a_base` = −g the fictitious base acceleration (root
/// coordinates): a'_i = a_λ moved to body i's origin + c_i, q̈_i = (u_i − U_iᵀ a'_i − extra) / D_i,
/// ws.a_aligned[i] = a'_i + S_i q̈_i (gravity included), and ws.a[i] the true acceleration in body
/// coordinates (the base's −g is the same motion vector at every origin, so it is taken off as is).
/// `extra` is the solver's constraint term w_iᵀ ν (0 for ABA).
/// 1/D multiplies (the inward step kept it): a division would sit on the chain from body to body.
template <typename Scalar>
Scalar articulatedOutwardStep(const Model<Scalar>& model, Workspace<Scalar>& ws, BodyIndex i,
                              const Motion<Scalar>& a_base, const Scalar& extra) {
  const BodyIndex p = model.parent(i);
  const Motion<Scalar>& a_parent = p == kRootBody ? a_base : ws.a_aligned[p];
  const Vector3<Scalar> offset = alignedOffset(model, ws, i);
  const Motion<Scalar> a_in(a_parent.linear() - offset.cross(a_parent.angular()) + ws.c_aligned[i].linear(),
                            a_parent.angular() + ws.c_aligned[i].angular());
  const Scalar qdd = (ws.u[i] - dot(a_in, ws.u_force[i]) - extra) * ws.d_inverse[i];
  ws.a_aligned[i] = a_in + ws.subspace_aligned[i] * qdd;
  const Matrix3<Scalar>& r = ws.x_base[i].rotation();
  const Motion<Scalar> a = ws.a_aligned[i] - a_base;
  ws.a[i] = Motion<Scalar>(r.transpose() * a.linear(), r.transpose() * a.angular());
  return qdd;
}

/// After the inward sweep: every articulated inertia D is positive (the mass matrix is positive
/// definite), or the body where it is not. A D that is not finite overflowed (finite inputs can give
/// no NaN otherwise): that is an overflow, not a non-physical inertia.
template <typename Scalar>
Status checkArticulatedInertias(const Model<Scalar>& model, const Workspace<Scalar>& ws) {
  for (BodyIndex i(0); i < model.dof(); ++i) {
    if (!isFiniteScalar(ws.d[i])) return Status::failure(InputError::NonFiniteResult);
    if (!(ws.d[i] > Scalar(0))) return Status::failure(InputError::IndefiniteMassMatrix, i);
  }
  return Status::success();
}

}  // namespace detail

/// q̈ = M⁻¹(τ − C q̇ − G + Σ Jᵀ f_ext). Writes q̈ (dim dof) and the workspace (ws.a holds the true
/// body accelerations afterwards); allocates nothing.
template <typename Scalar>
Status aba(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
           const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& tau, const Vector3<Scalar>& gravity,
           const LinkWrenches<Scalar>& wrenches, VectorRef<Scalar> qdd) {
  Status s = detail::checkDynamicsInput(model, ws, q, qd, tau, gravity, wrenches);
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
  if (!detail::allEntriesFinite(qdd)) return Status::failure(InputError::NonFiniteResult);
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
