#pragma once
// Geometric Jacobians of links and their time derivative along q̇.

#include "vereshchagin/algorithms/kinematics.hpp"

namespace vereshchagin {

/// The 6×dof geometric Jacobian of `link` in `frame`: J q̇ is linkVelocity(link, frame). Columns of
/// joints that do not move the link are zero. Needs forwardKinematics(q). `jacobian` must be 6×dof.
template <typename Scalar, typename Derived>
void linkJacobian(const Model<Scalar>& model, const Workspace<Scalar>& ws, int link, Frame frame,
                  Eigen::MatrixBase<Derived> const& jacobian_out) {
  auto& jacobian = const_cast<Eigen::MatrixBase<Derived>&>(jacobian_out);
  jacobian.setZero();
  const int b = model.linkBody(link);
  if (b == kRootBody) return;
  const Transform<Scalar> frame_in_base = ws.x_base[b] * frameInBody(model, ws, link, frame);
  for (int j = b; j != kRootBody; j = model.parent(j))
    jacobian.col(j) = frame_in_base.applyInverse(ws.x_base[j] * model.motionSubspace(j)).toVector();
}

/// J̇ q̇ of linkJacobian(link, frame): the exact time derivative of J(q(t)) along q̇, which is the
/// acceleration at q̈ = 0 that the frame sees — spatial for Base and Link, classical for
/// LinkBaseAligned (whose reference point moves with the link). Needs forwardKinematics(q, q̇).
template <typename Scalar>
Motion<Scalar> linkJacobianDotTimesQd(const Model<Scalar>& model, const Workspace<Scalar>& ws, int link, Frame frame) {
  const int b = model.linkBody(link);
  if (b == kRootBody) return Motion<Scalar>();
  Motion<Scalar> bias_base;  // Σ over ancestors of c_j in root coordinates = spatial acceleration at q̈ = 0
  for (int j = b; j != kRootBody; j = model.parent(j)) bias_base += ws.x_base[j] * ws.c[j];
  const Transform<Scalar> frame_in_base = ws.x_base[b] * frameInBody(model, ws, link, frame);
  const Motion<Scalar> bias = frame_in_base.applyInverse(bias_base);
  if (frame != Frame::LinkBaseAligned) return bias;
  return toAccelerationKind(bias, linkVelocity(model, ws, link, frame), AccelerationKind::Classical);
}

}  // namespace vereshchagin
