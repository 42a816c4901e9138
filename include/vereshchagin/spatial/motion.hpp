#pragma once
// Motion vectors: twists and spatial accelerations, [linear; angular] = [v; ω] at every 6-vector
// boundary. The linear part is the velocity of the body point at the reference point of the frame
// the vector is written in (Plücker coordinates), not the velocity of some other point.

#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

template <typename Scalar>
class Motion {
 public:
  /// Zero motion.
  Motion() : linear_(Vector3<Scalar>::Zero()), angular_(Vector3<Scalar>::Zero()) {}
  Motion(const Vector3<Scalar>& linear, const Vector3<Scalar>& angular)
      : linear_(linear), angular_(angular) {}

  static Motion Zero() { return Motion(); }
  /// From a 6-vector ordered [linear; angular].
  template <typename Derived>
  static Motion fromVector(const Eigen::MatrixBase<Derived>& v) {
    return Motion(v.template head<3>(), v.template tail<3>());
  }
  /// As a 6-vector ordered [linear; angular].
  Vector6<Scalar> toVector() const {
    Vector6<Scalar> v;
    v << linear_, angular_;
    return v;
  }

  const Vector3<Scalar>& linear() const { return linear_; }
  Vector3<Scalar>& linear() { return linear_; }
  const Vector3<Scalar>& angular() const { return angular_; }
  Vector3<Scalar>& angular() { return angular_; }

  Motion operator+(const Motion& o) const { return Motion(linear_ + o.linear_, angular_ + o.angular_); }
  Motion operator-(const Motion& o) const { return Motion(linear_ - o.linear_, angular_ - o.angular_); }
  Motion operator-() const { return Motion(-linear_, -angular_); }
  Motion& operator+=(const Motion& o) { linear_ += o.linear_; angular_ += o.angular_; return *this; }
  Motion& operator-=(const Motion& o) { linear_ -= o.linear_; angular_ -= o.angular_; return *this; }
  Motion operator*(const Scalar& s) const { return Motion(linear_ * s, angular_ * s); }
  friend Motion operator*(const Scalar& s, const Motion& m) { return m * s; }

  /// The motion cross product this × m (Featherstone's crm(this) m): the rate of change of m
  /// when it is carried along by a frame moving with this velocity.
  Motion cross(const Motion& m) const {
    return Motion(angular_.cross(m.linear_) + linear_.cross(m.angular_), angular_.cross(m.angular_));
  }

  template <typename NewScalar>
  Motion<NewScalar> cast() const {
    return Motion<NewScalar>(linear_.template cast<NewScalar>(), angular_.template cast<NewScalar>());
  }

  bool isApprox(const Motion& o, const Scalar& precision = Eigen::NumTraits<Scalar>::dummy_precision()) const {
    return toVector().isApprox(o.toVector(), precision);
  }

 private:
  Vector3<Scalar> linear_;
  Vector3<Scalar> angular_;
};

}  // namespace vereshchagin
