#pragma once
// Geometric Jacobians of links and their time derivative along q̇.

#include "vereshchagin/algorithms/kinematics.hpp"

namespace vereshchagin {

/// The 6×dof geometric Jacobian of `link` in `frame`: J q̇ is linkVelocity(link, frame). Columns of
/// joints that do not move the link are zero. Needs forwardKinematics(q). `jacobian` must be 6×dof.
template <typename Scalar>
Status linkJacobian(const Model<Scalar>& model, const Workspace<Scalar>& ws, LinkIndex link, ReferenceFrame frame,
                    MatrixRef<Scalar> jacobian) {
  Status s = detail::checkWorkspace(ws.fits(model));
  if (s.ok()) s = detail::checkLink(model, link);
  if (s.ok() && !isKnownFrame(frame)) s = Status::failure(InputError::UnknownFrame);
  if (s.ok()) s = detail::checkOutputSize(jacobian.rows(), jacobian.cols(), 6, model.dof());
  if (!s.ok()) return s;
  jacobian.setZero();
  const BodyIndex b = model.bodyOfLink(link);
  if (b == kRootBody) return s;
  const Transform<Scalar> frame_in_base = ws.x_base[b] * frameInBody(model, ws, link, frame);
  for (BodyIndex j = b; j != kRootBody; j = model.parent(j)) {
    jacobian.col(j) = frame_in_base.applyInverse(ws.x_base[j] * model.motionSubspace(j)).toVector();
    if (!detail::allEntriesFinite(jacobian.col(j))) return Status::failure(InputError::NonFiniteResult);
  }
  return s;
}

/// J̇ q̇ of linkJacobian(link, frame): the exact time derivative of J(q(t)) along q̇, which is the
/// acceleration at q̈ = 0 that the frame sees — spatial for Base and Link, classical for BaseAligned
/// (whose reference point moves with the link). Needs forwardKinematics(q, q̇).
template <typename Scalar>
Status linkJacobianDotTimesQd(const Model<Scalar>& model, const Workspace<Scalar>& ws, LinkIndex link,
                              ReferenceFrame frame, Motion<Scalar>& jdot_qd) {
  Status s = detail::checkWorkspace(ws.fits(model));
  if (s.ok()) s = detail::checkLink(model, link);
  if (s.ok() && !isKnownFrame(frame)) s = Status::failure(InputError::UnknownFrame);
  if (!s.ok()) return s;
  jdot_qd = Motion<Scalar>();
  const BodyIndex b = model.bodyOfLink(link);
  if (b == kRootBody) return s;
  Motion<Scalar> bias_base;  // Σ over ancestors of c_j in root coordinates = spatial acceleration at q̈ = 0
  for (BodyIndex j = b; j != kRootBody; j = model.parent(j)) bias_base += ws.x_base[j] * ws.c[j];
  const Transform<Scalar> frame_in_base = ws.x_base[b] * frameInBody(model, ws, link, frame);
  const Motion<Scalar> bias = frame_in_base.applyInverse(bias_base);
  jdot_qd = frame != ReferenceFrame::BaseAligned
                ? bias
                : toAccelerationKind(bias, linkVelocity(model, ws, link, frame), AccelerationKind::Classical);
  if (!detail::allEntriesFinite(jdot_qd.toVector())) return Status::failure(InputError::NonFiniteResult);
  return s;
}

}  // namespace vereshchagin
