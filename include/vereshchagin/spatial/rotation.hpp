#pragma once
// Rotation matrices. Every function returns R_AB for a frame B obtained by rotating frame A:
// its columns are B's axes written in A, so v_A = R_AB v_B.

#include <cmath>

#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

template <typename Scalar>
Matrix3<Scalar> rotationX(const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  Matrix3<Scalar> r;
  r << Scalar(1), Scalar(0), Scalar(0),
       Scalar(0), c, -s,
       Scalar(0), s, c;
  return r;
}

template <typename Scalar>
Matrix3<Scalar> rotationY(const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  Matrix3<Scalar> r;
  r << c, Scalar(0), s,
       Scalar(0), Scalar(1), Scalar(0),
       -s, Scalar(0), c;
  return r;
}

template <typename Scalar>
Matrix3<Scalar> rotationZ(const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  Matrix3<Scalar> r;
  r << c, -s, Scalar(0),
       s, c, Scalar(0),
       Scalar(0), Scalar(0), Scalar(1);
  return r;
}

/// Rotation by `angle` about the unit vector `axis` (Rodrigues): R = cosθ 1 + sinθ [a]× + (1 − cosθ) a aᵀ
/// (the same as 1 + sinθ [a]× + (1 − cosθ) [a]×², since [a]×² = a aᵀ − 1 for a unit axis).
template <typename Scalar>
Matrix3<Scalar> rotationAxisAngle(const Vector3<Scalar>& axis, const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  const Vector3<Scalar> t = (Scalar(1) - c) * axis;
  const Vector3<Scalar> sa = s * axis;
  Matrix3<Scalar> r;
  r << t.x() * axis.x() + c, t.x() * axis.y() - sa.z(), t.x() * axis.z() + sa.y(),
       t.y() * axis.x() + sa.z(), t.y() * axis.y() + c, t.y() * axis.z() - sa.x(),
       t.z() * axis.x() - sa.y(), t.z() * axis.y() + sa.x(), t.z() * axis.z() + c;
  return r;
}

/// URDF's roll-pitch-yaw: rotations about the fixed x, y, z axes in that order, R = Rz(yaw) Ry(pitch) Rx(roll).
template <typename Scalar>
Matrix3<Scalar> rotationRollPitchYaw(const Scalar& roll, const Scalar& pitch, const Scalar& yaw) {
  return rotationZ(yaw) * rotationY(pitch) * rotationX(roll);
}

/// The rotation of the unit quaternion w + xi + yj + zk (normalised here, so any non-zero quaternion
/// is accepted).
template <typename Scalar>
Matrix3<Scalar> rotationFromQuaternion(const Scalar& w, const Scalar& x, const Scalar& y, const Scalar& z) {
  using std::sqrt;
  const Scalar n = sqrt(w * w + x * x + y * y + z * z);
  const Scalar qw = w / n, qx = x / n, qy = y / n, qz = z / n;
  Matrix3<Scalar> r;
  r << Scalar(1) - Scalar(2) * (qy * qy + qz * qz), Scalar(2) * (qx * qy - qz * qw), Scalar(2) * (qx * qz + qy * qw),
       Scalar(2) * (qx * qy + qz * qw), Scalar(1) - Scalar(2) * (qx * qx + qz * qz), Scalar(2) * (qy * qz - qx * qw),
       Scalar(2) * (qx * qz - qy * qw), Scalar(2) * (qy * qz + qx * qw), Scalar(1) - Scalar(2) * (qx * qx + qy * qy);
  return r;
}

/// The unit quaternion (w, x, y, z) of a rotation matrix, with w ≥ 0 (Shepperd's method: branch on the
/// largest diagonal term for accuracy).
template <typename Scalar>
Eigen::Matrix<Scalar, 4, 1> quaternionFromRotation(const Matrix3<Scalar>& r) {
  using std::sqrt;
  Eigen::Matrix<Scalar, 4, 1> q;  // (w, x, y, z)
  const Scalar trace = r.trace();
  if (trace > r(0, 0) && trace > r(1, 1) && trace > r(2, 2)) {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + trace);
    q << s / Scalar(4), (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s;
  } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + r(0, 0) - r(1, 1) - r(2, 2));
    q << (r(2, 1) - r(1, 2)) / s, s / Scalar(4), (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s;
  } else if (r(1, 1) >= r(2, 2)) {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + r(1, 1) - r(0, 0) - r(2, 2));
    q << (r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, s / Scalar(4), (r(1, 2) + r(2, 1)) / s;
  } else {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + r(2, 2) - r(0, 0) - r(1, 1));
    q << (r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, s / Scalar(4);
  }
  if (q(0) < Scalar(0)) q = -q;
  return q;
}

}  // namespace vereshchagin
