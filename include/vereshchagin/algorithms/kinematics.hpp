#pragma once
// Forward kinematics: poses, velocities and accelerations of every body, and of any link in any Frame.

#include "vereshchagin/algorithms/workspace.hpp"
#include "vereshchagin/model/frame.hpp"

namespace vereshchagin {

/// Fills ws.x_parent and ws.x_base for configuration q (dim dof).
template <typename Scalar>
void forwardKinematics(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q) {
  for (int i = 0; i < model.dof(); ++i) {
    ws.x_parent[i] = displacedPlacement(model.treePlacement(i), model.jointType(i), model.jointAxis(i), q[i]);
    const int p = model.parent(i);
    ws.x_base[i] = p == kRootBody ? ws.x_parent[i] : ws.x_base[p] * ws.x_parent[i];
  }
}

/// Also fills the body velocities ws.v and velocity-product accelerations ws.c.
template <typename Scalar>
void forwardKinematics(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
                       const ConstVectorRef<Scalar>& qd) {
  forwardKinematics(model, ws, q);
  for (int i = 0; i < model.dof(); ++i) {
    const int p = model.parent(i);
    const Motion<Scalar> joint_velocity = model.motionSubspace(i) * qd[i];
    ws.v[i] = p == kRootBody ? joint_velocity : ws.x_parent[i].applyInverse(ws.v[p]) + joint_velocity;
    ws.c[i] = ws.v[i].cross(joint_velocity);
  }
}

/// Also fills the true body accelerations ws.a (gravity is not an acceleration here).
template <typename Scalar>
void forwardKinematics(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
                       const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& qdd) {
  forwardKinematics(model, ws, q, qd);
  for (int i = 0; i < model.dof(); ++i) {
    const int p = model.parent(i);
    const Motion<Scalar> a_joint = model.motionSubspace(i) * qdd[i] + ws.c[i];
    ws.a[i] = p == kRootBody ? a_joint : ws.x_parent[i].applyInverse(ws.a[p]) + a_joint;
  }
}

/// Pose of the body frame in the root frame (identity for the root body). Needs forwardKinematics.
template <typename Scalar>
Transform<Scalar> bodyPose(const Workspace<Scalar>& ws, int body) {
  return body == kRootBody ? Transform<Scalar>() : ws.x_base[body];
}

/// Pose of the link frame in the root frame. Needs forwardKinematics(q).
template <typename Scalar>
Transform<Scalar> linkPose(const Model<Scalar>& model, const Workspace<Scalar>& ws, int link) {
  return bodyPose(ws, model.linkBody(link)) * model.linkPlacement(link);
}

/// Pose of `frame` of `link` in the frame of the body the link belongs to: X_body,F. A motion in F is
/// X.applyInverse(v_body); a force given in F acts on the body as X * f_F.
template <typename Scalar>
Transform<Scalar> frameInBody(const Model<Scalar>& model, const Workspace<Scalar>& ws, int link, Frame frame) {
  const Transform<Scalar>& placement = model.linkPlacement(link);
  switch (frame) {
    case Frame::Link: return placement;
    case Frame::Base: return bodyPose(ws, model.linkBody(link)).inverse();
    case Frame::LinkBaseAligned: {
      const Matrix3<Scalar> r_base_body = bodyPose(ws, model.linkBody(link)).rotation();
      return Transform<Scalar>(r_base_body.transpose(), placement.translation());
    }
  }
  return placement;
}

/// Spatial velocity of the link in `frame`. Needs forwardKinematics(q, q̇).
template <typename Scalar>
Motion<Scalar> linkVelocity(const Model<Scalar>& model, const Workspace<Scalar>& ws, int link, Frame frame) {
  const int b = model.linkBody(link);
  if (b == kRootBody) return Motion<Scalar>();
  return frameInBody(model, ws, link, frame).applyInverse(ws.v[b]);
}

/// Converts a spatial acceleration in `frame` of the link to the requested kind (Classical adds ω × v
/// of the body point at the frame's reference point).
template <typename Scalar>
Motion<Scalar> toAccelerationKind(const Motion<Scalar>& a_spatial, const Motion<Scalar>& v, AccelerationKind kind) {
  if (kind == AccelerationKind::Spatial) return a_spatial;
  return Motion<Scalar>(a_spatial.linear() + v.angular().cross(v.linear()), a_spatial.angular());
}

/// True acceleration of the link in `frame`. Needs forwardKinematics(q, q̇, q̈).
template <typename Scalar>
Motion<Scalar> linkAcceleration(const Model<Scalar>& model, const Workspace<Scalar>& ws, int link, Frame frame,
                                AccelerationKind kind) {
  const int b = model.linkBody(link);
  if (b == kRootBody) return Motion<Scalar>();
  const Transform<Scalar> x = frameInBody(model, ws, link, frame);
  return toAccelerationKind(x.applyInverse(ws.a[b]), x.applyInverse(ws.v[b]), kind);
}

}  // namespace vereshchagin
