// The spatial types with Eigen's AutoDiffScalar: they compile (fixed-size and dynamic derivative
// vectors) and their derivatives agree with central finite differences taken in double.

#include <cmath>

#include <Eigen/Core>  // unsupported/Eigen/AutoDiff does not include it itself
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include "support/matrix_compare.hpp"
#include "support/no_allocation.hpp"
#include "support/random_spatial.hpp"
#include "vereshchagin/spatial/spatial.hpp"

namespace vereshchagin {
namespace {

using test::Random;

using AD1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;  // one derivative, no heap
using ADX = Eigen::AutoDiffScalar<Eigen::VectorXd>;              // any number of derivatives

constexpr double kStep = 1e-6;            // central difference: truncation ~1e-12, rounding ~1e-10
constexpr double kDerivativeTol = 1e-7;   // relative (see support/matrix_compare.hpp)

// Math functions for both double and AutoDiffScalar (found by ADL for the latter).
using std::cos;
using std::sin;

/// Value and derivative parts of a matrix of AD1.
template <typename Derived>
Eigen::MatrixXd values(const Eigen::MatrixBase<Derived>& m) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j).value();
  return out;
}
template <typename Derived>
Eigen::MatrixXd derivatives(const Eigen::MatrixBase<Derived>& m, Eigen::Index k = 0) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const auto& d = m(i, j).derivatives();
      out(i, j) = d.size() > k ? d(k) : 0.0;  // a constant of ADX may carry no derivative vector
    }
  return out;
}

/// Checks d/dθ f at theta: AutoDiff (AD1) against a central difference of f in double, and the AD
/// value against the double value. f is a generic callable returning an Eigen matrix of its scalar.
template <typename F>
void expectDerivativeMatchesFiniteDifference(const F& f, double theta) {
  SCOPED_TRACE(::testing::Message() << "theta = " << theta);
  const auto ad = f(AD1(theta, Eigen::Matrix<double, 1, 1>(1.0)));
  const Eigen::MatrixXd value = f(theta);
  const Eigen::MatrixXd fd = (f(theta + kStep) - f(theta - kStep)) / (2.0 * kStep);
  EXPECT_MATRIX_NEAR(values(ad), value, 1e-14);
  EXPECT_MATRIX_NEAR(derivatives(ad), fd, kDerivativeTol);
  // Guard against a vacuous pass: the derivative under test is not identically zero.
  EXPECT_GT(fd.cwiseAbs().maxCoeff(), 1e-3);
}

/// A θ-dependent pose: rotation about a fixed axis by θ, translation along a curve.
template <typename S>
Transform<S> pose(const S& theta) {
  const Vector3<S> axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized().cast<S>();
  Vector3<S> p;
  p << S(sin(theta)), S(theta * theta), S(S(0.3) * cos(theta));
  return Transform<S>(rotationAxisAngle(axis, theta), p);
}

struct Data {
  Motion<double> v;
  Motion<double> m;
  Force<double> f;
  RigidBodyInertia<double> body;
  RigidBodyInertia<double> body2;
  ArticulatedBodyInertia<double> abi;
  Data() {
    Random rng(51);
    v = test::randomMotion<double>(rng);
    m = test::randomMotion<double>(rng);
    f = test::randomForce<double>(rng);
    body = test::randomRigidBodyInertia<double>(rng);
    body2 = test::randomRigidBodyInertia<double>(rng);
    abi = test::randomArticulatedBodyInertia<double>(rng);
  }
};
const Data& data() {
  static const Data d;
  return d;
}

const double kAngles[] = {-2.0, 0.0, 0.4, 1.3, 3.0};

TEST(AutoDiff, TransformActingOnMotionAndForce) {
  const auto twist = [](auto theta) {
    using S = decltype(theta);
    return (pose(theta) * data().v.cast<S>()).toVector();
  };
  const auto wrench = [](auto theta) {
    using S = decltype(theta);
    return (pose(theta) * data().f.cast<S>()).toVector();
  };
  const auto twist_back = [](auto theta) {
    using S = decltype(theta);
    return pose(theta).applyInverse(data().v.cast<S>()).toVector();
  };
  const auto wrench_back = [](auto theta) {
    using S = decltype(theta);
    return pose(theta).inverse().operator*(data().f.cast<S>()).toVector();
  };
  const auto composed = [](auto theta) {
    using S = decltype(theta);
    return (pose(theta) * pose(S(S(2) * theta))).motionMatrix();
  };
  for (double theta : kAngles) {
    expectDerivativeMatchesFiniteDifference(twist, theta);
    expectDerivativeMatchesFiniteDifference(wrench, theta);
    expectDerivativeMatchesFiniteDifference(twist_back, theta);
    expectDerivativeMatchesFiniteDifference(wrench_back, theta);
    expectDerivativeMatchesFiniteDifference(composed, theta);
  }
}

TEST(AutoDiff, PowerAndItsInvariance) {
  // d/dθ of v_A(θ)·f_A with v_A = X_AB(θ) v_B: an ordinary, non-zero derivative.
  const auto power = [](auto theta) {
    using S = decltype(theta);
    Eigen::Matrix<S, 1, 1> out;
    out(0) = dot(pose(theta) * data().v.cast<S>(), data().f.cast<S>());
    return out;
  };
  // (X v)·(X* f) does not depend on θ at all: its AD derivative is zero.
  const auto invariant = [](auto theta) {
    using S = decltype(theta);
    Eigen::Matrix<S, 1, 1> out;
    out(0) = dot(pose(theta) * data().v.cast<S>(), pose(theta) * data().f.cast<S>());
    return out;
  };
  for (double theta : kAngles) {
    expectDerivativeMatchesFiniteDifference(power, theta);
    const auto ad = invariant(AD1(theta, Eigen::Matrix<double, 1, 1>(1.0)));
    EXPECT_NEAR(ad(0).value(), dot(data().v, data().f), 1e-13);
    EXPECT_NEAR(ad(0).derivatives()(0), 0.0, 1e-13);
  }
}

TEST(AutoDiff, TransformedInertias) {
  const auto rigid = [](auto theta) {
    using S = decltype(theta);
    return data().body.cast<S>().transformed(pose(theta)).matrix();
  };
  const auto articulated = [](auto theta) {
    using S = decltype(theta);
    return data().abi.cast<S>().transformed(pose(theta)).matrix();
  };
  // A body whose mass and centre of mass depend on θ, joined to a fixed one.
  const auto sum = [](auto theta) {
    using S = decltype(theta);
    const RigidBodyInertia<S> moving(S(S(1) + theta * theta), Vector3<S>(S(sin(theta)), S(0.2), S(-theta)),
                                     data().body.inertiaAboutCom().cast<S>());
    return (moving + data().body2.cast<S>()).matrix();
  };
  const auto momentum = [](auto theta) {
    using S = decltype(theta);
    const Motion<S> v = data().v.cast<S>() * theta + data().m.cast<S>();
    return (data().body.cast<S>().transformed(pose(theta)) * v).toVector();
  };
  for (double theta : kAngles) {
    expectDerivativeMatchesFiniteDifference(rigid, theta);
    expectDerivativeMatchesFiniteDifference(articulated, theta);
    expectDerivativeMatchesFiniteDifference(sum, theta);
    expectDerivativeMatchesFiniteDifference(momentum, theta);
  }
}

TEST(AutoDiff, CrossProductsAndBiasForce) {
  const auto velocity = [](auto theta) {
    using S = decltype(theta);
    return Motion<S>(data().v.cast<S>() * S(sin(theta)) + data().m.cast<S>() * S(S(1) + theta));
  };
  const auto motion_cross = [&velocity](auto theta) {
    using S = decltype(theta);
    return velocity(theta).cross(data().m.cast<S>() * S(cos(theta))).toVector();
  };
  const auto bias = [&velocity](auto theta) {
    using S = decltype(theta);
    const Motion<S> v = velocity(theta);
    return crossDual(v, data().body.cast<S>() * v).toVector();
  };
  const auto matrices = [&velocity](auto theta) {
    const auto v = velocity(theta);
    return (motionCrossMatrix(v) + forceCrossMatrix(v) * forceCrossMatrix(v)).eval();
  };
  for (double theta : kAngles) {
    expectDerivativeMatchesFiniteDifference(motion_cross, theta);
    expectDerivativeMatchesFiniteDifference(bias, theta);
    expectDerivativeMatchesFiniteDifference(matrices, theta);
  }
}

TEST(AutoDiff, QuaternionRoundTripInEveryBranch) {
  // R(θ) = Rot(axis, θ); at θ = 0.3 the trace is the largest term, near 180° the diagonal entry of
  // the dominant axis component is (x, y, z below), so every branch of quaternionFromRotation runs.
  const Eigen::Vector3d axes[] = {Eigen::Vector3d(0.2, 0.3, -0.9).normalized(), Eigen::Vector3d(0.9, 0.3, 0.2).normalized(),
                                  Eigen::Vector3d(-0.2, 0.9, 0.3).normalized(), Eigen::Vector3d(0.3, -0.2, 0.9).normalized()};
  const double thetas[] = {0.3, 2.8, 2.8, 2.8};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d axis = axes[k];
    const auto rotation = [axis](auto theta) {
      using S = decltype(theta);
      return rotationAxisAngle(Vector3<S>(axis.cast<S>()), theta);
    };
    const auto round_trip = [&rotation](auto theta) {
      const auto q = quaternionFromRotation(rotation(theta));
      return rotationFromQuaternion(q(0), q(1), q(2), q(3));
    };
    const auto quaternion = [&rotation](auto theta) { return quaternionFromRotation(rotation(theta)); };
    expectDerivativeMatchesFiniteDifference(round_trip, thetas[k]);
    expectDerivativeMatchesFiniteDifference(quaternion, thetas[k]);
    // Analytically: dR/dθ = [axis]× R, and the quaternion is (cos θ/2, sin θ/2 axis).
    const auto ad = round_trip(AD1(thetas[k], Eigen::Matrix<double, 1, 1>(1.0)));
    EXPECT_MATRIX_NEAR(derivatives(ad), (skew(axis) * rotation(thetas[k])).eval(), 1e-12);
    const auto q = quaternion(AD1(thetas[k], Eigen::Matrix<double, 1, 1>(1.0)));
    Eigen::Vector4d dq;
    dq << -0.5 * std::sin(thetas[k] / 2), 0.5 * std::cos(thetas[k] / 2) * axis;
    EXPECT_MATRIX_NEAR(derivatives(q), dq, 1e-12);
  }
}

TEST(AutoDiff, DynamicDerivativeVectorAndTwoParameters) {
  // f(θ, φ) touches every type with Scalar = AutoDiffScalar<VectorXd>; gradient against finite
  // differences in each parameter.
  const auto f = [](auto theta, auto phi) {
    using S = decltype(theta);
    const Transform<S> x = pose(theta) * Transform<S>(rotationRollPitchYaw(phi, S(0.1), theta), Vector3<S>(phi, S(0), S(1)));
    const Motion<S> v = data().v.cast<S>() * phi;
    const Force<S> w = x * data().f.cast<S>() + crossDual(v, data().body.cast<S>() * v);
    const RigidBodyInertia<S> body = data().body.cast<S>().transformed(x) + data().body2.cast<S>();
    const ArticulatedBodyInertia<S> abi = ArticulatedBodyInertia<S>(body) + data().abi.cast<S>().transformed(x.inverse());
    const auto q = quaternionFromRotation(x.rotation());
    Eigen::Matrix<S, 4, 1> out;
    out << dot(x.applyInverse(v.cross(x * v)), w), abi.matrix().sum(), dot(abi * v, v),
        rotationFromQuaternion(q(0), q(1), q(2), q(3)).sum() + body.inertiaAboutOrigin().trace();
    return out;
  };
  const double theta = 0.7, phi = -0.4;
  const ADX ad_theta(theta, Eigen::VectorXd::Unit(2, 0));
  const ADX ad_phi(phi, Eigen::VectorXd::Unit(2, 1));
  const auto ad = f(ad_theta, ad_phi);
  const Eigen::Vector4d value = f(theta, phi);
  const Eigen::Vector4d d_theta = (f(theta + kStep, phi) - f(theta - kStep, phi)) / (2 * kStep);
  const Eigen::Vector4d d_phi = (f(theta, phi + kStep) - f(theta, phi - kStep)) / (2 * kStep);
  EXPECT_MATRIX_NEAR(values(ad), value, 1e-13);
  EXPECT_MATRIX_NEAR(derivatives(ad, 0), d_theta, kDerivativeTol);
  EXPECT_MATRIX_NEAR(derivatives(ad, 1), d_phi, kDerivativeTol);
  EXPECT_GT(d_theta.cwiseAbs().minCoeff(), 1e-3);
  EXPECT_GT(d_phi.cwiseAbs().minCoeff(), 1e-3);
}

TEST(AutoDiff, FixedSizeDerivativesDoNotAllocate) {
  const Data& d = data();  // built (with heap) before the guard
  const AD1 theta(0.4, Eigen::Matrix<double, 1, 1>(1.0));
  test::NoAllocationGuard guard;
  const Transform<AD1> x = pose(theta);
  const Matrix6<AD1> inertia = d.body.cast<AD1>().transformed(x).matrix() + d.abi.cast<AD1>().transformed(x).matrix();
  const Force<AD1> bias = crossDual(x * d.v.cast<AD1>(), d.body.cast<AD1>() * (x * d.v.cast<AD1>()));
  const Eigen::Matrix<AD1, 4, 1> q = quaternionFromRotation(x.rotation());
  const AD1 power = dot(x.applyInverse(d.v.cast<AD1>()), x.inverse() * d.f.cast<AD1>());
  const std::size_t allocations = guard.stop();
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(std::isfinite(inertia(0, 0).derivatives()(0) + bias.angular()(2).derivatives()(0) +
                            q(1).derivatives()(0) + power.derivatives()(0)));
}

}  // namespace
}  // namespace vereshchagin
