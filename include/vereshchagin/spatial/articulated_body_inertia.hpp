#pragma once
// Articulated-body inertia: the symmetric 6×6 apparent inertia of a body with the subtree it carries
// (Featherstone, RBDA §7.2). Unlike a rigid-body inertia it has no mass/centre-of-mass form, so it is
// stored as the matrix itself, [linear; angular] order, operating on motion and returning force.

#include <cassert>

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
  /// I_A = [M', K; Kᵀ, J' + PH' − H'ᵀP − PM'P] with K = H' − M'P.
  /// The bottom-right block is written as J' + Z + Zᵀ with Z = P (H' − ½ M'P), because PM'P is
  /// symmetric and (PH')ᵀ = −H'ᵀP: two skew products instead of four, and symmetry by construction.
  ArticulatedBodyInertia transformed(const Transform<Scalar>& x_ab) const {
    // Plain loops over 3×3 arrays: fewer instructions than dense block products or the same formulas
    // as Eigen expressions (callgrind).
    const Matrix3<Scalar>& r = x_ab.rotation();
    Scalar m[3][3], h[3][3], j[3][3];
    rotateBlock(r, 0, 0, m, true);
    rotateBlock(r, 0, 3, h, false);
    rotateBlock(r, 3, 3, j, true);
    ArticulatedBodyInertia rotated;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        rotated.matrix_(a, b) = m[a][b];
        rotated.matrix_(a, 3 + b) = rotated.matrix_(3 + b, a) = h[a][b];
        rotated.matrix_(3 + a, 3 + b) = j[a][b];
      }
    ArticulatedBodyInertia out;
    out.addTranslated(rotated, x_ab.translation());
    return out;
  }

  /// Adds `child` moved by the translation p (frames with the same axes, B's origin at p in A): ABA's
  /// inward step hands I^a of a joint to its parent this way, its frames having the root's axes
  /// (algorithms/aba.hpp). The hottest operation of ABA and the solver (once per joint per call): the
  /// whole child is added as packets, then only the blocks the translation changes are corrected,
  /// H by −M P and J by Z + Zᵀ (see transformed), with no 6×6 temporary. `child` must be another
  /// inertia than this one (it is read after the sum has begun: reading it all first costs ≈ 7
  /// instructions per joint).
  void addTranslated(const ArticulatedBodyInertia& child, const Vector3<Scalar>& p) {
    assert(&child != this && "ArticulatedBodyInertia::addTranslated: the child must be another inertia");
    matrix_ += child.matrix_;
    const Matrix6<Scalar>& in = child.matrix_;
    Scalar t[3][3];  // T = M P, column k of P being p × e_k
    for (int a = 0; a < 3; ++a) {
      t[a][0] = in(a, 1) * p[2] - in(a, 2) * p[1];
      t[a][1] = in(a, 2) * p[0] - in(a, 0) * p[2];
      t[a][2] = in(a, 0) * p[1] - in(a, 1) * p[0];
    }
    Scalar z[3][3];
    for (int b = 0; b < 3; ++b) {
      Scalar w[3];
      for (int a = 0; a < 3; ++a) {
        matrix_(a, 3 + b) -= t[a][b];
        matrix_(3 + b, a) -= t[a][b];
        w[a] = in(a, 3 + b) - Scalar(0.5) * t[a][b];
      }
      z[0][b] = p[1] * w[2] - p[2] * w[1];  // column b of P W = p × w
      z[1][b] = p[2] * w[0] - p[0] * w[2];
      z[2][b] = p[0] * w[1] - p[1] * w[0];
    }
    for (int a = 0; a < 3; ++a) {
      matrix_(3 + a, 3 + a) += Scalar(2) * z[a][a];
      for (int b = a + 1; b < 3; ++b) {
        const Scalar zz = z[a][b] + z[b][a];
        matrix_(3 + a, 3 + b) += zz;
        matrix_(3 + b, 3 + a) += zz;
      }
    }
  }

  template <typename NewScalar>
  ArticulatedBodyInertia<NewScalar> cast() const {
    return ArticulatedBodyInertia<NewScalar>(matrix_.template cast<NewScalar>());
  }

 private:
  // out = R B Rᵀ for the 3×3 block B of the matrix at (row, col); only the upper triangle (mirrored)
  // when B is symmetric.
  void rotateBlock(const Matrix3<Scalar>& r, int row, int col, Scalar (&out)[3][3], bool symmetric) const {
    Scalar rb[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        rb[a][b] = r(a, 0) * matrix_(row, col + b) + r(a, 1) * matrix_(row + 1, col + b) + r(a, 2) * matrix_(row + 2, col + b);
    for (int a = 0; a < 3; ++a)
      for (int b = symmetric ? a : 0; b < 3; ++b) {
        out[a][b] = rb[a][0] * r(b, 0) + rb[a][1] * r(b, 1) + rb[a][2] * r(b, 2);
        if (symmetric) out[b][a] = out[a][b];
      }
  }

  Matrix6<Scalar> matrix_;
};

}  // namespace vereshchagin
