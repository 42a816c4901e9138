// Rotation helpers: elementary rotations, axis–angle, URDF roll-pitch-yaw and quaternions, against
// Eigen's Geometry module and hand-computed values, for double and float.

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "support/matrix_compare.hpp"
#include "support/random.hpp"
#include "support/scalar_types.hpp"
#include "vereshchagin/spatial/rotation.hpp"

namespace vereshchagin {
namespace {

using test::Random;
using test::tolerance;

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr int kTrials = 25;

template <typename Scalar>
class RotationTest : public ::testing::Test {
 protected:
  static constexpr double tol = tolerance<Scalar>();
  static void expectRotation(const Matrix3<Scalar>& r) {
    EXPECT_MATRIX_NEAR((r.transpose() * r).eval(), Matrix3<Scalar>::Identity(), tol);
    EXPECT_SCALAR_NEAR(r.determinant(), 1.0, tol);
  }
};
TYPED_TEST_SUITE(RotationTest, test::FloatingScalars, test::ScalarName);

template <typename S>
Matrix3<S> eigenAngleAxis(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxis<S>(S(angle), axis.cast<S>()).toRotationMatrix();
}

TYPED_TEST(RotationTest, ElementaryRotationsAreProperAndTurnTheRightWay) {
  using S = TypeParam;
  const double tol = this->tol;
  const Vector3<S> ex = Vector3<S>::UnitX(), ey = Vector3<S>::UnitY(), ez = Vector3<S>::UnitZ();
  const S quarter = S(kPi / 2);
  // Counter-clockwise (right-hand rule) about the named axis.
  EXPECT_MATRIX_NEAR((rotationZ(quarter) * ex).eval(), ey, tol);
  EXPECT_MATRIX_NEAR((rotationZ(quarter) * ey).eval(), (-ex).eval(), tol);
  EXPECT_MATRIX_NEAR((rotationZ(quarter) * ez).eval(), ez, tol);
  EXPECT_MATRIX_NEAR((rotationX(quarter) * ey).eval(), ez, tol);
  EXPECT_MATRIX_NEAR((rotationX(quarter) * ez).eval(), (-ey).eval(), tol);
  EXPECT_MATRIX_NEAR((rotationX(quarter) * ex).eval(), ex, tol);
  EXPECT_MATRIX_NEAR((rotationY(quarter) * ez).eval(), ex, tol);
  EXPECT_MATRIX_NEAR((rotationY(quarter) * ex).eval(), (-ez).eval(), tol);
  EXPECT_MATRIX_NEAR((rotationY(quarter) * ey).eval(), ey, tol);
  EXPECT_EQ(rotationX(S(0)), Matrix3<S>::Identity());
  EXPECT_EQ(rotationY(S(0)), Matrix3<S>::Identity());
  EXPECT_EQ(rotationZ(S(0)), Matrix3<S>::Identity());

  Random rng(41);
  for (int t = 0; t < kTrials; ++t) {
    const double a = rng.uniform(-kPi, kPi), b = rng.uniform(-kPi, kPi);
    this->expectRotation(rotationX(S(a)));
    this->expectRotation(rotationY(S(a)));
    this->expectRotation(rotationZ(S(a)));
    EXPECT_MATRIX_NEAR(rotationX(S(a)), eigenAngleAxis<S>(a, Eigen::Vector3d::UnitX()), tol);
    EXPECT_MATRIX_NEAR(rotationY(S(a)), eigenAngleAxis<S>(a, Eigen::Vector3d::UnitY()), tol);
    EXPECT_MATRIX_NEAR(rotationZ(S(a)), eigenAngleAxis<S>(a, Eigen::Vector3d::UnitZ()), tol);
    // Angles about one axis add; the inverse is the transpose.
    EXPECT_MATRIX_NEAR((rotationZ(S(a)) * rotationZ(S(b))).eval(), rotationZ(S(a + b)), tol);
    EXPECT_MATRIX_NEAR(rotationY(S(-a)), rotationY(S(a)).transpose().eval(), tol);
  }
}

TYPED_TEST(RotationTest, AxisAngle) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(42);
  for (int t = 0; t < kTrials; ++t) {
    const double angle = rng.uniform(-kPi, kPi);
    EXPECT_MATRIX_NEAR(rotationAxisAngle(Vector3<S>(Vector3<S>::UnitX()), S(angle)), rotationX(S(angle)), tol);
    EXPECT_MATRIX_NEAR(rotationAxisAngle(Vector3<S>(Vector3<S>::UnitY()), S(angle)), rotationY(S(angle)), tol);
    EXPECT_MATRIX_NEAR(rotationAxisAngle(Vector3<S>(Vector3<S>::UnitZ()), S(angle)), rotationZ(S(angle)), tol);
    const Eigen::Vector3d axis = rng.unitVector();
    const Matrix3<S> r = rotationAxisAngle(Vector3<S>(axis.cast<S>()), S(angle));
    this->expectRotation(r);
    EXPECT_MATRIX_NEAR(r, eigenAngleAxis<S>(angle, axis), tol);
    EXPECT_MATRIX_NEAR((r * axis.cast<S>()).eval(), axis.cast<S>().eval(), tol);  // the axis stays put
    EXPECT_MATRIX_NEAR(rotationAxisAngle(Vector3<S>(axis.cast<S>()), S(-angle)), r.transpose().eval(), tol);
  }
  // Large angles too (not only the principal range).
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  EXPECT_MATRIX_NEAR(rotationAxisAngle(Vector3<S>(axis.cast<S>()), S(5.0)), eigenAngleAxis<S>(5.0, axis), tol);
}

TYPED_TEST(RotationTest, RollPitchYawIsUrdfConvention) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(43);
  for (int t = 0; t < kTrials; ++t) {
    const double roll = rng.uniform(-kPi, kPi), pitch = rng.uniform(-kPi / 2, kPi / 2), yaw = rng.uniform(-kPi, kPi);
    const Matrix3<S> expected = eigenAngleAxis<S>(yaw, Eigen::Vector3d::UnitZ()) *
                                eigenAngleAxis<S>(pitch, Eigen::Vector3d::UnitY()) *
                                eigenAngleAxis<S>(roll, Eigen::Vector3d::UnitX());
    EXPECT_MATRIX_NEAR(rotationRollPitchYaw(S(roll), S(pitch), S(yaw)), expected, tol);
    EXPECT_MATRIX_NEAR(rotationRollPitchYaw(S(roll), S(pitch), S(yaw)),
                       (rotationZ(S(yaw)) * rotationY(S(pitch)) * rotationX(S(roll))).eval(), tol);
  }
  // <origin rpy="1.5707963 0 1.5707963"/>: roll 90° about x, then yaw 90° about the fixed z axis.
  // Child x = parent y, child y = parent z, child z = parent x.
  Matrix3<S> quarter_quarter;
  quarter_quarter << S(0), S(0), S(1),
                     S(1), S(0), S(0),
                     S(0), S(1), S(0);
  EXPECT_MATRIX_NEAR(rotationRollPitchYaw(S(kPi / 2), S(0), S(kPi / 2)), quarter_quarter, tol);
  // rpy = (0.1, 0.2, 0.3), from the closed form
  // [cy cp, cy sp sr − sy cr, cy sp cr + sy sr; sy cp, sy sp sr + cy cr, sy sp cr − cy sr; −sp, cp sr, cp cr].
  Matrix3<S> hand;
  hand << S(0.93629336358419923), S(-0.27509584731824371), S(0.21835066314633444),
          S(0.28962947762551555), S(0.95642508584923247), S(-0.036957013524625083),
          S(-0.19866933079506122), S(0.09784339500725571), S(0.97517032720181596);
  EXPECT_MATRIX_NEAR(rotationRollPitchYaw(S(0.1), S(0.2), S(0.3)), hand, tol);
}

/// q and −q are the same rotation: the distance between two quaternions up to sign.
template <typename S>
double quaternionDistance(const Eigen::Matrix<S, 4, 1>& a, const Eigen::Matrix<S, 4, 1>& b) {
  return std::min(double((a - b).norm()), double((a + b).norm()));
}

template <typename S>
Eigen::Matrix<S, 4, 1> eigenWxyz(const Eigen::Quaternion<S>& q) {
  return Eigen::Matrix<S, 4, 1>(q.w(), q.x(), q.y(), q.z());
}

TYPED_TEST(RotationTest, QuaternionToRotationMatchesEigen) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(44);
  for (int t = 0; t < kTrials; ++t) {
    const Eigen::Vector4d q = rng.unitQuaternion();
    const Matrix3<S> r = rotationFromQuaternion(S(q(0)), S(q(1)), S(q(2)), S(q(3)));
    this->expectRotation(r);
    const Eigen::Quaternion<S> eq(S(q(0)), S(q(1)), S(q(2)), S(q(3)));
    EXPECT_MATRIX_NEAR(r, eq.toRotationMatrix(), tol);
    // Not normalised on input: any positive or negative multiple is the same rotation.
    const double k = rng.uniform(0.2, 5.0) * (t % 2 == 0 ? 1.0 : -1.0);
    EXPECT_MATRIX_NEAR(rotationFromQuaternion(S(k * q(0)), S(k * q(1)), S(k * q(2)), S(k * q(3))), r, tol);
  }
  // (2, 0, 0, 2) is 90° about z once normalised; (1, 0, 0, 0) is the identity.
  EXPECT_MATRIX_NEAR(rotationFromQuaternion(S(2), S(0), S(0), S(2)), rotationZ(S(kPi / 2)), tol);
  EXPECT_MATRIX_NEAR(rotationFromQuaternion(S(1), S(0), S(0), S(0)), Matrix3<S>::Identity(), tol);
  EXPECT_MATRIX_NEAR(rotationFromQuaternion(S(0), S(7), S(0), S(0)), rotationX(S(kPi)), tol);
}

TYPED_TEST(RotationTest, RotationToQuaternionMatchesEigenAndRoundTrips) {
  using S = TypeParam;
  const double tol = this->tol;
  Random rng(45);
  auto check = [&](const Matrix3<S>& r) {
    const Eigen::Matrix<S, 4, 1> q = quaternionFromRotation(r);
    EXPECT_GE(q(0), S(0));
    EXPECT_SCALAR_NEAR(q.norm(), 1.0, tol);
    EXPECT_LE(quaternionDistance<S>(q, eigenWxyz(Eigen::Quaternion<S>(r))), 10 * tol);
    EXPECT_MATRIX_NEAR(rotationFromQuaternion(q(0), q(1), q(2), q(3)), r, tol);
  };
  for (int t = 0; t < kTrials; ++t) {
    // Random rotations (mostly the trace branch or a diagonal branch at random).
    const Matrix3<S> r = rng.rotation().cast<S>();
    SCOPED_TRACE(::testing::Message() << "random rotation " << t);
    check(r);
    // Quaternion → rotation → quaternion gives the quaternion back (w ≥ 0 representative).
    Eigen::Vector4d q = rng.unitQuaternion();
    if (q(0) < 0) q = -q;
    const Eigen::Matrix<S, 4, 1> back =
        quaternionFromRotation(rotationFromQuaternion(S(q(0)), S(q(1)), S(q(2)), S(q(3))));
    EXPECT_LE(quaternionDistance<S>(back, Eigen::Matrix<S, 4, 1>(q.cast<S>())), 10 * tol);
  }
  // Near and at 180°, where w → 0 and the branch is chosen by the largest diagonal entry: axes
  // dominated by x, by y, by z, and random axes.
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(),          Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitZ(),          Eigen::Vector3d(1, 0.3, -0.2).normalized(),
                                  Eigen::Vector3d(-0.2, 1, 0.4).normalized(), Eigen::Vector3d(0.1, -0.3, 1).normalized(),
                                  Eigen::Vector3d(1, 1, 0).normalized(),     Eigen::Vector3d(1, 1, 1).normalized()};
  const double angles[] = {kPi, kPi - 1e-7, kPi - 1e-4, kPi - 1e-2, -(kPi - 1e-4), 0.0, 1e-6, 0.5, 2.0};
  for (const Eigen::Vector3d& axis : axes) {
    for (double angle : angles) {
      SCOPED_TRACE(::testing::Message() << "axis " << axis.transpose() << ", angle " << angle);
      check(eigenAngleAxis<S>(angle, axis));
    }
  }
  for (int t = 0; t < kTrials; ++t) {
    const Eigen::Vector3d axis = rng.unitVector();
    SCOPED_TRACE(::testing::Message() << "near-180 random axis " << axis.transpose());
    check(eigenAngleAxis<S>(kPi - rng.uniform(0.0, 1e-3), axis));
  }
  // Known values.
  using Q = Eigen::Matrix<S, 4, 1>;
  const S h = S(std::sqrt(0.5));
  // At 180° q and −q both have w = 0 (S(π) is not exactly π, so either sign may come out).
  EXPECT_LE(quaternionDistance<S>(quaternionFromRotation(rotationX(S(kPi))), Q(S(0), S(1), S(0), S(0))), tol);
  EXPECT_MATRIX_NEAR(quaternionFromRotation(Matrix3<S>(Matrix3<S>::Identity())), Q(S(1), S(0), S(0), S(0)), tol);
  EXPECT_MATRIX_NEAR(quaternionFromRotation(rotationZ(S(kPi / 2))), Q(h, S(0), S(0), h), tol);
  EXPECT_MATRIX_NEAR(quaternionFromRotation(rotationY(S(-kPi / 2))), Q(h, S(0), -h, S(0)), tol);
}

}  // namespace
}  // namespace vereshchagin
