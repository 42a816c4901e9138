#pragma once
// Force vectors: wrenches and momenta, [linear; angular] = [f; n] at every 6-vector boundary.
// The angular part is the moment about the reference point of the frame it is written in.

#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

template <typename Scalar>
class Force {
 public:
  /// Zero force.
  Force() : linear_(Vector3<Scalar>::Zero()), angular_(Vector3<Scalar>::Zero()) {}
  Force(const Vector3<Scalar>& linear, const Vector3<Scalar>& angular)
      : linear_(linear), angular_(angular) {}

  static Force Zero() { return Force(); }
  /// From a 6-vector ordered [force; moment].
  template <typename Derived>
  static Force fromVector(const Eigen::MatrixBase<Derived>& v) {
    return Force(v.template head<3>(), v.template tail<3>());
  }
  /// As a 6-vector ordered [force; moment].
  Vector6<Scalar> toVector() const {
    Vector6<Scalar> v;
    v << linear_, angular_;
    return v;
  }

  const Vector3<Scalar>& linear() const { return linear_; }
  Vector3<Scalar>& linear() { return linear_; }
  const Vector3<Scalar>& angular() const { return angular_; }
  Vector3<Scalar>& angular() { return angular_; }

  Force operator+(const Force& o) const { return Force(linear_ + o.linear_, angular_ + o.angular_); }
  Force operator-(const Force& o) const { return Force(linear_ - o.linear_, angular_ - o.angular_); }
  Force operator-() const { return Force(-linear_, -angular_); }
  Force& operator+=(const Force& o) { linear_ += o.linear_; angular_ += o.angular_; return *this; }
  Force& operator-=(const Force& o) { linear_ -= o.linear_; angular_ -= o.angular_; return *this; }
  Force operator*(const Scalar& s) const { return Force(linear_ * s, angular_ * s); }
  friend Force operator*(const Scalar& s, const Force& f) { return f * s; }

  template <typename NewScalar>
  Force<NewScalar> cast() const {
    return Force<NewScalar>(linear_.template cast<NewScalar>(), angular_.template cast<NewScalar>());
  }

  bool isApprox(const Force& o, const Scalar& precision = Eigen::NumTraits<Scalar>::dummy_precision()) const {
    return toVector().isApprox(o.toVector(), precision);
  }

 private:
  Vector3<Scalar> linear_;
  Vector3<Scalar> angular_;
};

}  // namespace vereshchagin
