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
};

inline const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: return "fixed";
  }
  return "?";
}

inline bool isMovable(JointType t) { return t != JointType::Fixed; }
inline bool isRotational(JointType t) { return t == JointType::Revolute || t == JointType::Continuous; }

/// Limits are kept for users (controllers, planners); the dynamics ignore them.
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
  /// Axis in the child (= joint) frame; normalised when the model is built. Ignored when fixed.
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
