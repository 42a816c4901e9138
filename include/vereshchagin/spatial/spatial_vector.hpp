#pragma once
// What motion and force vectors share: two named 3-vectors, [linear; angular] at every 6-vector
// boundary, and the vector-space operations within one type. Motion and Force derive from it (CRTP),
// so a Motion never adds to a Force; what differs (the cross products, how a transform acts) lives
// with each type.

#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

template <typename Derived, typename Scalar>
class SpatialVector {
 public:
  static Derived Zero() { return Derived(); }
  /// From a 6-vector ordered [linear; angular].
  template <typename V>
  static Derived fromVector(const Eigen::MatrixBase<V>& v) {
    return Derived(v.template head<3>(), v.template tail<3>());
  }
  /// As a 6-vector ordered [linear; angular].
  Vector6<Scalar> toVector() const {
    Vector6<Scalar> v;  // two block copies: the comma initialiser was a call of its own in the sweeps
    v.template head<3>() = linear_;
    v.template tail<3>() = angular_;
    return v;
  }

  const Vector3<Scalar>& linear() const { return linear_; }
  Vector3<Scalar>& linear() { return linear_; }
  const Vector3<Scalar>& angular() const { return angular_; }
  Vector3<Scalar>& angular() { return angular_; }

  Derived operator+(const Derived& o) const { return Derived(linear_ + o.linear_, angular_ + o.angular_); }
  Derived operator-(const Derived& o) const { return Derived(linear_ - o.linear_, angular_ - o.angular_); }
  Derived operator-() const { return Derived(-linear_, -angular_); }
  Derived& operator+=(const Derived& o) {
    linear_ += o.linear_;
    angular_ += o.angular_;
    return derived();
  }
  Derived& operator-=(const Derived& o) {
    linear_ -= o.linear_;
    angular_ -= o.angular_;
    return derived();
  }
  Derived operator*(const Scalar& s) const { return Derived(linear_ * s, angular_ * s); }
  friend Derived operator*(const Scalar& s, const Derived& v) { return v * s; }

  bool isApprox(const Derived& o, const Scalar& precision = Eigen::NumTraits<Scalar>::dummy_precision()) const {
    return toVector().isApprox(o.toVector(), precision);
  }

 protected:
  SpatialVector() : linear_(Vector3<Scalar>::Zero()), angular_(Vector3<Scalar>::Zero()) {}
  SpatialVector(const Vector3<Scalar>& linear, const Vector3<Scalar>& angular) : linear_(linear), angular_(angular) {}

 private:
  Derived& derived() { return static_cast<Derived&>(*this); }

  Vector3<Scalar> linear_;
  Vector3<Scalar> angular_;
};

}  // namespace vereshchagin
