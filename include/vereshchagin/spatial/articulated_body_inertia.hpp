#pragma once
// Articulated-body inertia: the symmetric 6×6 apparent inertia of a body with the subtree it carries
// (Featherstone, RBDA §7.2). Unlike a rigid-body inertia it has no mass/centre-of-mass form, so it is
// stored as the matrix itself, [linear; angular] order, operating on motion and returning force.

#include "vereshchagin/spatial/rigid_body_inertia.hpp"

namespace vereshchagin {

template <typename Scalar>
class ArticulatedBodyInertia {
 public:
  /// The zero inertia.
  ArticulatedBodyInertia() : matrix_(Matrix6<Scalar>::Zero()) {}
  explicit ArticulatedBodyInertia(const Matrix6<Scalar>& m) : matrix_(m) {}
  explicit ArticulatedBodyInertia(const RigidBodyInertia<Scalar>& rigid) : matrix_(rigid.matrix()) {}

  static ArticulatedBodyInertia Zero() { return ArticulatedBodyInertia(); }

  const Matrix6<Scalar>& matrix() const { return matrix_; }
  Matrix6<Scalar>& matrix() { return matrix_; }

  /// f = I^A a.
  Force<Scalar> operator*(const Motion<Scalar>& a) const {
    return Force<Scalar>::fromVector(Vector6<Scalar>(matrix_ * a.toVector()));
  }

  ArticulatedBodyInertia operator+(const ArticulatedBodyInertia& o) const {
    return ArticulatedBodyInertia(Matrix6<Scalar>(matrix_ + o.matrix_));
  }
  ArticulatedBodyInertia operator-(const ArticulatedBodyInertia& o) const {
    return ArticulatedBodyInertia(Matrix6<Scalar>(matrix_ - o.matrix_));
  }
  ArticulatedBodyInertia& operator+=(const ArticulatedBodyInertia& o) { matrix_ += o.matrix_; return *this; }
  ArticulatedBodyInertia& operator+=(const RigidBodyInertia<Scalar>& o) { matrix_ += o.matrix(); return *this; }

  /// Re-expresses an inertia given in frame B in frame A: I_A = X*_AB I_B X_BA, computed by blocks.
  /// With I_B = [M H; Hᵀ J] rotated into A's axes (M' = R M Rᵀ, ...) and P = [p]×:
  /// I_A = [M', H' − M'P; PM' + H'ᵀ, J' + PH' − H'ᵀP − PM'P].
  ArticulatedBodyInertia transformed(const Transform<Scalar>& x_ab) const {
    const Matrix3<Scalar>& r = x_ab.rotation();
    const Matrix3<Scalar> m = r * matrix_.template topLeftCorner<3, 3>() * r.transpose();
    const Matrix3<Scalar> h = r * matrix_.template topRightCorner<3, 3>() * r.transpose();
    const Matrix3<Scalar> j = r * matrix_.template bottomRightCorner<3, 3>() * r.transpose();
    const Matrix3<Scalar> p = skew(x_ab.translation());
    const Matrix3<Scalar> top_right = h - m * p;
    Matrix6<Scalar> out;
    out.template topLeftCorner<3, 3>() = m;
    out.template topRightCorner<3, 3>() = top_right;
    out.template bottomLeftCorner<3, 3>() = top_right.transpose();
    out.template bottomRightCorner<3, 3>() = j + p * h - h.transpose() * p - p * m * p;
    return ArticulatedBodyInertia(out);
  }

  template <typename NewScalar>
  ArticulatedBodyInertia<NewScalar> cast() const {
    return ArticulatedBodyInertia<NewScalar>(matrix_.template cast<NewScalar>());
  }

 private:
  Matrix6<Scalar> matrix_;
};

}  // namespace vereshchagin
