// Plücker transforms against 6×6 matrices built independently from the pose (R_AB, p_AB), their
// identities (inverse, composition, X* = X⁻ᵀ, power invariance), the physical meaning of the
// coordinates (point velocities, moments of forces), and the worked example of docs/conventions.md.

#include <cmath>

#include <gtest/gtest.h>

#include "reference_formulas.hpp"
#include "support/matrix_compare.hpp"
#include "support/random_spatial.hpp"
#include "support/scalar_types.hpp"
#include "vereshchagin/spatial/spatial.hpp"

namespace vereshchagin {
namespace {

using test::Random;
using test::tolerance;

constexpr int kTrials = 25;

template <typename Scalar>
class TransformTest : public ::testing::Test {
 protected:
  static constexpr double tol = tolerance<Scalar>();
};
TYPED_TEST_SUITE(TransformTest, test::FloatingScalars, test::ScalarName);

TYPED_TEST(TransformTest, ConstructionAndAccessors) {
  using S = TypeParam;
  Random rng(21);
  const Matrix3<S> r = rng.rotation().cast<S>();
  const Vector3<S> p = rng.vector3().cast<S>();
  const Transform<S> x(r, p);
  EXPECT_EQ(x.rotation(), r);
  EXPECT_EQ(x.translation(), p);
  EXPECT_EQ(Transform<S>().rotation(), Matrix3<S>::Identity());
  EXPECT_EQ(Transform<S>().translation(), Vector3<S>::Zero());
  EXPECT_EQ(Transform<S>::Identity().motionMatrix(), Matrix6<S>::Identity());
  EXPECT_EQ(Transform<S>::Identity().forceMatrix(), Matrix6<S>::Identity());
  EXPECT_EQ(Transform<S>::fromRotation(r).rotation(), r);
  EXPECT_EQ(Transform<S>::fromRotation(r).translation(), Vector3<S>::Zero());
  EXPECT_EQ(Transform<S>::fromTranslation(p).rotation(), Matrix3<S>::Identity());
  EXPECT_EQ(Transform<S>::fromTranslation(p).translation(), p);
  Transform<S> y;
  y.rotation() = r;
  y.translation() = p;
  EXPECT_TRUE(y.isApprox(x));
  EXPECT_MATRIX_NEAR(x.template cast<double>().motionMatrix(), x.motionMatrix(), this->tol);
}

TYPED_TEST(TransformTest, MatricesMatchIndependentFormulas) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(22);
  for (int t = 0; t < kTrials; ++t) {
    const Transform<S> x = test::randomTransform<S>(rng, 2.0);
    const Matrix6<S> expected = test::ref::motionTransform<S>(x.rotation(), x.translation());
    EXPECT_MATRIX_NEAR(expected, test::ref::motionTransformViaFeatherstone<S>(x.rotation(), x.translation()), tol);
    EXPECT_MATRIX_NEAR(x.motionMatrix(), expected, tol);
    EXPECT_MATRIX_NEAR(x.forceMatrix(), test::ref::forceTransform<S>(x.rotation(), x.translation()), tol);
    // X* = X⁻ᵀ
    const Matrix6<S> inv_t = expected.inverse().transpose();
    EXPECT_MATRIX_NEAR(x.forceMatrix(), inv_t, tol);
  }
}

TYPED_TEST(TransformTest, ActionOnMotionAndForceMatchesMatrices) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(23);
  for (int t = 0; t < kTrials; ++t) {
    const Transform<S> x_ab = test::randomTransform<S>(rng, 2.0);
    const Motion<S> v_b = test::randomMotion<S>(rng);
    const Force<S> f_b = test::randomForce<S>(rng);
    const Matrix6<S> xm = test::ref::motionTransform<S>(x_ab.rotation(), x_ab.translation());
    const Matrix6<S> xf = test::ref::forceTransform<S>(x_ab.rotation(), x_ab.translation());
    EXPECT_MATRIX_NEAR((x_ab * v_b).toVector(), (xm * v_b.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR((x_ab * f_b).toVector(), (xf * f_b.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR((x_ab * v_b).toVector(), (x_ab.motionMatrix() * v_b.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR((x_ab * f_b).toVector(), (x_ab.forceMatrix() * f_b.toVector()).eval(), tol);

    // applyInverse against the inverse matrices, and against the documented transposes.
    const Motion<S> v_a = test::randomMotion<S>(rng);
    const Force<S> f_a = test::randomForce<S>(rng);
    const Matrix6<S> xm_inv = xm.inverse(), xf_inv = xf.inverse();
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(v_a).toVector(), (xm_inv * v_a.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(f_a).toVector(), (xf_inv * f_a.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(v_a).toVector(), (xf.transpose() * v_a.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(f_a).toVector(), (xm.transpose() * f_a.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(v_a).toVector(), (x_ab.inverse() * v_a).toVector(), tol);
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(f_a).toVector(), (x_ab.inverse() * f_a).toVector(), tol);
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(x_ab * v_b).toVector(), v_b.toVector(), tol);
    EXPECT_MATRIX_NEAR(x_ab.applyInverse(x_ab * f_b).toVector(), f_b.toVector(), tol);
  }
}

TYPED_TEST(TransformTest, InverseAndComposition) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(24);
  for (int t = 0; t < kTrials; ++t) {
    const Transform<S> x_ab = test::randomTransform<S>(rng, 2.0);
    const Transform<S> x_bc = test::randomTransform<S>(rng, 2.0);
    const Transform<S> x_ba = x_ab.inverse();
    // As a pose: R_BA = R_ABᵀ, p_BA = −R_ABᵀ p_AB.
    EXPECT_MATRIX_NEAR(x_ba.rotation(), x_ab.rotation().transpose().eval(), tol);
    EXPECT_MATRIX_NEAR(x_ba.translation(), (-(x_ab.rotation().transpose() * x_ab.translation())).eval(), tol);
    // X⁻¹ X = identity, as transforms and as 6×6 matrices (motion and force).
    EXPECT_TRUE((x_ba * x_ab).isApprox(Transform<S>::Identity(), S(tol)));
    EXPECT_TRUE((x_ab * x_ba).isApprox(Transform<S>::Identity(), S(tol)));
    EXPECT_MATRIX_NEAR((x_ba.motionMatrix() * x_ab.motionMatrix()).eval(), Matrix6<S>::Identity(), tol);
    EXPECT_MATRIX_NEAR((x_ba.forceMatrix() * x_ab.forceMatrix()).eval(), Matrix6<S>::Identity(), tol);
    EXPECT_MATRIX_NEAR(x_ba.motionMatrix(), x_ab.motionMatrix().inverse().eval(), tol);
    EXPECT_MATRIX_NEAR(x_ba.forceMatrix(), x_ab.forceMatrix().inverse().eval(), tol);
    // Inverse of the motion transform is the transpose of the force transform (and vice versa).
    EXPECT_MATRIX_NEAR(x_ba.motionMatrix(), x_ab.forceMatrix().transpose().eval(), tol);

    // Composition: X_AC = X_AB X_BC as poses and as 6×6 matrices.
    const Transform<S> x_ac = x_ab * x_bc;
    EXPECT_MATRIX_NEAR(x_ac.rotation(), (x_ab.rotation() * x_bc.rotation()).eval(), tol);
    EXPECT_MATRIX_NEAR(x_ac.translation(), (x_ab.translation() + x_ab.rotation() * x_bc.translation()).eval(), tol);
    EXPECT_MATRIX_NEAR(x_ac.motionMatrix(), (x_ab.motionMatrix() * x_bc.motionMatrix()).eval(), tol);
    EXPECT_MATRIX_NEAR(x_ac.forceMatrix(), (x_ab.forceMatrix() * x_bc.forceMatrix()).eval(), tol);
    const Motion<S> v_c = test::randomMotion<S>(rng);
    const Force<S> f_c = test::randomForce<S>(rng);
    EXPECT_MATRIX_NEAR((x_ac * v_c).toVector(), (x_ab * (x_bc * v_c)).toVector(), tol);
    EXPECT_MATRIX_NEAR((x_ac * f_c).toVector(), (x_ab * (x_bc * f_c)).toVector(), tol);
    // (X_AB X_BC)⁻¹ = X_CB X_BA
    EXPECT_TRUE(x_ac.inverse().isApprox(x_bc.inverse() * x_ba, S(tol)));
  }
}

TYPED_TEST(TransformTest, PowerIsInvariant) {
  using S = TypeParam;
  Random rng(25);
  for (int t = 0; t < kTrials; ++t) {
    const Transform<S> x_ab = test::randomTransform<S>(rng, 2.0);
    const Motion<S> v_b = test::randomMotion<S>(rng);
    const Force<S> f_b = test::randomForce<S>(rng);
    EXPECT_SCALAR_NEAR(dot(x_ab * v_b, x_ab * f_b), dot(v_b, f_b), this->tol);
    const Motion<S> v_a = test::randomMotion<S>(rng);
    const Force<S> f_a = test::randomForce<S>(rng);
    EXPECT_SCALAR_NEAR(dot(x_ab.applyInverse(v_a), x_ab.applyInverse(f_a)), dot(v_a, f_a), this->tol);
  }
}

TYPED_TEST(TransformTest, CrossProductsAreCovariant) {
  // X (v × m) = (X v) × (X m) and X* (v ×* f) = (X v) ×* (X* f).
  using S = TypeParam;
  Random rng(26);
  for (int t = 0; t < kTrials; ++t) {
    const Transform<S> x = test::randomTransform<S>(rng, 2.0);
    const Motion<S> v = test::randomMotion<S>(rng), m = test::randomMotion<S>(rng);
    const Force<S> f = test::randomForce<S>(rng);
    EXPECT_MATRIX_NEAR((x * v.cross(m)).toVector(), (x * v).cross(x * m).toVector(), this->tol);
    EXPECT_MATRIX_NEAR((x * crossDual(v, f)).toVector(), crossDual(x * v, x * f).toVector(), this->tol);
  }
}

TYPED_TEST(TransformTest, CoordinatesHaveTheirPhysicalMeaning) {
  // A twist (v_O, ω) in frame B gives every body point x the velocity v_O + ω × x (all in B). The
  // same point has coordinates R x + p in A, and its velocity there must be R (v_O + ω × x).
  // A wrench (f, n) in B is f applied at the point y with n = y × f; in A the moment about A's
  // origin of the same force at the same point is (R y + p) × (R f).
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(27);
  for (int t = 0; t < kTrials; ++t) {
    const Transform<S> x_ab = test::randomTransform<S>(rng, 2.0);
    const Matrix3<S>& r = x_ab.rotation();
    const Vector3<S>& p = x_ab.translation();
    const Motion<S> v_b = test::randomMotion<S>(rng);
    const Motion<S> v_a = x_ab * v_b;
    for (int k = 0; k < 3; ++k) {
      const Vector3<S> x_b = rng.vector3(-2.0, 2.0).cast<S>();
      const Vector3<S> x_a = r * x_b + p;
      const Vector3<S> velocity_b = v_b.linear() + v_b.angular().cross(x_b);
      const Vector3<S> velocity_a = v_a.linear() + v_a.angular().cross(x_a);
      EXPECT_MATRIX_NEAR(velocity_a, (r * velocity_b).eval(), tol);
    }
    const Vector3<S> force_b = rng.vector3().cast<S>();
    const Vector3<S> y_b = rng.vector3(-2.0, 2.0).cast<S>();
    const Force<S> f_b(force_b, y_b.cross(force_b));
    const Force<S> f_a = x_ab * f_b;
    EXPECT_MATRIX_NEAR(f_a.linear(), (r * force_b).eval(), tol);
    EXPECT_MATRIX_NEAR(f_a.angular(), Vector3<S>((r * y_b + p).cross(r * force_b)), tol);
  }
}

TYPED_TEST(TransformTest, IsApproxSeesRotationAndTranslation) {
  using S = TypeParam;
  Random rng(28);
  const Transform<S> x = test::randomTransform<S>(rng);
  Transform<S> y = x;
  EXPECT_TRUE(x.isApprox(y));
  y.translation()(0) += S(1e-2);
  EXPECT_FALSE(x.isApprox(y));
  y = x;
  y.rotation() = (y.rotation() * rotationZ(S(1e-2))).eval();
  EXPECT_FALSE(x.isApprox(y));
}

// ---- The worked example of docs/conventions.md ("Worked example") — keep the two in step. -----

TEST(DocsExample, TwistWrenchAndPowerInTwoFrames) {
  // Frame B is frame A rotated 90° about z, with its origin at (1, 0, 0.5) in A.
  const double kHalfPi = 1.5707963267948966;
  const Transform<double> x_ab(rotationZ(kHalfPi), Eigen::Vector3d(1.0, 0.0, 0.5));
  Eigen::Matrix3d r_expected;
  r_expected << 0, -1, 0,
                1, 0, 0,
                0, 0, 1;
  EXPECT_MATRIX_NEAR(x_ab.rotation(), r_expected, 1e-15);

  const Motion<double> v_b(Eigen::Vector3d(0.2, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 1.0));
  const Force<double> f_b(Eigen::Vector3d(0.0, 10.0, 0.0), Eigen::Vector3d(0.0, 0.0, 2.0));
  Vector6<double> v_a_expected, f_a_expected;
  v_a_expected << 0.0, -0.8, 0.0, 0.0, 0.0, 1.0;
  f_a_expected << -10.0, 0.0, 0.0, 0.0, -5.0, 2.0;

  const Motion<double> v_a = x_ab * v_b;
  const Force<double> f_a = x_ab * f_b;
  EXPECT_MATRIX_NEAR(v_a.toVector(), v_a_expected, 1e-14);
  EXPECT_MATRIX_NEAR(f_a.toVector(), f_a_expected, 1e-14);
  EXPECT_MATRIX_NEAR((x_ab.motionMatrix() * v_b.toVector()).eval(), v_a_expected, 1e-14);
  EXPECT_MATRIX_NEAR((x_ab.forceMatrix() * f_b.toVector()).eval(), f_a_expected, 1e-14);
  EXPECT_SCALAR_NEAR(dot(v_b, f_b), 2.0, 1e-14);
  EXPECT_SCALAR_NEAR(dot(v_a, f_a), 2.0, 1e-14);
  // The two one-liners printed in the document.
  EXPECT_MATRIX_NEAR((x_ab * Motion<double>({0.2, 0, 0}, {0, 0, 1})).toVector(), v_a_expected, 1e-14);
  EXPECT_MATRIX_NEAR((x_ab * Force<double>({0, 10, 0}, {0, 0, 2})).toVector(), f_a_expected, 1e-14);
  // The intermediate terms the document shows: R v, p × ω_A, R n, p × f_A.
  const Eigen::Vector3d p = x_ab.translation();
  EXPECT_MATRIX_NEAR((x_ab.rotation() * v_b.linear()).eval(), Eigen::Vector3d(0.0, 0.2, 0.0), 1e-15);
  EXPECT_MATRIX_NEAR(p.cross(v_a.angular()), Eigen::Vector3d(0.0, -1.0, 0.0), 1e-15);
  EXPECT_MATRIX_NEAR((x_ab.rotation() * f_b.angular()).eval(), Eigen::Vector3d(0.0, 0.0, 2.0), 1e-15);
  EXPECT_MATRIX_NEAR(p.cross(f_a.linear()), Eigen::Vector3d(0.0, -5.0, 0.0), 1e-14);
  // And back: X_BA = X_AB⁻¹.
  EXPECT_MATRIX_NEAR(x_ab.applyInverse(v_a).toVector(), v_b.toVector(), 1e-14);
  EXPECT_MATRIX_NEAR((x_ab.inverse() * f_a).toVector(), f_b.toVector(), 1e-14);
}

}  // namespace
}  // namespace vereshchagin
