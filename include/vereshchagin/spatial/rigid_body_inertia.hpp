#pragma once
// The inertia of one rigid body: mass m, centre of mass c and rotational inertia I_c about the centre
// of mass, all written in the frame the inertia is expressed in. This triple is what URDF gives and
// what stays exact under addition and transformation; the 6×6 spatial form is derived from it.

#include <cmath>

#include <Eigen/Eigenvalues>

#include "vereshchagin/spatial/transform.hpp"

namespace vereshchagin {

template <typename Scalar>
class RigidBodyInertia {
 public:
  /// A massless body (the zero inertia).
  RigidBodyInertia()
      : mass_(Scalar(0)), com_(Vector3<Scalar>::Zero()), inertia_com_(Matrix3<Scalar>::Zero()),
        inertia_origin_(Matrix3<Scalar>::Zero()) {}
  /// \param mass        m [kg]
  /// \param com         centre of mass c [m] in this frame
  /// \param inertia_com rotational inertia about the centre of mass [kg m²], axes of this frame
  RigidBodyInertia(const Scalar& mass, const Vector3<Scalar>& com, const Matrix3<Scalar>& inertia_com)
      : mass_(mass), com_(com), inertia_com_(inertia_com), inertia_origin_(parallelAxis(mass, com, inertia_com)) {}

  static RigidBodyInertia Zero() { return RigidBodyInertia(); }

  const Scalar& mass() const { return mass_; }
  const Vector3<Scalar>& com() const { return com_; }
  const Matrix3<Scalar>& inertiaAboutCom() const { return inertia_com_; }
  /// Rotational inertia about the frame origin: I_c + m ([c]×)ᵀ[c]× (parallel-axis theorem).
  const Matrix3<Scalar>& inertiaAboutOrigin() const { return inertia_origin_; }

  /// Momentum h = I v of a body moving with velocity v (same frame): f = m (v + ω × c),
  /// n = I_c ω + c × f.
  Force<Scalar> operator*(const Motion<Scalar>& v) const {
    Vector3<Scalar> linear = mass_ * (v.linear() + v.angular().cross(com_));
    return Force<Scalar>(linear, inertia_com_ * v.angular() + com_.cross(linear));
  }

  /// The inertia of the two bodies rigidly joined (both expressed in the same frame).
  RigidBodyInertia operator+(const RigidBodyInertia& o) const {
    const Scalar mass = mass_ + o.mass_;
    if (!(mass > Scalar(0))) {  // massless pair: no centre of mass; pure rotational inertia adds
      return RigidBodyInertia(mass, Vector3<Scalar>::Zero(), inertia_com_ + o.inertia_com_);
    }
    const Vector3<Scalar> com = (mass_ * com_ + o.mass_ * o.com_) / mass;
    const Matrix3<Scalar> d1 = skew(Vector3<Scalar>(com_ - com));
    const Matrix3<Scalar> d2 = skew(Vector3<Scalar>(o.com_ - com));
    return RigidBodyInertia(mass, com, inertia_com_ + o.inertia_com_ - mass_ * d1 * d1 - o.mass_ * d2 * d2);
  }
  RigidBodyInertia& operator+=(const RigidBodyInertia& o) { return *this = *this + o; }

  /// Re-expresses an inertia given in frame B in frame A: I_A = X*_AB I_B X_BA.
  RigidBodyInertia transformed(const Transform<Scalar>& x_ab) const {
    return RigidBodyInertia(mass_, x_ab.rotation() * com_ + x_ab.translation(),
                            x_ab.rotation() * inertia_com_ * x_ab.rotation().transpose());
  }

  /// The 6×6 matrix of this inertia with its axes turned by r about the frame origin, written into
  /// `out` (ABA forms one per body per call; r = 1 gives matrix()): h = m R c, and the rotational
  /// block R I_o Rᵀ from its upper triangle, I_o the inertia about the origin (kept with the inertia:
  /// the parallel-axis terms are not redone at every call).
  void rotatedMatrix(const Matrix3<Scalar>& r, Matrix6<Scalar>& out) const {
    const Vector3<Scalar> h = mass_ * (r * com_);
    Scalar ri[3][3];  // R I_o
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        ri[a][b] = r(a, 0) * inertia_origin_(0, b) + r(a, 1) * inertia_origin_(1, b) + r(a, 2) * inertia_origin_(2, b);
    auto rotated = [&](int a, int b) { return ri[a][0] * r(b, 0) + ri[a][1] * r(b, 1) + ri[a][2] * r(b, 2); };
    out(3, 3) = rotated(0, 0);
    out(4, 4) = rotated(1, 1);
    out(5, 5) = rotated(2, 2);
    out(3, 4) = out(4, 3) = rotated(0, 1);
    out(3, 5) = out(5, 3) = rotated(0, 2);
    out(4, 5) = out(5, 4) = rotated(1, 2);
    // [m 1, −[h]×; [h]×, ·] with h = m R c.
    out.template topLeftCorner<3, 3>().setZero();
    out(0, 0) = out(1, 1) = out(2, 2) = mass_;
    out(0, 3) = out(3, 0) = Scalar(0);
    out(1, 4) = out(4, 1) = Scalar(0);
    out(2, 5) = out(5, 2) = Scalar(0);
    out(0, 4) = out(4, 0) = h[2];
    out(0, 5) = out(5, 0) = -h[1];
    out(1, 3) = out(3, 1) = -h[2];
    out(1, 5) = out(5, 1) = h[0];
    out(2, 3) = out(3, 2) = h[1];
    out(2, 4) = out(4, 2) = -h[0];
  }
  /// The 6×6 spatial inertia [m 1, −m[c]×; m[c]×, I_c − m[c]×[c]×] in [linear; angular] order.
  Matrix6<Scalar> matrix() const {
    Matrix6<Scalar> i;
    rotatedMatrix(Matrix3<Scalar>::Identity(), i);
    return i;
  }

  /// True when this is a real body: finite numbers, positive mass, and a symmetric, positive-definite
  /// I_c whose principal moments satisfy the triangle inequality (each ≤ the sum of the other two).
  /// `relative_tolerance` allows for rounding in published data and in our own sums and transforms
  /// (relative to the largest moment); the default is 1e-9, or 100 ε for scalars coarser than that.
  bool isPhysicallyValid(const Scalar& relative_tolerance = defaultValidityTolerance()) const {
    return whyNotPhysicallyValid(relative_tolerance) == nullptr;
  }
  /// nullptr when physically valid, otherwise a short reason for error messages.
  const char* whyNotPhysicallyValid(const Scalar& relative_tolerance = defaultValidityTolerance()) const {
    using std::abs;
    using std::isfinite;
    if (!isfinite(mass_) || !com_.allFinite() || !inertia_com_.allFinite()) return "non-finite value";
    if (!(mass_ > Scalar(0))) return "mass is not positive";
    const Scalar scale = inertia_com_.cwiseAbs().maxCoeff();
    if (!((inertia_com_ - inertia_com_.transpose()).cwiseAbs().maxCoeff() <= relative_tolerance * scale))
      return "rotational inertia is not symmetric";
    Eigen::SelfAdjointEigenSolver<Matrix3<Scalar>> eig(inertia_com_, Eigen::EigenvaluesOnly);
    const Vector3<Scalar> moments = eig.eigenvalues();  // ascending
    if (!(moments(0) > Scalar(0))) return "rotational inertia is not positive definite";
    if (moments(2) > moments(0) + moments(1) + relative_tolerance * moments(2))
      return "principal moments violate the triangle inequality";
    return nullptr;
  }

  static Scalar defaultValidityTolerance() {
    const Scalar rounding = Scalar(100) * Eigen::NumTraits<Scalar>::epsilon();
    return rounding > Scalar(1e-9) ? rounding : Scalar(1e-9);
  }

  template <typename NewScalar>
  RigidBodyInertia<NewScalar> cast() const {
    return RigidBodyInertia<NewScalar>(NewScalar(mass_), com_.template cast<NewScalar>(),
                                       inertia_com_.template cast<NewScalar>());
  }

 private:
  Scalar mass_;
  Vector3<Scalar> com_;
  Matrix3<Scalar> inertia_com_;
  Matrix3<Scalar> inertia_origin_;  // I_c + m([c]×)ᵀ[c]×, derived from the three above

  static Matrix3<Scalar> parallelAxis(const Scalar& mass, const Vector3<Scalar>& com, const Matrix3<Scalar>& inertia_com) {
    const Matrix3<Scalar> c = skew(com);
    return inertia_com - mass * c * c;
  }
};

}  // namespace vereshchagin
