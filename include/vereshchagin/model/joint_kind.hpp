#pragma once
// How the engine moves a joint, decided once when the model is built. A one-DoF joint whose axis is a
// coordinate axis of its frame (±x, ±y or ±z: what URDF files almost always say) has a motion subspace
// S = ±e_k with a single non-zero entry, so the sweeps read one column of an inertia instead of
// multiplying by S, and X_J(q) is a plane rotation or a shift along one column (displacedPlacement below).
// Any other axis keeps the general formulas. The kinds change no result beyond rounding: frames, q,
// Jacobians and every output are those of the joint as described.
//
// A joint of k > 1 degrees of freedom becomes k consecutive bodies, one per velocity coordinate, each
// with a coordinate-axis kind (BodyPlacement below says how each one's pose follows from q):
//   free-flyer  PrismaticX, PrismaticY, PrismaticZ, RevoluteX, RevoluteY, RevoluteZ: S = 1 (6×6);
//   spherical   RevoluteX, RevoluteY, RevoluteZ: S = [0; 1];
//   planar      two prismatic bodies in the plane, then a revolute one about its normal.
// For free-flyers and spherical joints the k frames coincide at every q (the pose comes from the
// quaternion in one step), so the sweeps see k one-DoF joints with identity transforms between them:
// the k×k block D of a multi-DoF joint is eliminated as k rank-one steps, the same terms that the
// joint's own k×k formulas would give. The velocity-product term v × S q̇ of the whole joint is put on
// its first body (the bodies in between are massless, so only the sum along the joint matters).

#include <cmath>
#include <cstdint>

#include "vereshchagin/model/joint.hpp"

namespace vereshchagin {

enum class JointKind : std::uint8_t {
  RevoluteX, RevoluteY, RevoluteZ,     ///< rotation about ±x, ±y, ±z of the body frame
  PrismaticX, PrismaticY, PrismaticZ,  ///< translation along ±x, ±y, ±z
  RevoluteAxis,                        ///< rotation about any other unit axis
  PrismaticAxis,                       ///< translation along any other unit axis
};

/// How a body's pose in its parent body follows from q.
enum class BodyPlacement : std::uint8_t {
  OneDof,        ///< treePlacement · X_J(q_i) of the body's one coordinate (displacedPlacement)
  FreeFlyer,     ///< treePlacement · (R(quaternion), position): the first body of a free-flyer
  Spherical,     ///< treePlacement · R(quaternion): the first body of a spherical joint
  SameAsParent,  ///< the identity: a later body of a free-flyer or spherical joint
};

/// The coordinate axis (0, 1, 2) of a coordinate-axis kind, −1 for a general axis.
inline int jointKindAxis(JointKind kind) {
  switch (kind) {
    case JointKind::RevoluteX: case JointKind::PrismaticX: return 0;
    case JointKind::RevoluteY: case JointKind::PrismaticY: return 1;
    case JointKind::RevoluteZ: case JointKind::PrismaticZ: return 2;
    default: return -1;
  }
}

inline bool isPrismaticKind(JointKind kind) {
  return kind == JointKind::PrismaticX || kind == JointKind::PrismaticY || kind == JointKind::PrismaticZ ||
         kind == JointKind::PrismaticAxis;
}

/// Index into a [linear; angular] 6-vector of the one non-zero entry of S, or −1 for a general axis.
inline int jointKindSubspaceIndex(JointKind kind) {
  const int k = jointKindAxis(kind);
  return k < 0 ? -1 : (isPrismaticKind(kind) ? k : 3 + k);
}

/// The kind of a movable joint with unit `axis` (exactly ±e_k, or anything else).
template <typename Scalar>
JointKind jointKindOf(JointType type, const Vector3<Scalar>& axis) {
  const bool prismatic = type == JointType::Prismatic;
  for (int k = 0; k < 3; ++k) {
    const bool along_k = axis[(k + 1) % 3] == Scalar(0) && axis[(k + 2) % 3] == Scalar(0) &&
                         (axis[k] == Scalar(1) || axis[k] == Scalar(-1));
    if (along_k) return static_cast<JointKind>((prismatic ? 3 : 0) + k);
  }
  return prismatic ? JointKind::PrismaticAxis : JointKind::RevoluteAxis;
}

/// displacedPlacement for a joint of this kind: for a coordinate axis ±e_k, a rotation turns only the
/// two columns of R other than k (R Rot_k(±q)), and a shift adds ±q times column k of R.
template <typename Scalar>
Transform<Scalar> displacedPlacement(const Transform<Scalar>& placement, JointKind kind, const Vector3<Scalar>& axis,
                                     const Scalar& q) {
  const int k = jointKindAxis(kind);
  const bool prismatic = isPrismaticKind(kind);
  if (k < 0) return displacedPlacement(placement, prismatic ? JointType::Prismatic : JointType::Revolute, axis, q);
  const Scalar q_signed = axis[k] * q;  // the axis is +e_k or −e_k
  const Matrix3<Scalar>& r = placement.rotation();
  Transform<Scalar> x = placement;
  if (prismatic) {
    x.translation() += r.col(k) * q_signed;
  } else {
    using std::cos;
    using std::sin;
    const Scalar c = cos(q_signed), s = sin(q_signed);
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    x.rotation().col(a) = c * r.col(a) + s * r.col(b);
    x.rotation().col(b) = c * r.col(b) - s * r.col(a);
  }
  // AutoDiff: the entries the joint leaves alone are constants with empty derivative vectors; give
  // them q's size, as the general formulas do, so that later expressions can combine them.
  matchDerivativeSizes(x.rotation(), q_signed);
  matchDerivativeSizes(x.translation(), q_signed);
  return x;
}

}  // namespace vereshchagin
