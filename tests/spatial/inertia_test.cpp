// Rigid-body and articulated-body inertias against their 6×6 forms and congruences, for double and
// float, and the physical-validity check.

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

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
class InertiaTest : public ::testing::Test {
 protected:
  static constexpr double tol = tolerance<Scalar>();
};
TYPED_TEST_SUITE(InertiaTest, test::FloatingScalars, test::ScalarName);

template <typename S>
Matrix6<S> referenceMatrix(const RigidBodyInertia<S>& i) {
  return test::ref::spatialInertia<S>(i.mass(), i.com(), i.inertiaAboutCom());
}

/// X_BA as a 6×6 matrix, built from the pose of X_AB (R_BA = R_ABᵀ, p_BA = −R_ABᵀ p_AB).
template <typename S>
Matrix6<S> inverseMotionMatrix(const Transform<S>& x_ab) {
  const Matrix3<S> r_ba = x_ab.rotation().transpose();
  return test::ref::motionTransform<S>(r_ba, Vector3<S>(-(r_ba * x_ab.translation())));
}

TYPED_TEST(InertiaTest, RigidBodyMatrixMatchesIndependentFormulas) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(31);
  for (int t = 0; t < kTrials; ++t) {
    const RigidBodyInertia<S> body = test::randomRigidBodyInertia<S>(rng);
    const Matrix6<S> expected = referenceMatrix(body);
    EXPECT_MATRIX_NEAR(expected, test::ref::fromFeatherstoneOrder<S>(test::ref::featherstoneMcI<S>(
                                     body.mass(), body.com(), body.inertiaAboutCom())),
                       tol);
    EXPECT_MATRIX_NEAR(body.matrix(), expected, tol);
    EXPECT_MATRIX_NEAR(body.matrix(), body.matrix().transpose().eval(), tol);
    EXPECT_MATRIX_NEAR(body.inertiaAboutOrigin(),
                       test::ref::parallelAxis<S>(body.mass(), body.com(), body.inertiaAboutCom()), tol);
    const Matrix3<S> bottom_right = body.matrix().template bottomRightCorner<3, 3>();
    EXPECT_MATRIX_NEAR(bottom_right, body.inertiaAboutOrigin(), tol);
    // Positive definite.
    EXPECT_EQ(Eigen::LLT<Matrix6<S>>(body.matrix()).info(), Eigen::Success);
  }
}

TYPED_TEST(InertiaTest, RigidBodyTimesMotionIsMomentum) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(32);
  for (int t = 0; t < kTrials; ++t) {
    const RigidBodyInertia<S> body = test::randomRigidBodyInertia<S>(rng);
    const Motion<S> v = test::randomMotion<S>(rng, 2.0);
    const Force<S> h = body * v;
    EXPECT_MATRIX_NEAR(h.toVector(), (referenceMatrix(body) * v.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR(h.toVector(), (body.matrix() * v.toVector()).eval(), tol);
    // Physical form: p = m v_c with v_c = v + ω × c the centre-of-mass velocity; L_O = I_c ω + c × p.
    const Vector3<S> v_com = v.linear() + v.angular().cross(body.com());
    const Vector3<S> momentum = body.mass() * v_com;
    EXPECT_MATRIX_NEAR(h.linear(), momentum, tol);
    EXPECT_MATRIX_NEAR(h.angular(), (body.inertiaAboutCom() * v.angular() + body.com().cross(momentum)).eval(), tol);
    // Kinetic energy ½ vᵀ I v = ½ m |v_c|² + ½ ωᵀ I_c ω.
    const double energy = 0.5 * double(dot(v, h));
    const double expected_energy =
        0.5 * double(body.mass() * v_com.squaredNorm() + v.angular().dot(body.inertiaAboutCom() * v.angular()));
    EXPECT_SCALAR_NEAR(energy, expected_energy, tol);
    // The bias force v ×* (I v) against its 6×6 form.
    EXPECT_MATRIX_NEAR(crossDual(v, body * v).toVector(),
                       (forceCrossMatrix(v) * body.matrix() * v.toVector()).eval(), tol);
  }
}

TYPED_TEST(InertiaTest, RigidBodyTransformedIsTheCongruence) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(33);
  for (int t = 0; t < kTrials; ++t) {
    const RigidBodyInertia<S> i_b = test::randomRigidBodyInertia<S>(rng);
    const Transform<S> x_ab = test::randomTransform<S>(rng, 2.0);
    const Matrix6<S> xf_ab = test::ref::forceTransform<S>(x_ab.rotation(), x_ab.translation());
    const Matrix3<S> r_ba = x_ab.rotation().transpose();
    const Vector3<S> p_ba = -(r_ba * x_ab.translation());
    const Matrix6<S> xm_ba = inverseMotionMatrix(x_ab);
    const RigidBodyInertia<S> i_a = i_b.transformed(x_ab);
    // I_A = X*_AB I_B X_BA
    EXPECT_MATRIX_NEAR(i_a.matrix(), (xf_ab * referenceMatrix(i_b) * xm_ba).eval(), tol);
    // Mass unchanged; com is a point; I_c only rotates.
    EXPECT_EQ(i_a.mass(), i_b.mass());
    EXPECT_MATRIX_NEAR(i_a.com(), (x_ab.rotation() * i_b.com() + x_ab.translation()).eval(), tol);
    // Back again: I_B = X*_BA I_A X_AB.
    const Matrix6<S> xf_ba = test::ref::forceTransform<S>(r_ba, p_ba);
    const Matrix6<S> xm_ab = test::ref::motionTransform<S>(x_ab.rotation(), x_ab.translation());
    EXPECT_MATRIX_NEAR(referenceMatrix(i_b), (xf_ba * i_a.matrix() * xm_ab).eval(), tol);
    EXPECT_MATRIX_NEAR(i_a.transformed(x_ab.inverse()).matrix(), i_b.matrix(), tol);
    // Momentum is covariant: (I_A)(X_AB v_B) = X*_AB (I_B v_B).
    const Motion<S> v_b = test::randomMotion<S>(rng);
    EXPECT_MATRIX_NEAR((i_a * (x_ab * v_b)).toVector(), (x_ab * (i_b * v_b)).toVector(), tol);
  }
}

TYPED_TEST(InertiaTest, RigidBodySumIsTheMatrixSum) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(34);
  for (int t = 0; t < kTrials; ++t) {
    const RigidBodyInertia<S> a = test::randomRigidBodyInertia<S>(rng);
    const RigidBodyInertia<S> b = test::randomRigidBodyInertia<S>(rng);
    const RigidBodyInertia<S> sum = a + b;
    EXPECT_MATRIX_NEAR(sum.matrix(), (referenceMatrix(a) + referenceMatrix(b)).eval(), tol);
    EXPECT_SCALAR_NEAR(sum.mass(), a.mass() + b.mass(), tol);
    EXPECT_MATRIX_NEAR(sum.com(), ((a.mass() * a.com() + b.mass() * b.com()) / (a.mass() + b.mass())).eval(), tol);
    // (An explicit tolerance fitting the scalar; the default is tested in
    // PhysicalValidityDefaultTolerance below.)
    EXPECT_TRUE(sum.isPhysicallyValid(S(100) * Eigen::NumTraits<S>::epsilon())) << sum.whyNotPhysicallyValid();
    RigidBodyInertia<S> acc = a;
    acc += b;
    EXPECT_MATRIX_NEAR(acc.matrix(), sum.matrix(), tol);

    // A massless body with rotational inertia only (e.g. a rotor's contribution), either side.
    const Matrix3<S> rotor = (rng.symmetricPositiveDefinite(3, 0.01, 0.1)).cast<S>();
    const RigidBodyInertia<S> massless(S(0), rng.vector3().cast<S>(), rotor);
    Matrix6<S> massless_matrix = Matrix6<S>::Zero();
    massless_matrix.template bottomRightCorner<3, 3>() = rotor;
    EXPECT_MATRIX_NEAR(massless.matrix(), massless_matrix, tol);
    EXPECT_MATRIX_NEAR((a + massless).matrix(), (referenceMatrix(a) + massless_matrix).eval(), tol);
    EXPECT_MATRIX_NEAR((massless + a).matrix(), (massless_matrix + referenceMatrix(a)).eval(), tol);
    EXPECT_MATRIX_NEAR((a + massless).com(), a.com(), tol);
    // Massless plus massless: no centre of mass, the rotational inertias add.
    const RigidBodyInertia<S> massless2(S(0), rng.vector3().cast<S>(), Matrix3<S>(S(2) * rotor));
    const RigidBodyInertia<S> both = massless + massless2;
    EXPECT_EQ(both.mass(), S(0));
    EXPECT_TRUE(both.com().allFinite());
    EXPECT_MATRIX_NEAR(both.matrix(), (massless.matrix() + massless2.matrix()).eval(), tol);
    EXPECT_MATRIX_NEAR(both.inertiaAboutCom(), Matrix3<S>(S(3) * rotor), tol);
    // Zero is the neutral element.
    EXPECT_MATRIX_NEAR((a + RigidBodyInertia<S>::Zero()).matrix(), a.matrix(), tol);
    EXPECT_MATRIX_NEAR(RigidBodyInertia<S>().matrix(), Matrix6<S>::Zero(), 0.0);
    // Adding in another frame commutes with transforming.
    const Transform<S> x = test::randomTransform<S>(rng);
    EXPECT_MATRIX_NEAR((a + b).transformed(x).matrix(), (a.transformed(x) + b.transformed(x)).matrix(), tol);
  }
}

TYPED_TEST(InertiaTest, CastKeepsTheBody) {
  using S = TypeParam;
  Random rng(35);
  const RigidBodyInertia<S> body = test::randomRigidBodyInertia<S>(rng);
  const RigidBodyInertia<double> d = body.template cast<double>();
  EXPECT_EQ(d.mass(), double(body.mass()));
  EXPECT_MATRIX_NEAR(d.com(), body.com(), 0.0);
  EXPECT_MATRIX_NEAR(d.inertiaAboutCom(), body.inertiaAboutCom(), 0.0);
}

// ---- Articulated-body inertia -------------------------------------------------------------------

TYPED_TEST(InertiaTest, ArticulatedFromRigidAndArithmetic) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(36);
  EXPECT_EQ(ArticulatedBodyInertia<S>().matrix(), Matrix6<S>::Zero());
  EXPECT_EQ(ArticulatedBodyInertia<S>::Zero().matrix(), Matrix6<S>::Zero());
  for (int t = 0; t < kTrials; ++t) {
    const RigidBodyInertia<S> body = test::randomRigidBodyInertia<S>(rng);
    const ArticulatedBodyInertia<S> from_body(body);
    EXPECT_MATRIX_NEAR(from_body.matrix(), referenceMatrix(body), tol);

    const ArticulatedBodyInertia<S> a = test::randomArticulatedBodyInertia<S>(rng);
    const ArticulatedBodyInertia<S> b = test::randomArticulatedBodyInertia<S>(rng);
    EXPECT_MATRIX_NEAR((a + b).matrix(), (a.matrix() + b.matrix()).eval(), tol);
    EXPECT_MATRIX_NEAR((a - b).matrix(), (a.matrix() - b.matrix()).eval(), tol);
    ArticulatedBodyInertia<S> acc = a;
    acc += b;
    EXPECT_MATRIX_NEAR(acc.matrix(), (a.matrix() + b.matrix()).eval(), tol);
    acc += body;
    EXPECT_MATRIX_NEAR(acc.matrix(), (a.matrix() + b.matrix() + referenceMatrix(body)).eval(), tol);
    ArticulatedBodyInertia<S> edited = a;
    edited.matrix()(0, 5) = S(7);
    EXPECT_EQ(edited.matrix()(0, 5), S(7));

    const Motion<S> v = test::randomMotion<S>(rng);
    EXPECT_MATRIX_NEAR((a * v).toVector(), (a.matrix() * v.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR((from_body * v).toVector(), (body * v).toVector(), tol);
    EXPECT_MATRIX_NEAR(a.template cast<double>().matrix(), a.matrix(), 0.0);
  }
}

TYPED_TEST(InertiaTest, ArticulatedTransformedIsTheCongruence) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(37);
  for (int t = 0; t < kTrials; ++t) {
    const ArticulatedBodyInertia<S> i_b = test::randomArticulatedBodyInertia<S>(rng);
    const Transform<S> x_ab = test::randomTransform<S>(rng, 2.0);
    const Matrix6<S> xf_ab = test::ref::forceTransform<S>(x_ab.rotation(), x_ab.translation());
    const Matrix6<S> xm_ba = inverseMotionMatrix(x_ab);
    const Matrix6<S> expected = xf_ab * i_b.matrix() * xm_ba;
    const ArticulatedBodyInertia<S> i_a = i_b.transformed(x_ab);
    EXPECT_MATRIX_NEAR(i_a.matrix(), expected, tol);
    EXPECT_MATRIX_NEAR(i_a.matrix(), i_a.matrix().transpose().eval(), tol);
    // Same as the rigid-body transform on a rigid body.
    const RigidBodyInertia<S> body = test::randomRigidBodyInertia<S>(rng);
    EXPECT_MATRIX_NEAR(ArticulatedBodyInertia<S>(body).transformed(x_ab).matrix(), body.transformed(x_ab).matrix(),
                       tol);
    // Round trip and covariance of I a.
    EXPECT_MATRIX_NEAR(i_a.transformed(x_ab.inverse()).matrix(), i_b.matrix(), tol);
    const Motion<S> a_b = test::randomMotion<S>(rng);
    EXPECT_MATRIX_NEAR((i_a * (x_ab * a_b)).toVector(), (x_ab * (i_b * a_b)).toVector(), tol);
  }
}

// ABA's inward step adds a child's inertia to its parent's through addTranslated: the sum with the
// translation-only congruence (and transformed, with the rotation, is built on it).
TYPED_TEST(InertiaTest, ArticulatedAddTranslatedIsTheSumWithTheTranslatedChild) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(41);
  for (int t = 0; t < kTrials; ++t) {
    const ArticulatedBodyInertia<S> parent = test::randomArticulatedBodyInertia<S>(rng);
    const ArticulatedBodyInertia<S> child = test::randomArticulatedBodyInertia<S>(rng);
    const Vector3<S> p = test::randomTransform<S>(rng, 2.0).translation();
    const Transform<S> x_ab(Matrix3<S>::Identity(), p);
    const Matrix6<S> moved = test::ref::forceTransform<S>(x_ab.rotation(), p) * child.matrix() * inverseMotionMatrix(x_ab);
    ArticulatedBodyInertia<S> sum = parent;
    sum.addTranslated(child, p);
    EXPECT_MATRIX_NEAR(sum.matrix(), (parent.matrix() + moved).eval(), tol);
    EXPECT_MATRIX_NEAR(sum.matrix(), sum.matrix().transpose().eval(), tol);
  }
}

// ---- Physical validity -------------------------------------------------------------------------

template <typename Scalar>
class PhysicalValidityDefaultTolerance : public ::testing::Test {};
TYPED_TEST_SUITE(PhysicalValidityDefaultTolerance, test::FloatingScalars, test::ScalarName);

// The default tolerance must fit the scalar: with a fixed 1e-9, float rounding in the library's own
// sums and transforms was reported as "rotational inertia is not symmetric" (seed 34: 56 of 100 sums
// and 98 of 100 transforms of valid float bodies rejected).
TYPED_TEST(PhysicalValidityDefaultTolerance, AcceptsResultsOfTheLibrarysOwnOperations) {
  using S = TypeParam;
  Random rng(34);
  int rejected = 0;
  const char* reason = nullptr;
  for (int t = 0; t < 100; ++t) {
    const RigidBodyInertia<S> a = test::randomRigidBodyInertia<S>(rng);
    const RigidBodyInertia<S> b = test::randomRigidBodyInertia<S>(rng);
    const Transform<S> x = test::randomTransform<S>(rng);
    for (const RigidBodyInertia<S>& body : {a, a + b, a.transformed(x)}) {
      if (!body.isPhysicallyValid()) {
        ++rejected;
        reason = body.whyNotPhysicallyValid();
      }
    }
  }
  EXPECT_EQ(rejected, 0) << "valid bodies rejected with the default tolerance, last reason: "
                         << (reason ? reason : "");
}

// The remaining validity tests use double (the check is a set-up-time check on loaded data).

RigidBodyInertia<double> box(double m, double a, double b, double c, const Eigen::Vector3d& com) {
  const Eigen::Vector3d d(m / 12.0 * (b * b + c * c), m / 12.0 * (a * a + c * c), m / 12.0 * (a * a + b * b));
  return RigidBodyInertia<double>(m, com, d.asDiagonal());
}

TEST(PhysicalValidity, AcceptsRealBodies) {
  // A box 0.3 × 0.2 × 0.1 m of 2 kg.
  const RigidBodyInertia<double> b = box(2.0, 0.3, 0.2, 0.1, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_TRUE(b.isPhysicallyValid()) << b.whyNotPhysicallyValid();
  EXPECT_EQ(b.whyNotPhysicallyValid(), nullptr);
  // A flat plate (limit of the triangle inequality: I_zz = I_xx + I_yy).
  EXPECT_TRUE(box(1.0, 0.4, 0.3, 0.0, Eigen::Vector3d::Zero()).isPhysicallyValid());
  // A solid cylinder r = 0.05, h = 0.4, 1.5 kg, axis z.
  {
    const double m = 1.5, r = 0.05, h = 0.4;
    const double ixx = m * (3 * r * r + h * h) / 12.0, izz = m * r * r / 2.0;
    const RigidBodyInertia<double> cyl(m, Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(ixx, ixx, izz).asDiagonal());
    EXPECT_TRUE(cyl.isPhysicallyValid()) << cyl.whyNotPhysicallyValid();
  }
  // A solid sphere r = 0.1, 3 kg.
  {
    const double i = 0.4 * 3.0 * 0.01;
    const RigidBodyInertia<double> sphere(3.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(i, i, i).asDiagonal());
    EXPECT_TRUE(sphere.isPhysicallyValid()) << sphere.whyNotPhysicallyValid();
  }
  // A thin rod 1 m, 1 kg, along x, radius 0.1 mm: I_xx = m r²/2 = 5e-9, tiny but real.
  {
    const double it = 1.0 / 12.0, ia = 0.5 * 1e-8;
    const RigidBodyInertia<double> rod(1.0, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(ia, it, it).asDiagonal());
    EXPECT_TRUE(rod.isPhysicallyValid()) << rod.whyNotPhysicallyValid();
  }
  // Rotated bodies (full inertia tensors with products of inertia), and random ones.
  Random rng(38);
  for (int t = 0; t < 20; ++t) {
    const RigidBodyInertia<double> rotated =
        box(2.0, 0.3, 0.2, 0.1, Eigen::Vector3d::Zero()).transformed(test::randomTransform<double>(rng));
    EXPECT_TRUE(rotated.isPhysicallyValid()) << rotated.whyNotPhysicallyValid();
    const RigidBodyInertia<double> random = test::randomRigidBodyInertia<double>(rng);
    EXPECT_TRUE(random.isPhysicallyValid()) << random.whyNotPhysicallyValid();
  }
  // Published data rounded to a few digits: a sphere-like inertia with a 1e-12 asymmetry is accepted.
  Eigen::Matrix3d nearly = Eigen::Matrix3d::Identity() * 0.01;
  nearly(0, 1) = 1e-14;
  EXPECT_TRUE(RigidBodyInertia<double>(1.0, Eigen::Vector3d::Zero(), nearly).isPhysicallyValid());
  // float: the same box.
  EXPECT_TRUE(b.cast<float>().isPhysicallyValid()) << b.cast<float>().whyNotPhysicallyValid();
}

void expectReason(const RigidBodyInertia<double>& body, const char* reason) {
  EXPECT_FALSE(body.isPhysicallyValid());
  const char* why = body.whyNotPhysicallyValid();
  ASSERT_NE(why, nullptr);
  EXPECT_STREQ(why, reason);
}

TEST(PhysicalValidity, RejectsWithTheDocumentedReason) {
  const Eigen::Vector3d c(0.1, 0.0, -0.1);
  const Eigen::Matrix3d good = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  expectReason(RigidBodyInertia<double>(-1.0, c, good), "mass is not positive");
  expectReason(RigidBodyInertia<double>(0.0, c, good), "mass is not positive");
  expectReason(RigidBodyInertia<double>(), "mass is not positive");

  expectReason(RigidBodyInertia<double>(1.0, c, Eigen::Vector3d(-0.02, 0.03, 0.04).asDiagonal()),
               "rotational inertia is not positive definite");
  expectReason(RigidBodyInertia<double>(1.0, c, Eigen::Vector3d(0.0, 0.03, 0.03).asDiagonal()),
               "rotational inertia is not positive definite");
  Eigen::Matrix3d indefinite;  // symmetric, positive diagonal, eigenvalues −1, 1, 3
  indefinite << 1, 2, 0,
                2, 1, 0,
                0, 0, 1;
  expectReason(RigidBodyInertia<double>(1.0, c, indefinite), "rotational inertia is not positive definite");
  expectReason(RigidBodyInertia<double>(1.0, c, Eigen::Matrix3d::Zero()), "rotational inertia is not positive definite");

  expectReason(RigidBodyInertia<double>(1.0, c, Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal()),
               "principal moments violate the triangle inequality");
  expectReason(RigidBodyInertia<double>(1.0, c, Eigen::Vector3d(1.0, 1.0, 2.0 + 1e-6).asDiagonal()),
               "principal moments violate the triangle inequality");
  // The triangle check is on principal moments: the same violating body, rotated.
  Random rng(39);
  const Eigen::Matrix3d r = rng.rotation();
  const Eigen::Matrix3d rotated = r * Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal() * r.transpose();
  expectReason(RigidBodyInertia<double>(1.0, c, Eigen::Matrix3d(0.5 * (rotated + rotated.transpose()))),
               "principal moments violate the triangle inequality");
  // Exactly on the boundary is accepted (a flat plate); a relative tolerance accepts rounding.
  EXPECT_TRUE(RigidBodyInertia<double>(1.0, c, Eigen::Vector3d(1.0, 1.0, 2.0).asDiagonal()).isPhysicallyValid());
  EXPECT_TRUE(RigidBodyInertia<double>(1.0, c, Eigen::Vector3d(1.0, 1.0, 2.0 + 1e-6).asDiagonal())
                  .isPhysicallyValid(1e-5));

  Eigen::Matrix3d asymmetric = good;
  asymmetric(0, 1) = 0.001;
  asymmetric(1, 0) = 0.002;
  expectReason(RigidBodyInertia<double>(1.0, c, asymmetric), "rotational inertia is not symmetric");

  expectReason(RigidBodyInertia<double>(nan, c, good), "non-finite value");
  expectReason(RigidBodyInertia<double>(inf, c, good), "non-finite value");
  expectReason(RigidBodyInertia<double>(-inf, c, good), "non-finite value");
  expectReason(RigidBodyInertia<double>(1.0, Eigen::Vector3d(0.0, nan, 0.0), good), "non-finite value");
  expectReason(RigidBodyInertia<double>(1.0, Eigen::Vector3d(inf, 0.0, 0.0), good), "non-finite value");
  Eigen::Matrix3d bad = good;
  bad(2, 2) = nan;
  expectReason(RigidBodyInertia<double>(1.0, c, bad), "non-finite value");
  bad = good;
  bad(1, 2) = bad(2, 1) = inf;
  expectReason(RigidBodyInertia<double>(1.0, c, bad), "non-finite value");
  // float too.
  EXPECT_STREQ(RigidBodyInertia<float>(-1.0f, c.cast<float>(), good.cast<float>()).whyNotPhysicallyValid(),
               "mass is not positive");
  EXPECT_STREQ(RigidBodyInertia<float>(1.0f, c.cast<float>(), Eigen::Vector3f(1.0f, 1.0f, 3.0f).asDiagonal())
                   .whyNotPhysicallyValid(),
               "principal moments violate the triangle inequality");
}

}  // namespace
}  // namespace vereshchagin
