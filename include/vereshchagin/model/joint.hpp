#pragma once
// Joints: the closed set the engine supports, their motion subspaces and their transforms.

#include <limits>
#include <string>

#include "vereshchagin/spatial/rotation.hpp"
#include "vereshchagin/spatial/transform.hpp"

namespace vereshchagin {

enum class JointType {
  Revolute,    ///< rotation about `axis`, with position limits
  Continuous,  ///< rotation about `axis`, unlimited
  Prismatic,   ///< translation along `axis`
  Fixed,       ///< no motion: the child is merged into the parent's body for the dynamics
  /// Free-flyer (6 DoF, URDF `floating`): q = (x, y, z, qw, qx, qy, qz), the child frame's position in
  /// the parent frame and its orientation as a unit quaternion; the velocity is the child's spatial
  /// velocity in its own frame, [linear; angular]. Only between the root link and a child of it.
  Floating,
  /// Planar (3 DoF, URDF `planar`): q = (x, y, θ), a translation in the plane normal to `axis` (along
  /// the joint frame's x and y when the axis is z) and a rotation θ about it; the velocity is (ẋ, ẏ, θ̇).
  Planar,
  /// Spherical (3 DoF, builder only: URDF has none): q = (qw, qx, qy, qz), a unit quaternion; the
  /// velocity is the child's angular velocity in its own frame.
  Spherical,
};

inline const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: return "fixed";
    case JointType::Floating: return "floating";
    case JointType::Planar: return "planar";
    case JointType::Spherical: return "spherical";
  }
  return "?";
}

/// False for a value cast from an integer that names none of the types (the builder refuses it).
inline bool isKnownJointType(JointType t) {
  switch (t) {
    case JointType::Revolute:
    case JointType::Continuous:
    case JointType::Prismatic:
    case JointType::Fixed:
    case JointType::Floating:
    case JointType::Planar:
    case JointType::Spherical: return true;
  }
  return false;
}

inline bool isMovable(JointType t) { return t != JointType::Fixed; }
inline bool isRotational(JointType t) { return t == JointType::Revolute || t == JointType::Continuous; }
/// Length of the joint's velocity (q̇, q̈, τ): 6, 3, 3, 1 or 0.
inline int jointVelocitySize(JointType t) {
  switch (t) {
    case JointType::Floating: return 6;
    case JointType::Planar: case JointType::Spherical: return 3;
    case JointType::Fixed: return 0;
    default: return 1;
  }
}
/// Length of the joint's configuration (q): 7 for a free-flyer, 4 for a spherical joint, else as the velocity.
inline int jointConfigurationSize(JointType t) {
  switch (t) {
    case JointType::Floating: return 7;
    case JointType::Spherical: return 4;
    default: return jointVelocitySize(t);
  }
}
/// True for the joints whose configuration holds a unit quaternion (qw, qx, qy, qz), at entry
/// quaternionOffset of the joint's q.
inline bool hasQuaternion(JointType t) { return t == JointType::Floating || t == JointType::Spherical; }
inline int quaternionOffset(JointType t) { return t == JointType::Floating ? 3 : 0; }

/// Limits are kept for users (controllers, planners); the dynamics ignore them. The builder refuses a
/// NaN, lower > upper and a negative velocity or effort limit (infinite means unlimited).
template <typename Scalar>
struct JointLimits {
  Scalar lower = -std::numeric_limits<Scalar>::infinity();
  Scalar upper = std::numeric_limits<Scalar>::infinity();
  Scalar velocity = std::numeric_limits<Scalar>::infinity();
  Scalar effort = std::numeric_limits<Scalar>::infinity();
};

/// A joint as described by the user or a URDF file, before the model is built.
template <typename Scalar>
struct JointDescription {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent;  ///< parent link name
  std::string child;   ///< child link name
  /// Pose of the child link frame in the parent link frame at q = 0 (URDF <origin>).
  Transform<Scalar> origin;
  /// Axis in the child (= joint) frame; normalised when the model is built. The plane's normal for a
  /// planar joint; ignored when fixed, floating or spherical.
  Vector3<Scalar> axis = Vector3<Scalar>::UnitZ();
  JointLimits<Scalar> limits;
  /// Rotor (armature) inertia d [kg m² or kg] added to the joint's diagonal of the mass matrix.
  Scalar rotor_inertia = Scalar(0);
};

/// The motion subspace S of a one-DoF joint in the child frame, [linear; angular].
template <typename Scalar>
Motion<Scalar> jointMotionSubspace(JointType type, const Vector3<Scalar>& axis) {
  if (type == JointType::Prismatic) return Motion<Scalar>(axis, Vector3<Scalar>::Zero());
  if (isRotational(type)) return Motion<Scalar>(Vector3<Scalar>::Zero(), axis);
  return Motion<Scalar>();
}

/// Pose of the moved joint frame in the unmoved one after displacing the joint by q.
template <typename Scalar>
Transform<Scalar> jointMotion(JointType type, const Vector3<Scalar>& axis, const Scalar& q) {
  if (type == JointType::Prismatic) return Transform<Scalar>::fromTranslation(axis * q);
  if (isRotational(type)) return Transform<Scalar>::fromRotation(rotationAxisAngle(axis, q));
  return Transform<Scalar>();
}

/// placement * jointMotion(type, axis, q) without the multiplications by zero or identity: the pose of
/// a body in its parent at q, given the pose at q = 0.
template <typename Scalar>
Transform<Scalar> displacedPlacement(const Transform<Scalar>& placement, JointType type, const Vector3<Scalar>& axis,
                                     const Scalar& q) {
  if (type == JointType::Prismatic)
    return Transform<Scalar>(placement.rotation(), placement.translation() + placement.rotation() * (axis * q));
  if (isRotational(type)) return Transform<Scalar>(placement.rotation() * rotationAxisAngle(axis, q), placement.translation());
  return placement;
}

}  // namespace vereshchagin
