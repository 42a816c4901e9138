// The algorithms for other scalar types: float agrees with double to float precision, and ABA with
// Eigen's AutoDiffScalar compiles and gives d q̈ / d q equal to finite differences. (The only file of
// the suite that instantiates the algorithms for float and AutoDiff, to keep compile time down.)

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "vereshchagin/spatial/autodiff.hpp"  // isfinite & co. for AutoDiffScalar

#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

TEST(FloatScalar, RneaCrbaAbaAgreeWithDouble) {
  RandomModelOptions o;
  o.links = 6;
  o.tree = true;
  o.prismatic_fraction = 0.3;
  o.fixed_fraction = 0.2;
  o.rotor_inertia_fraction = 0.5;
  o.tool_frames = 1;
  const Model<double> md = randomModel<double>(o, 61);
  const Model<float> mf = randomModel<float>(o, 61);
  ASSERT_EQ(md.dof(), mf.dof());
  const int n = md.dof();
  test::Random rng(62);
  Workspace<float> ws(mf);
  for (int trial = 0; trial < 5; ++trial) {
    const test::State s = test::randomState(md, rng);
    const LinkWrenches<double> wd = test::randomWrenches(md, rng, 3);
    LinkWrenches<float> wf;
    for (const auto& w : wd) wf.push_back(LinkWrench<float>{w.link, w.frame, w.wrench.cast<float>()});
    const Eigen::VectorXf q = s.q.cast<float>(), qd = s.qd.cast<float>(), qdd = s.qdd.cast<float>();
    const Eigen::VectorXf tau = s.tau.cast<float>();
    const Eigen::Vector3f g = test::standardGravity().cast<float>();
    Eigen::VectorXf tau_f(n), qdd_f(n);
    Eigen::MatrixXf mass_f(n, n);
    ASSERT_TRUE(test::isOk(rnea(mf, ws, q, qd, qdd, g, wf, tau_f)));
    ASSERT_TRUE(test::isOk(aba(mf, ws, q, qd, tau, g, wf, qdd_f)));
    ASSERT_TRUE(test::isOk(crba(mf, ws, q, mass_f)));
    const Eigen::VectorXd tau_d = test::inverseDynamics(md, s.q, s.qd, s.qdd, test::standardGravity(), wd);
    const Eigen::VectorXd qdd_d = test::forwardDynamics(md, s.q, s.qd, s.tau, test::standardGravity(), wd);
    // Inputs rounded to float (relative 6e-8) and a few hundred operations: seen up to 2e-6 relative.
    EXPECT_MATRIX_NEAR(tau_f, tau_d, 2e-5);
    EXPECT_MATRIX_NEAR(qdd_f, qdd_d, 1e-5);
    EXPECT_MATRIX_NEAR(mass_f, test::massMatrix(md, s.q), 5e-6);
  }
}

// integrate and difference in float, on a free-flyer carrying a small random chain, against double:
// rotation vectors from 1e-6 to 1 rad, through the small-angle switch at θ = 1e-4 (where (1 − cos θ)/θ²
// formed as a difference was 0 or 1.5 in float instead of 0.5).
TEST(FloatScalar, IntegrateAndDifferenceAgreeWithDouble) {
  RandomModelOptions o;
  o.links = 3;
  o.fixed_fraction = 0.0;
  const Model<double> md = withRootJoint(randomModel<double>(o, 63), RootJoint::FreeFlyer);
  const Model<float> mf = withRootJoint(randomModel<float>(o, 63), RootJoint::FreeFlyer);
  ASSERT_EQ(md.nq(), mf.nq());
  test::Random rng(64);
  const Eigen::VectorXd q0 = randomConfiguration(md, rng.engine());
  double worst = 0.0;
  for (double theta = 1e-6; theta < 1.5; theta *= 1.5) {
    Eigen::VectorXd v = rng.matrix(md.nv(), 1, -1.0, 1.0);
    v.segment<3>(3) = theta * v.segment<3>(3).normalized();  // the free-flyer's rotation vector
    const Eigen::VectorXd q1 = integrate(md, q0, v, 1.0);
    const Eigen::VectorXf q1_f = integrate(mf, Eigen::VectorXf(q0.cast<float>()), Eigen::VectorXf(v.cast<float>()), 1.0f);
    const Eigen::VectorXf v_f = difference(mf, Eigen::VectorXf(q0.cast<float>()), Eigen::VectorXf(q1.cast<float>()));
    // Inputs rounded to float (6e-8 relative) and a few dozen operations.
    const double q_error = (q1_f.cast<double>() - q1).cwiseAbs().maxCoeff();
    const double v_error = (v_f.cast<double>() - v).cwiseAbs().maxCoeff();
    EXPECT_LE(q_error, 1e-6) << "theta " << theta;
    EXPECT_LE(v_error, 1e-5) << "theta " << theta;
    worst = std::max({worst, q_error, v_error});
  }
  std::printf("float integrate / difference vs double, theta 1e-6 .. 1.4 (absolute): %.1e\n", worst);
}

using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;

TEST(AutoDiffScalar, AbaDerivativeMatchesFiniteDifferences) {
  RandomModelOptions o;
  o.links = 3;
  o.prismatic_fraction = 0.34;
  o.fixed_fraction = 0.0;
  o.rotor_inertia_fraction = 0.5;
  const Model<double> md = randomModel<double>(o, 71);
  const Model<AD> ma = randomModel<AD>(o, 71);
  ASSERT_EQ(ma.dof(), 3);
  ASSERT_EQ(md.dof(), 3);
  test::Random rng(72);
  const LinkWrenches<double> wd = {LinkWrench<double>{LinkIndex(3), ReferenceFrame::BaseAligned, Force<double>(rng.vector3(-5, 5), rng.vector3(-5, 5))}};
  LinkWrenches<AD> wa;
  for (const auto& w : wd) wa.push_back(LinkWrench<AD>{w.link, w.frame, w.wrench.cast<AD>()});
  Workspace<AD> ws(ma);
  for (int trial = 0; trial < 4; ++trial) {
    const test::State s = test::randomState(md, rng);
    VectorX<AD> q(3), qd(3), tau(3), qdd(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = AD(s.q[i], 3, i);  // seed d/dq
      qd[i] = AD(s.qd[i]);
      tau[i] = AD(s.tau[i]);
    }
    const Vector3<AD> g = test::standardGravity().cast<AD>();
    ASSERT_TRUE(test::isOk(aba(ma, ws, q, qd, tau, g, wa, qdd)));

    Eigen::Matrix3d jac_ad, jac_fd;
    Eigen::Vector3d value;
    for (int i = 0; i < 3; ++i) {
      value[i] = qdd[i].value();
      jac_ad.row(i) = qdd[i].derivatives().transpose();
    }
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(3, j) * h;
      jac_fd.col(j) = (test::forwardDynamics(md, s.q + e, s.qd, s.tau, test::standardGravity(), wd) -
                       test::forwardDynamics(md, s.q - e, s.qd, s.tau, test::standardGravity(), wd)) /
                      (2 * h);
    }
    EXPECT_MATRIX_NEAR(value, test::forwardDynamics(md, s.q, s.qd, s.tau, test::standardGravity(), wd), 1e-12);
    EXPECT_MATRIX_NEAR(jac_ad, jac_fd, 1e-8);
    EXPECT_GT(jac_ad.cwiseAbs().maxCoeff(), 1e-3);  // the derivative is not trivially zero
  }
}

}  // namespace
}  // namespace vereshchagin
