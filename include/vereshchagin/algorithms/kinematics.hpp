#pragma once
// Forward kinematics: poses, velocities and accelerations of every body, and of any link in any
// ReferenceFrame.

#include <stdexcept>
#include <string>

#include "vereshchagin/algorithms/derivative_counts.hpp"
#include "vereshchagin/algorithms/workspace.hpp"
#include "vereshchagin/model/reference_frame.hpp"

namespace vereshchagin {

namespace detail {

// The sweeps without the argument checks (callers have checked).

/// The pose in its parent of a body whose placement is not BodyPlacement::OneDof: the first body of a
/// free-flyer or spherical joint (from its quaternion), or a later one (the identity).
template <typename Scalar>
Transform<Scalar> multiDofPlacement(const Model<Scalar>& model, BodyIndex i, const ConstVectorRef<Scalar>& q) {
  const int k = model.configurationIndexOfBody(i);
  switch (model.bodyPlacement(i)) {
    case BodyPlacement::FreeFlyer:
      return model.treePlacement(i) *
             Transform<Scalar>(rotationFromQuaternion(q[k + 3], q[k + 4], q[k + 5], q[k + 6]), q.template segment<3>(k));
    case BodyPlacement::Spherical:
      return model.treePlacement(i) *
             Transform<Scalar>::fromRotation(rotationFromQuaternion(q[k], q[k + 1], q[k + 2], q[k + 3]));
    default: return Transform<Scalar>();
  }
}

// One-DoF bodies first in every test: the sweeps of a model without multi-DoF joints stay as they were.
template <typename Scalar>
void positionSweep(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q) {
  for (BodyIndex i(0); i < model.dof(); ++i) {
    if (model.bodyPlacement(i) == BodyPlacement::OneDof)
      ws.x_parent[i] = displacedPlacement(model.treePlacement(i), model.bodyJointKind(i), model.bodyJointAxis(i),
                                          q[model.configurationIndexOfBody(i)]);
    else
      ws.x_parent[i] = multiDofPlacement(model, i, q);
    const BodyIndex p = model.parent(i);
    ws.x_base[i] = p == kRootBody ? ws.x_parent[i] : ws.x_base[p] * ws.x_parent[i];
  }
}

/// The velocity of a whole free-flyer or spherical joint whose first body is i: S q̇ over its bodies.
template <typename Scalar>
Motion<Scalar> multiDofJointVelocity(const Model<Scalar>& model, BodyIndex i, const ConstVectorRef<Scalar>& qd) {
  if (model.bodyPlacement(i) == BodyPlacement::FreeFlyer)
    return Motion<Scalar>(qd.template segment<3>(i.value()), qd.template segment<3>(i.value() + 3));
  return Motion<Scalar>(Vector3<Scalar>::Zero(), qd.template segment<3>(i.value()));
}

/// x × (w e_K) for the coordinate axis K: two products where a full cross product takes six, with
/// the same bits (the products with the zero entries of w e_K only add zeros).
template <int K, typename Scalar>
Vector3<Scalar> crossWithAxis(const Vector3<Scalar>& x, const Scalar& w) {
  constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
  Vector3<Scalar> out;
  out[a] = x[b] * w;
  out[b] = -(x[a] * w);
  out[K] = Scalar(0);
  matchDerivativeSize(out[K], w);  // AutoDiff: the zero takes w's derivative size
  return out;
}

/// v_i = v_in + v_J and c_i = v_i × v_J for v_J = rate e_K (linear when Linear, angular otherwise):
/// v_J has one non-zero entry, so v_i adds one number and c_i is one or two short cross products.
template <bool Linear, int K, typename Scalar>
void addAxisVelocity(Motion<Scalar>& v, Motion<Scalar>& c, const Scalar& rate) {
  if constexpr (Linear) {  // prismatic: c = (ω × rate e_K, 0)
    v.linear()[K] += rate;
    c.linear() = crossWithAxis<K>(v.angular(), rate);
    c.angular().setZero();
    matchDerivativeSizes(c.angular(), rate);
  } else {  // revolute: c = (v × rate e_K, ω × rate e_K)
    v.angular()[K] += rate;
    c.linear() = crossWithAxis<K>(v.linear(), rate);
    c.angular() = crossWithAxis<K>(v.angular(), rate);
  }
}

/// v_i and c_i of a one-DoF body whose S = ±e_entry (a coordinate-axis kind), the index of the entry
/// dispatched once to constant indices.
template <typename Scalar>
void axisVelocity(const Model<Scalar>& model, Workspace<Scalar>& ws, BodyIndex i, int entry, const Scalar& qd_i) {
  const BodyIndex p = model.parent(i);
  const Scalar rate = model.bodyJointAxis(i)[entry % 3] * qd_i;  // the axis is +e_k or −e_k
  Motion<Scalar>& v = ws.v[i];
  if (p == kRootBody)
    v = Motion<Scalar>();
  else
    v = ws.x_parent[i].applyInverse(ws.v[p]);
  matchDerivativeSizes(v.linear(), rate);  // AutoDiff: a root body's zero parent velocity
  matchDerivativeSizes(v.angular(), rate);
  Motion<Scalar>& c = ws.c[i];
  switch (entry) {
    case 0: addAxisVelocity<true, 0>(v, c, rate); break;
    case 1: addAxisVelocity<true, 1>(v, c, rate); break;
    case 2: addAxisVelocity<true, 2>(v, c, rate); break;
    case 3: addAxisVelocity<false, 0>(v, c, rate); break;
    case 4: addAxisVelocity<false, 1>(v, c, rate); break;
    default: addAxisVelocity<false, 2>(v, c, rate); break;
  }
}

// c_i = v_i × v_J, the velocity-product acceleration of the joint. For a free-flyer or spherical joint
// the whole joint's term sits on its first body: v_last × v_J = v_in × v_J (model/joint_kind.hpp), and
// its later bodies (the same frame as their parent) get none.
template <typename Scalar>
void velocitySweep(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& qd) {
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const BodyPlacement rule = model.bodyPlacement(i);
    const int entry = model.motionSubspaceEntry(i);
    if (rule == BodyPlacement::OneDof && entry >= 0) {
      axisVelocity(model, ws, i, entry, qd[i]);
      continue;
    }
    const BodyIndex p = model.parent(i);
    const Motion<Scalar> joint_velocity = model.motionSubspace(i) * qd[i];
    if (rule == BodyPlacement::OneDof) {
      ws.v[i] = p == kRootBody ? joint_velocity : ws.x_parent[i].applyInverse(ws.v[p]) + joint_velocity;
      ws.c[i] = ws.v[i].cross(joint_velocity);
    } else if (rule == BodyPlacement::SameAsParent) {
      ws.v[i] = ws.v[p] + joint_velocity;
      ws.c[i] = Motion<Scalar>();
    } else {
      const Motion<Scalar> v_in = p == kRootBody ? Motion<Scalar>() : ws.x_parent[i].applyInverse(ws.v[p]);
      ws.v[i] = v_in + joint_velocity;
      ws.c[i] = v_in.cross(multiDofJointVelocity(model, i, qd));
    }
  }
}

template <typename Scalar>
void accelerationSweep(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& qdd) {
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const BodyIndex p = model.parent(i);
    const Motion<Scalar> a_joint = model.motionSubspace(i) * qdd[i] + ws.c[i];
    ws.a[i] = p == kRootBody ? a_joint : ws.x_parent[i].applyInverse(ws.a[p]) + a_joint;
  }
}

/// Throws std::out_of_range for a link index past the end (the value-returning accessors below:
/// an index that did not come from this model is a programming error).
template <typename Scalar>
void requireLink(const Model<Scalar>& model, LinkIndex link, const char* function) {
  if (!link.isValid() || link >= model.linkCount())
    throw std::out_of_range(std::string(function) + ": link index " + std::to_string(link.value()) + " out of range (" +
                            std::to_string(model.linkCount()) + " links)");
}

/// Throws std::invalid_argument for a frame or kind that is none of the enum's values (an integer
/// cast to it), which the accessors below would otherwise read as some other frame.
inline void requireKnownFrame(ReferenceFrame frame, const char* function) {
  if (!isKnownFrame(frame))
    throw std::invalid_argument(std::string(function) + ": unknown reference frame " + std::to_string(static_cast<int>(frame)) +
                                " (not one of the enum's values)");
}
inline void requireKnownKind(AccelerationKind kind, const char* function) {
  if (!isKnownKind(kind))
    throw std::invalid_argument(std::string(function) + ": unknown acceleration kind " + std::to_string(static_cast<int>(kind)) +
                                " (not one of the enum's values)");
}

}  // namespace detail

namespace detail {

/// q of nq finite entries, every quaternion (qw, qx, qy, qz) of unit norm within kQuaternionNormTolerance
/// (row = the quaternion's first entry in q).
template <typename Scalar>
Status checkConfigurationVector(const Model<Scalar>& model, const ConstVectorRef<Scalar>& q) {
  using std::abs;
  using std::sqrt;
  const Status s = checkJointVector(q, model.nq(), InputError::ConfigurationSize, InputError::NonFiniteConfiguration);
  if (!s.ok() || model.nq() == model.dof()) return s;
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const int k = model.quaternionIndexOfBody(i);
    if (k < 0) continue;
    const Scalar norm = sqrt(q[k] * q[k] + q[k + 1] * q[k + 1] + q[k + 2] * q[k + 2] + q[k + 3] * q[k + 3]);
    if (!(abs(norm - Scalar(1)) <= Scalar(kQuaternionNormTolerance)))
      return Status::failure(InputError::NonUnitQuaternion, -1, k);
  }
  return s;
}

}  // namespace detail

/// Whether q is a configuration of the model (nq finite entries, quaternions of unit norm within
/// kQuaternionNormTolerance): the check every algorithm makes first, for callers that validate q on
/// its own (before a real-time loop, or to word their own message). Allocates nothing.
template <typename Scalar>
Status checkConfiguration(const Model<Scalar>& model, const ConstVectorRef<Scalar>& q) {
  return detail::checkConfigurationVector(model, q);
}

namespace detail {

/// The workspace and q (every algorithm's first checks).
template <typename Scalar>
Status checkConfiguration(const Model<Scalar>& model, const Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q) {
  Status s = checkWorkspace(ws.fits(model));
  if (s.ok()) s = checkDerivativeCounts(model, q);
  return s.ok() ? checkConfigurationVector(model, q) : s;
}

}  // namespace detail

// Every overload checks all its arguments before it writes anything, and what it wrote after:
// finite but extreme inputs (a prismatic q of 1e308) can overflow (NonFiniteResult).

namespace detail {

/// Every pose's translation finite, and with `motions` every body velocity and c (and acceleration)
/// too (the rotations of finite angles are).
template <typename Scalar>
Status checkKinematicsResult(const Model<Scalar>& model, const Workspace<Scalar>& ws, int motions) {
  for (BodyIndex i(0); i < model.dof(); ++i) {
    bool finite = allEntriesFinite(ws.x_base[i].translation());
    if (motions >= 1) finite = finite && allEntriesFinite(ws.v[i].toVector()) && allEntriesFinite(ws.c[i].toVector());
    if (motions >= 2) finite = finite && allEntriesFinite(ws.a[i].toVector());
    if (!finite) return Status::failure(InputError::NonFiniteResult);
  }
  return Status::success();
}

}  // namespace detail

/// Fills ws.x_parent and ws.x_base for configuration q (dim dof).
template <typename Scalar>
Status forwardKinematics(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q) {
  const Status s = detail::checkConfiguration(model, ws, q);
  if (!s.ok()) return s;
  detail::positionSweep(model, ws, q);
  return detail::checkKinematicsResult(model, ws, 0);
}

/// Also fills the body velocities ws.v and velocity-product accelerations ws.c.
template <typename Scalar>
Status forwardKinematics(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
                         const ConstVectorRef<Scalar>& qd) {
  Status s = detail::checkConfiguration(model, ws, q);
  if (s.ok()) s = detail::checkJointVector(qd, model.dof(), InputError::VelocitySize, InputError::NonFiniteVelocity);
  if (!s.ok()) return s;
  detail::positionSweep(model, ws, q);
  detail::velocitySweep(model, ws, qd);
  return detail::checkKinematicsResult(model, ws, 1);
}

/// Also fills the true body accelerations ws.a (gravity is not an acceleration here).
template <typename Scalar>
Status forwardKinematics(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
                         const ConstVectorRef<Scalar>& qd, const ConstVectorRef<Scalar>& qdd) {
  Status s = detail::checkConfiguration(model, ws, q);
  if (s.ok()) s = detail::checkJointVector(qd, model.dof(), InputError::VelocitySize, InputError::NonFiniteVelocity);
  if (s.ok()) s = detail::checkJointVector(qdd, model.dof(), InputError::AccelerationSize, InputError::NonFiniteAcceleration);
  if (!s.ok()) return s;
  detail::positionSweep(model, ws, q);
  detail::velocitySweep(model, ws, qd);
  detail::accelerationSweep(model, ws, qdd);
  return detail::checkKinematicsResult(model, ws, 2);
}

/// Pose of the body frame in the root frame (identity for the root body). Needs forwardKinematics.
template <typename Scalar>
Transform<Scalar> bodyPose(const Workspace<Scalar>& ws, BodyIndex body) {
  return body == kRootBody ? Transform<Scalar>() : ws.x_base[body];
}

/// Pose of the link frame in the root frame. Needs forwardKinematics(q). Throws std::out_of_range for
/// a link index past the end.
template <typename Scalar>
Transform<Scalar> linkPose(const Model<Scalar>& model, const Workspace<Scalar>& ws, LinkIndex link) {
  detail::requireLink(model, link, "linkPose");
  return bodyPose(ws, model.bodyOfLink(link)) * model.linkPlacement(link);
}

/// Pose of `frame` of `link` in the frame of the body the link belongs to: X_body,F. A motion in F is
/// X.applyInverse(v_body); a force given in F acts on the body as X * f_F. Needs forwardKinematics(q).
/// Throws std::out_of_range for a link index past the end, std::invalid_argument for an unknown frame
/// (so do linkVelocity and linkAcceleration, which also checks its kind).
template <typename Scalar>
Transform<Scalar> frameInBody(const Model<Scalar>& model, const Workspace<Scalar>& ws, LinkIndex link,
                              ReferenceFrame frame) {
  detail::requireLink(model, link, "frameInBody");
  detail::requireKnownFrame(frame, "frameInBody");
  const Transform<Scalar>& placement = model.linkPlacement(link);
  switch (frame) {
    case ReferenceFrame::Link: return placement;
    case ReferenceFrame::Base: return bodyPose(ws, model.bodyOfLink(link)).inverse();
    case ReferenceFrame::BaseAligned: {
      const Matrix3<Scalar> r_base_body = bodyPose(ws, model.bodyOfLink(link)).rotation();
      return Transform<Scalar>(r_base_body.transpose(), placement.translation());
    }
  }
  return placement;
}

/// Spatial velocity of the link in `frame`. Needs forwardKinematics(q, q̇).
template <typename Scalar>
Motion<Scalar> linkVelocity(const Model<Scalar>& model, const Workspace<Scalar>& ws, LinkIndex link, ReferenceFrame frame) {
  const Transform<Scalar> x = frameInBody(model, ws, link, frame);
  const BodyIndex b = model.bodyOfLink(link);
  return b == kRootBody ? Motion<Scalar>() : x.applyInverse(ws.v[b]);
}

/// Converts a spatial acceleration in `frame` of the link to the requested kind (Classical adds ω × v
/// of the body point at the frame's reference point).
template <typename Scalar>
Motion<Scalar> toAccelerationKind(const Motion<Scalar>& a_spatial, const Motion<Scalar>& v, AccelerationKind kind) {
  if (kind == AccelerationKind::Spatial) return a_spatial;
  return Motion<Scalar>(a_spatial.linear() + v.angular().cross(v.linear()), a_spatial.angular());
}

/// True acceleration of the link in `frame`, from ws.a: after forwardKinematics(q, q̇, q̈), rnea, aba
/// or HybridDynamics::compute.
template <typename Scalar>
Motion<Scalar> linkAcceleration(const Model<Scalar>& model, const Workspace<Scalar>& ws, LinkIndex link,
                                ReferenceFrame frame, AccelerationKind kind) {
  detail::requireKnownKind(kind, "linkAcceleration");
  const Transform<Scalar> x = frameInBody(model, ws, link, frame);
  const BodyIndex b = model.bodyOfLink(link);
  if (b == kRootBody) return Motion<Scalar>();
  return toAccelerationKind(x.applyInverse(ws.a[b]), x.applyInverse(ws.v[b]), kind);
}

}  // namespace vereshchagin
