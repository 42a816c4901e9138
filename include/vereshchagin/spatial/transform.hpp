#pragma once
// Plücker transforms stored as a pose. Transform X_AB holds the rotation R_AB (the axes of frame B
// written in A) and the translation p_AB (the origin of B written in A); it maps spatial coordinates
// from B to A: v_A = X_AB * v_B for motion and f_A = X_AB * f_B for force (Featherstone's X* = X⁻ᵀ,
// chosen by the argument's type). Composition reads like the monogram: X_AC = X_AB * X_BC.

#include "vereshchagin/spatial/force.hpp"
#include "vereshchagin/spatial/motion.hpp"

namespace vereshchagin {

template <typename Scalar>
class Transform {
 public:
  /// Identity.
  Transform() : rotation_(Matrix3<Scalar>::Identity()), translation_(Vector3<Scalar>::Zero()) {}
  Transform(const Matrix3<Scalar>& rotation, const Vector3<Scalar>& translation)
      : rotation_(rotation), translation_(translation) {}

  static Transform Identity() { return Transform(); }
  static Transform fromRotation(const Matrix3<Scalar>& r) { return Transform(r, Vector3<Scalar>::Zero()); }
  static Transform fromTranslation(const Vector3<Scalar>& p) { return Transform(Matrix3<Scalar>::Identity(), p); }

  /// R_AB: columns are the axes of B in A's coordinates.
  const Matrix3<Scalar>& rotation() const { return rotation_; }
  Matrix3<Scalar>& rotation() { return rotation_; }
  /// p_AB: the origin of B in A's coordinates.
  const Vector3<Scalar>& translation() const { return translation_; }
  Vector3<Scalar>& translation() { return translation_; }

  /// X_AB * X_BC = X_AC.
  Transform operator*(const Transform& x_bc) const {
    return Transform(rotation_ * x_bc.rotation_, translation_ + rotation_ * x_bc.translation_);
  }
  /// X_BA.
  Transform inverse() const {
    Matrix3<Scalar> rt = rotation_.transpose();
    return Transform(rt, -(rt * translation_));
  }

  /// v_A = X_AB v_B (the 6×6 form is motionMatrix()).
  Motion<Scalar> operator*(const Motion<Scalar>& v_b) const {
    Vector3<Scalar> angular = rotation_ * v_b.angular();
    return Motion<Scalar>(rotation_ * v_b.linear() + translation_.cross(angular), angular);
  }
  /// f_A = X*_AB f_B (the 6×6 form is forceMatrix()).
  Force<Scalar> operator*(const Force<Scalar>& f_b) const {
    Vector3<Scalar> linear = rotation_ * f_b.linear();
    return Force<Scalar>(linear, rotation_ * f_b.angular() + translation_.cross(linear));
  }
  /// v_B = X_AB⁻¹ v_A, without forming the inverse. Equals X*_ABᵀ v_A.
  Motion<Scalar> applyInverse(const Motion<Scalar>& v_a) const {
    return Motion<Scalar>(rotation_.transpose() * (v_a.linear() - translation_.cross(v_a.angular())),
                          rotation_.transpose() * v_a.angular());
  }
  /// f_B = X*_AB⁻¹ f_A, without forming the inverse. Equals X_ABᵀ f_A.
  Force<Scalar> applyInverse(const Force<Scalar>& f_a) const {
    return Force<Scalar>(rotation_.transpose() * f_a.linear(),
                         rotation_.transpose() * (f_a.angular() - translation_.cross(f_a.linear())));
  }

  /// The 6×6 motion transform [R, [p]×R; 0, R] in [linear; angular] order.
  Matrix6<Scalar> motionMatrix() const {
    Matrix6<Scalar> x;
    x.template topLeftCorner<3, 3>() = rotation_;
    x.template topRightCorner<3, 3>() = skew(translation_) * rotation_;
    x.template bottomLeftCorner<3, 3>().setZero();
    x.template bottomRightCorner<3, 3>() = rotation_;
    return x;
  }
  /// The 6×6 force transform [R, 0; [p]×R, R] = motionMatrix()⁻ᵀ in [linear; angular] order.
  Matrix6<Scalar> forceMatrix() const {
    Matrix6<Scalar> x;
    x.template topLeftCorner<3, 3>() = rotation_;
    x.template topRightCorner<3, 3>().setZero();
    x.template bottomLeftCorner<3, 3>() = skew(translation_) * rotation_;
    x.template bottomRightCorner<3, 3>() = rotation_;
    return x;
  }

  template <typename NewScalar>
  Transform<NewScalar> cast() const {
    return Transform<NewScalar>(rotation_.template cast<NewScalar>(), translation_.template cast<NewScalar>());
  }

  bool isApprox(const Transform& o, const Scalar& precision = Eigen::NumTraits<Scalar>::dummy_precision()) const {
    return rotation_.isApprox(o.rotation_, precision) &&
           (translation_ - o.translation_).norm() <= precision * (Scalar(1) + translation_.norm());
  }

 private:
  Matrix3<Scalar> rotation_;
  Vector3<Scalar> translation_;
};

}  // namespace vereshchagin
