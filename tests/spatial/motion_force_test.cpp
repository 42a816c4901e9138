// Motion and force vectors, their products, and the cross-product operators, each against an
// explicit 6×6 / 6-vector formula on random data (fixed seeds), for double and float.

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
class MotionForceTest : public ::testing::Test {
 protected:
  using S = Scalar;
  using V6 = Vector6<Scalar>;
  using V3 = Vector3<Scalar>;
  static constexpr double tol = tolerance<Scalar>();
  V6 randomVector6(Random& rng) { return rng.matrix<6, 1>().cast<Scalar>(); }
};
TYPED_TEST_SUITE(MotionForceTest, test::FloatingScalars, test::ScalarName);

TYPED_TEST(MotionForceTest, VectorRoundTripUsesLinearThenAngularOrder) {
  using S = TypeParam;
  Vector6<S> raw;
  raw << S(1), S(2), S(3), S(4), S(5), S(6);
  const Motion<S> m = Motion<S>::fromVector(raw);
  const Force<S> f = Force<S>::fromVector(raw);
  EXPECT_EQ(m.linear(), Vector3<S>(S(1), S(2), S(3)));
  EXPECT_EQ(m.angular(), Vector3<S>(S(4), S(5), S(6)));
  EXPECT_EQ(f.linear(), Vector3<S>(S(1), S(2), S(3)));
  EXPECT_EQ(f.angular(), Vector3<S>(S(4), S(5), S(6)));
  EXPECT_EQ(m.toVector(), raw);
  EXPECT_EQ(f.toVector(), raw);
  EXPECT_EQ(Motion<S>(Vector3<S>(S(1), S(2), S(3)), Vector3<S>(S(4), S(5), S(6))).toVector(), raw);

  EXPECT_EQ(Motion<S>().toVector(), Vector6<S>::Zero());
  EXPECT_EQ(Motion<S>::Zero().toVector(), Vector6<S>::Zero());
  EXPECT_EQ(Force<S>().toVector(), Vector6<S>::Zero());
  EXPECT_EQ(Force<S>::Zero().toVector(), Vector6<S>::Zero());

  Random rng(11);
  for (int t = 0; t < kTrials; ++t) {
    const Vector6<S> v = this->randomVector6(rng);
    EXPECT_EQ(Motion<S>::fromVector(v).toVector(), v);
    EXPECT_EQ(Force<S>::fromVector(v).toVector(), v);
    // fromVector accepts expressions (a segment of a longer vector, a column of a 6×m matrix).
    Eigen::Matrix<S, 8, 1> longer;
    longer << S(-1), v, S(-2);
    EXPECT_EQ(Motion<S>::fromVector(longer.template segment<6>(1)).toVector(), v);
    Matrix6X<S> columns(6, 2);
    columns << v, -v;
    EXPECT_EQ(Force<S>::fromVector(columns.col(1)).toVector(), -v);
  }
}

TYPED_TEST(MotionForceTest, MutableAccessorsWriteTheNamedHalf) {
  using S = TypeParam;
  Motion<S> m;
  m.linear() = Vector3<S>(S(1), S(2), S(3));
  m.angular()(2) = S(9);
  Vector6<S> expected;
  expected << S(1), S(2), S(3), S(0), S(0), S(9);
  EXPECT_EQ(m.toVector(), expected);
  Force<S> f;
  f.angular() = Vector3<S>(S(4), S(5), S(6));
  f.linear()(0) = S(7);
  expected << S(7), S(0), S(0), S(4), S(5), S(6);
  EXPECT_EQ(f.toVector(), expected);
}

TYPED_TEST(MotionForceTest, ArithmeticMatchesVectorArithmetic) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(12);
  for (int t = 0; t < kTrials; ++t) {
    const Vector6<S> a = this->randomVector6(rng), b = this->randomVector6(rng);
    const S s = S(rng.uniform(-3.0, 3.0));
    {
      const Motion<S> ma = Motion<S>::fromVector(a), mb = Motion<S>::fromVector(b);
      EXPECT_MATRIX_NEAR((ma + mb).toVector(), (a + b).eval(), tol);
      EXPECT_MATRIX_NEAR((ma - mb).toVector(), (a - b).eval(), tol);
      EXPECT_MATRIX_NEAR((-ma).toVector(), (-a).eval(), tol);
      EXPECT_MATRIX_NEAR((ma * s).toVector(), (a * s).eval(), tol);
      EXPECT_MATRIX_NEAR((s * ma).toVector(), (s * a).eval(), tol);
      Motion<S> acc = ma;
      acc += mb;
      EXPECT_MATRIX_NEAR(acc.toVector(), (a + b).eval(), tol);
      acc -= mb;
      acc -= mb;
      EXPECT_MATRIX_NEAR(acc.toVector(), (a - b).eval(), tol);
    }
    {
      const Force<S> fa = Force<S>::fromVector(a), fb = Force<S>::fromVector(b);
      EXPECT_MATRIX_NEAR((fa + fb).toVector(), (a + b).eval(), tol);
      EXPECT_MATRIX_NEAR((fa - fb).toVector(), (a - b).eval(), tol);
      EXPECT_MATRIX_NEAR((-fa).toVector(), (-a).eval(), tol);
      EXPECT_MATRIX_NEAR((fa * s).toVector(), (a * s).eval(), tol);
      EXPECT_MATRIX_NEAR((s * fa).toVector(), (s * a).eval(), tol);
      Force<S> acc = fa;
      acc += fb;
      EXPECT_MATRIX_NEAR(acc.toVector(), (a + b).eval(), tol);
      acc -= fb;
      acc -= fb;
      EXPECT_MATRIX_NEAR(acc.toVector(), (a - b).eval(), tol);
    }
  }
}

TYPED_TEST(MotionForceTest, DotIsThePowerPairing) {
  using S = TypeParam;
  // Hand example: v = (1, 2, 3 | 4, 5, 6), f = (−1, 0, 1 | 2, −2, 0.5): −1 + 3 + 8 − 10 + 3 = 3.
  Vector6<S> vv, ff;
  vv << S(1), S(2), S(3), S(4), S(5), S(6);
  ff << S(-1), S(0), S(1), S(2), S(-2), S(0.5);
  EXPECT_EQ(dot(Motion<S>::fromVector(vv), Force<S>::fromVector(ff)), S(3));
  EXPECT_EQ(dot(Force<S>::fromVector(ff), Motion<S>::fromVector(vv)), S(3));

  Random rng(13);
  for (int t = 0; t < kTrials; ++t) {
    const Vector6<S> a = this->randomVector6(rng), b = this->randomVector6(rng);
    const Motion<S> v = Motion<S>::fromVector(a);
    const Force<S> f = Force<S>::fromVector(b);
    EXPECT_SCALAR_NEAR(dot(v, f), a.dot(b), this->tol);
    EXPECT_SCALAR_NEAR(dot(f, v), a.dot(b), this->tol);
  }
}

TYPED_TEST(MotionForceTest, MotionCrossMatchesCrm) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(14);
  for (int t = 0; t < kTrials; ++t) {
    const Motion<S> v = test::randomMotion<S>(rng, 2.0);
    const Motion<S> m = test::randomMotion<S>(rng, 2.0);
    const Matrix6<S> crm = test::ref::crm<S>(v.linear(), v.angular());
    const Matrix6<S> crm_featherstone =
        test::ref::fromFeatherstoneOrder<S>(test::ref::featherstoneCrm<S>(v.angular(), v.linear()));
    EXPECT_MATRIX_NEAR(crm, crm_featherstone, tol);
    EXPECT_MATRIX_NEAR(motionCrossMatrix(v), crm, tol);
    EXPECT_MATRIX_NEAR(v.cross(m).toVector(), (crm * m.toVector()).eval(), tol);
    // Componentwise: (ω × m_v + v × m_ω | ω × m_ω).
    const Vector3<S> lin = v.angular().cross(m.linear()) + v.linear().cross(m.angular());
    const Vector3<S> ang = v.angular().cross(m.angular());
    EXPECT_MATRIX_NEAR(v.cross(m).toVector(), test::ref::stack<S>(lin, ang), tol);
    // crm(v) v = 0, and the product is antisymmetric.
    EXPECT_MATRIX_NEAR(v.cross(v).toVector(), Vector6<S>::Zero(), tol);
    EXPECT_MATRIX_NEAR((motionCrossMatrix(v) * v.toVector()).eval(), Vector6<S>::Zero(), tol);
    EXPECT_MATRIX_NEAR(v.cross(m).toVector(), (-m.cross(v)).toVector(), tol);
  }
}

TYPED_TEST(MotionForceTest, ForceCrossMatchesCrf) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(15);
  for (int t = 0; t < kTrials; ++t) {
    const Motion<S> v = test::randomMotion<S>(rng, 2.0);
    const Force<S> f = test::randomForce<S>(rng, 2.0);
    const Matrix6<S> minus_crm_t = -test::ref::crm<S>(v.linear(), v.angular()).transpose();
    const Matrix6<S> crf_featherstone =
        test::ref::fromFeatherstoneOrder<S>(test::ref::featherstoneCrf<S>(v.angular(), v.linear()));
    EXPECT_MATRIX_NEAR(forceCrossMatrix(v), minus_crm_t, tol);
    EXPECT_MATRIX_NEAR(forceCrossMatrix(v), crf_featherstone, tol);
    EXPECT_MATRIX_NEAR(forceCrossMatrix(v), (-motionCrossMatrix(v).transpose()).eval(), tol);
    EXPECT_MATRIX_NEAR(crossDual(v, f).toVector(), (forceCrossMatrix(v) * f.toVector()).eval(), tol);
    EXPECT_MATRIX_NEAR(crossDual(v, f).toVector(), (minus_crm_t * f.toVector()).eval(), tol);
    // Componentwise: (ω × f | ω × n + v × f).
    const Vector3<S> lin = v.angular().cross(f.linear());
    const Vector3<S> ang = v.angular().cross(f.angular()) + v.linear().cross(f.linear());
    EXPECT_MATRIX_NEAR(crossDual(v, f).toVector(), test::ref::stack<S>(lin, ang), tol);
  }
}

TYPED_TEST(MotionForceTest, CrossProductsAreDualUnderThePowerPairing) {
  // (v × m)·f = −m·(v ×* f): the defining property of ×* (power of a force in a moving frame).
  using S = TypeParam;
  Random rng(16);
  for (int t = 0; t < kTrials; ++t) {
    const Motion<S> v = test::randomMotion<S>(rng), m = test::randomMotion<S>(rng);
    const Force<S> f = test::randomForce<S>(rng);
    EXPECT_SCALAR_NEAR(dot(v.cross(m), f), -dot(m, crossDual(v, f)), this->tol);
    // And v ×* f carried by its own velocity does no work on it: v·(v ×* f) = 0.
    EXPECT_SCALAR_NEAR(dot(v, crossDual(v, f)), 0.0, this->tol);
  }
}

TYPED_TEST(MotionForceTest, CastAndIsApprox) {
  using S = TypeParam;
  Random rng(17);
  const Motion<S> m = test::randomMotion<S>(rng);
  const Force<S> f = test::randomForce<S>(rng);
  EXPECT_MATRIX_NEAR(m.template cast<double>().toVector(), m.toVector(), 0.0);
  EXPECT_MATRIX_NEAR(f.template cast<double>().toVector(), f.toVector(), 0.0);
  EXPECT_TRUE(m.isApprox(m));
  EXPECT_TRUE(f.isApprox(f));
  Motion<S> m2 = m;
  m2.angular()(1) += S(1e-2);
  Force<S> f2 = f;
  f2.linear()(2) += S(1e-2);
  EXPECT_FALSE(m.isApprox(m2));
  EXPECT_FALSE(f.isApprox(f2));
  EXPECT_TRUE(m.isApprox(m2, S(1e-1)));
  EXPECT_TRUE(f.isApprox(f2, S(1e-1)));
}

}  // namespace
}  // namespace vereshchagin
