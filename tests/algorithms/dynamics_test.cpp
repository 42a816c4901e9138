// RNEA, CRBA and ABA: against the closed-form planar 2R, against each other on random chains and
// trees, with external wrenches in every frame, energy balance, and fixed-joint merging.

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/matrix_compare.hpp"
#include "support/random_spatial.hpp"

namespace vereshchagin {
namespace {

using test::Random;
using test::RobotCase;
using test::robotCases;
using test::State;

constexpr double kPi = 3.14159265358979323846;

// --- planar 2R in closed form -------------------------------------------------------------------------

struct Planar2R {
  double l1 = 0.7, c1 = 0.3, c2 = 0.25, m1 = 2.5, m2 = 1.5, izz1 = 0.12, izz2 = 0.05, g = 9.81;

  Model<double> model() const {
    ModelBuilder<double> b;
    b.addLink("base");
    // Izz is what matters for rotation about z; the other moments only have to be physical.
    b.addLink("link1", RigidBodyInertia<double>(m1, Eigen::Vector3d(c1, 0, 0),
                                                Eigen::Vector3d(0.02, 0.11, izz1).asDiagonal().toDenseMatrix()));
    b.addLink("link2", RigidBodyInertia<double>(m2, Eigen::Vector3d(c2, 0, 0),
                                                Eigen::Vector3d(0.01, 0.045, izz2).asDiagonal().toDenseMatrix()));
    b.addJoint("shoulder", JointType::Revolute, "base", "link1", Transform<double>());
    b.addJoint("elbow", JointType::Revolute, "link1", "link2",
               Transform<double>::fromTranslation(Eigen::Vector3d(l1, 0, 0)));
    return b.build();
  }
  Eigen::Vector3d gravity() const { return Eigen::Vector3d(0, -g, 0); }

  // Lagrange: M, the Coriolis/centrifugal vector C(q, q̇) q̇ and the gravity vector G(q).
  Eigen::Matrix2d mass(const Eigen::Vector2d& q) const {
    const double c = std::cos(q[1]);
    Eigen::Matrix2d m;
    m(0, 0) = izz1 + izz2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * c);
    m(0, 1) = m(1, 0) = izz2 + m2 * (c2 * c2 + l1 * c2 * c);
    m(1, 1) = izz2 + m2 * c2 * c2;
    return m;
  }
  Eigen::Vector2d coriolis(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double h = m2 * l1 * c2 * std::sin(q[1]);
    return Eigen::Vector2d(-h * (2 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]);
  }
  Eigen::Vector2d gravityTorque(const Eigen::Vector2d& q) const {
    const double c12 = std::cos(q[0] + q[1]);
    return Eigen::Vector2d((m1 * c1 + m2 * l1) * g * std::cos(q[0]) + m2 * c2 * g * c12, m2 * c2 * g * c12);
  }
};

TEST(Planar2R, RneaCrbaAbaMatchTheClosedFormEquationsOfMotion) {
  const Planar2R arm;
  const Model<double> model = arm.model();
  Random rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d q = rng.matrix<2, 1>(-kPi, kPi), qd = rng.matrix<2, 1>(-3, 3);
    const Eigen::Vector2d qdd = rng.matrix<2, 1>(-5, 5), tau = rng.matrix<2, 1>(-20, 20);
    const Eigen::Vector2d bias = arm.coriolis(q, qd) + arm.gravityTorque(q);
    EXPECT_MATRIX_NEAR(test::massMatrix(model, q), arm.mass(q), 1e-14);
    EXPECT_MATRIX_NEAR(test::inverseDynamics(model, q, qd, qdd, arm.gravity()), arm.mass(q) * qdd + bias, 1e-13);
    EXPECT_MATRIX_NEAR(test::forwardDynamics(model, q, qd, tau, arm.gravity()),
                       Eigen::Vector2d(arm.mass(q).inverse() * (tau - bias)), 1e-12);
  }
  // Hanging straight down (q1 = −π/2, q2 = 0) is an equilibrium; horizontal needs the full static torque.
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  EXPECT_MATRIX_NEAR(test::inverseDynamics(model, Eigen::Vector2d(-kPi / 2, 0), zero, zero, arm.gravity()), zero,
                     3e-14);
  EXPECT_MATRIX_NEAR(test::inverseDynamics(model, zero, zero, zero, arm.gravity()),
                     Eigen::Vector2d((arm.m1 * arm.c1 + arm.m2 * (arm.l1 + arm.c2)) * arm.g, arm.m2 * arm.c2 * arm.g),
                     1e-14);
}

// --- CRBA ---------------------------------------------------------------------------------------------

class RandomRobot : public ::testing::TestWithParam<RobotCase> {
 protected:
  Model<double> model() const { return randomModel<double>(GetParam().options, GetParam().seed); }
};

std::string robotName(const ::testing::TestParamInfo<RobotCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Robots, RandomRobot, ::testing::ValuesIn(robotCases()), robotName);

TEST_P(RandomRobot, CrbaColumnsAreRneaDifferences) {
  const Model<double> m = model();
  const int n = m.dof();
  Random rng(GetParam().seed + 1000);
  for (int trial = 0; trial < 3; ++trial) {
    const State s = test::randomState(m, rng);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Eigen::MatrixXd mass = test::massMatrix(m, s.q);
    Eigen::MatrixXd from_rnea(n, n), from_rnea_moving(n, n);
    const Eigen::VectorXd tau0 = test::inverseDynamics(m, s.q, zero, zero, Eigen::Vector3d::Zero());
    const Eigen::VectorXd tau0_moving = test::inverseDynamics(m, s.q, s.qd, zero, test::standardGravity());
    for (int i = 0; i < n; ++i) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
      from_rnea.col(i) = test::inverseDynamics(m, s.q, zero, e, Eigen::Vector3d::Zero()) - tau0;
      // RNEA is affine in q̈ whatever q̇ and gravity are.
      from_rnea_moving.col(i) = test::inverseDynamics(m, s.q, s.qd, e, test::standardGravity()) - tau0_moving;
    }
    EXPECT_MATRIX_NEAR(tau0, zero, 0.0);
    EXPECT_MATRIX_NEAR(mass, from_rnea, 1e-13);
    EXPECT_MATRIX_NEAR(mass, from_rnea_moving, 1e-12);
  }
}

TEST_P(RandomRobot, MassMatrixIsSymmetricPositiveDefinite) {
  const Model<double> m = model();
  Random rng(GetParam().seed + 2000);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::MatrixXd mass = test::massMatrix(m, test::randomState(m, rng).q);
    EXPECT_EQ((mass - mass.transpose()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(mass).info(), Eigen::Success);
    EXPECT_GT(test::smallestEigenvalue(mass), 1e-6);
  }
}

TEST_P(RandomRobot, RotorInertiaAddsExactlyDOnTheDiagonal) {
  const Model<double> m = model();
  const Model<double> bare = withRotorInertias(m, Eigen::VectorXd::Zero(m.dof()));
  Eigen::VectorXd d(m.dof());
  for (BodyIndex b(0); b < m.dof(); ++b) d[b] = m.rotorInertia(b);
  if (GetParam().options.rotor_inertia_fraction > 0) {
    EXPECT_GT(d.maxCoeff(), 0.0) << "the case should carry rotor inertias";
  }
  Random rng(GetParam().seed + 3000);
  const State s = test::randomState(m, rng);
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(test::massMatrix(m, s.q) - test::massMatrix(bare, s.q)),
                     Eigen::MatrixXd(d.asDiagonal()), 3e-13);
  // RNEA adds d q̈ and nothing else (compared as torques, not as a difference of two large torques,
  // whose rounding depends on the compiler's instruction order).
  EXPECT_MATRIX_NEAR(test::inverseDynamics(m, s.q, s.qd, s.qdd, test::standardGravity()),
                     Eigen::VectorXd(test::inverseDynamics(bare, s.q, s.qd, s.qdd, test::standardGravity()) +
                                     d.cwiseProduct(s.qdd)),
                     1e-12);
}

// --- ABA against CRBA + RNEA --------------------------------------------------------------------------

TEST_P(RandomRobot, AbaIsTheInverseOfRnea) {
  const Model<double> m = model();
  Random rng(GetParam().seed + 4000);
  for (int trial = 0; trial < 4; ++trial) {
    const State s = test::randomState(m, rng);
    const LinkWrenches<double> wrenches = test::randomWrenches(m, rng, trial == 0 ? 0 : 2 + trial);
    const Eigen::Vector3d g = trial == 1 ? Eigen::Vector3d::Zero() : test::standardGravity();
    const Eigen::VectorXd qdd = test::forwardDynamics(m, s.q, s.qd, s.tau, g, wrenches);
    // q̈ = M⁻¹(τ − C), C = RNEA at q̈ = 0 (velocity products, gravity and external wrenches).
    const Eigen::VectorXd bias = test::inverseDynamics(m, s.q, s.qd, Eigen::VectorXd::Zero(m.dof()), g, wrenches);
    const Eigen::VectorXd expected = test::massMatrix(m, s.q).llt().solve(s.tau - bias);
    EXPECT_MATRIX_NEAR(qdd, expected, 1e-10);
    EXPECT_MATRIX_NEAR(test::inverseDynamics(m, s.q, s.qd, qdd, g, wrenches), s.tau, 1e-10);
  }
}

TEST_P(RandomRobot, AbaLeavesTheTrueBodyAccelerationsInTheWorkspace) {
  const Model<double> m = model();
  Random rng(GetParam().seed + 5000);
  const State s = test::randomState(m, rng);
  Workspace<double> ws(m), ws_fk(m);
  Eigen::VectorXd qdd(m.dof());
  ASSERT_TRUE(test::isOk(aba(m, ws, s.q, s.qd, s.tau, test::standardGravity(), qdd)));
  ASSERT_TRUE(test::isOk(forwardKinematics(m, ws_fk, s.q, s.qd, qdd)));
  for (BodyIndex b(0); b < m.dof(); ++b) EXPECT_MATRIX_NEAR(ws.a[b].toVector(), ws_fk.a[b].toVector(), 1e-12) << b;
}

// --- external wrenches and Jacobians together ---------------------------------------------------------

TEST_P(RandomRobot, ExternalWrenchActsThroughTheJacobianTransposeInEveryFrame) {
  const Model<double> m = model();
  Random rng(GetParam().seed + 6000);
  for (int trial = 0; trial < 6; ++trial) {
    const State s = test::randomState(m, rng);
    const Eigen::VectorXd tau_free = test::inverseDynamics(m, s.q, s.qd, s.qdd, test::standardGravity());
    // One wrench at a time, on links of every kind (trial 0: the last link, often a massless tool).
    for (ReferenceFrame frame : {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned}) {
      const LinkIndex link(trial == 0 ? m.linkCount() - 1 : static_cast<int>(rng.uniform(0, 1) * m.linkCount()));
      const Force<double> f(rng.vector3(-10, 10), rng.vector3(-10, 10));
      const LinkWrenches<double> w = {LinkWrench<double>{link, frame, f}};
      const Eigen::VectorXd tau = test::inverseDynamics(m, s.q, s.qd, s.qdd, test::standardGravity(), w);
      const test::Jacobian j = test::jacobianAt(m, s.q, link, frame);
      EXPECT_MATRIX_NEAR(tau, Eigen::VectorXd(tau_free - j.transpose() * f.toVector()), 1e-13)
          << m.linkName(link) << " in " << referenceFrameName(frame);
    }
    // Several at once superpose.
    const LinkWrenches<double> all = test::randomWrenches(m, rng, 6);
    Eigen::VectorXd expected = tau_free;
    for (const auto& w : all) expected -= test::jacobianAt(m, s.q, w.link, w.frame).transpose() * w.wrench.toVector();
    EXPECT_MATRIX_NEAR(test::inverseDynamics(m, s.q, s.qd, s.qdd, test::standardGravity(), all), expected, 1e-13);
  }
}

TEST(ExternalWrench, PureForceOnTheTipOfThePlanar2RInEveryFrame) {
  // A force F = (0, −10, 0) in the world at the tip of the 2R (x = l1 + l2 along link2): the joint
  // torques are τ = −Jᵀ F, with the tip Jacobian known in closed form.
  const Planar2R arm;
  ModelBuilder<double> b;
  b.addLink("base");
  b.addLink("link1", RigidBodyInertia<double>(arm.m1, Eigen::Vector3d(arm.c1, 0, 0), Eigen::Matrix3d::Identity() * 0.1));
  b.addLink("link2", RigidBodyInertia<double>(arm.m2, Eigen::Vector3d(arm.c2, 0, 0), Eigen::Matrix3d::Identity() * 0.1));
  b.addLink("tip");
  b.addJoint("shoulder", JointType::Revolute, "base", "link1", Transform<double>());
  b.addJoint("elbow", JointType::Revolute, "link1", "link2", Transform<double>::fromTranslation(Eigen::Vector3d(arm.l1, 0, 0)));
  const double l2 = 0.4;
  b.addJoint("tip_joint", JointType::Fixed, "link2", "tip", Transform<double>::fromTranslation(Eigen::Vector3d(l2, 0, 0)));
  const Model<double> model = b.build();
  const LinkIndex tip = model.linkIndex("tip");
  const Eigen::Vector2d q(0.4, -1.1), zero(0, 0);
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix2d jxy;  // d(x, y)/dq of the tip
  jxy << -arm.l1 * s1 - l2 * s12, -l2 * s12, arm.l1 * c1 + l2 * c12, l2 * c12;
  const Eigen::Vector2d force_world(0, -10);
  const Eigen::Vector2d expected = -jxy.transpose() * force_world;
  const Eigen::Vector3d p_tip(arm.l1 * c1 + l2 * c12, arm.l1 * s1 + l2 * s12, 0);
  const Eigen::Matrix3d r_tip = rotationZ(q[0] + q[1]);
  const Eigen::Vector3d f3(0, -10, 0);
  const Force<double> in_aligned(f3, Eigen::Vector3d::Zero());
  const Force<double> in_link(r_tip.transpose() * f3, Eigen::Vector3d::Zero());
  const Force<double> in_base(f3, p_tip.cross(f3));  // moment about the root origin
  for (const auto& [frame, f] : {std::pair{ReferenceFrame::BaseAligned, in_aligned}, std::pair{ReferenceFrame::Link, in_link},
                                 std::pair{ReferenceFrame::Base, in_base}}) {
    const Eigen::VectorXd tau = test::inverseDynamics(model, q, zero, zero, Eigen::Vector3d::Zero(),
                                                      {LinkWrench<double>{tip, frame, f}});
    EXPECT_MATRIX_NEAR(tau, expected, 1e-13) << referenceFrameName(frame);
  }
}

// --- energy -------------------------------------------------------------------------------------------

TEST_P(RandomRobot, PowerBalanceWithoutGravity) {
  // dT/dt = q̇ᵀ τ along q(t) = q + q̇ t + ½ q̈ t², with τ = RNEA(q, q̇, q̈), T = ½ q̇ᵀ M q̇ (rotors included).
  const Model<double> m = model();
  Random rng(GetParam().seed + 7000);
  const double h = 1e-5;
  auto kinetic = [&](const State& s, double t) {
    const Eigen::VectorXd q = s.q + s.qd * t + 0.5 * s.qdd * t * t, qd = s.qd + s.qdd * t;
    return 0.5 * qd.dot(test::massMatrix(m, q) * qd);
  };
  for (int trial = 0; trial < 4; ++trial) {
    const State s = test::randomState(m, rng);
    const double power = s.qd.dot(test::inverseDynamics(m, s.q, s.qd, s.qdd, Eigen::Vector3d::Zero()));
    const double dt_dt = (kinetic(s, h) - kinetic(s, -h)) / (2 * h);
    EXPECT_NEAR(dt_dt, power, 1e-7 * (1.0 + std::abs(power) + kinetic(s, 0)));
  }
}

TEST_P(RandomRobot, GravityDoesWorkAtTheRateOfThePotentialEnergy) {
  // At q̇ = 0 and q̈ = 0, τ = G(q) = ∂V/∂q with V = −Σ m_i gᵀ c_i (c_i: centres of mass in the root).
  const Model<double> m = model();
  Random rng(GetParam().seed + 8000);
  auto potential = [&](const Eigen::VectorXd& q) {
    Workspace<double> ws(m);
    EXPECT_TRUE(test::isOk(forwardKinematics(m, ws, q)));
    double v = 0;
    for (BodyIndex b(0); b < m.dof(); ++b) {
      const Transform<double> x = bodyPose(ws, b);
      v -= m.bodyInertia(b).mass() * test::standardGravity().dot(x.rotation() * m.bodyInertia(b).com() + x.translation());
    }
    return v;
  };
  const State s = test::randomState(m, rng);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.dof());
  const Eigen::VectorXd g = test::inverseDynamics(m, s.q, zero, zero, test::standardGravity());
  const double h = 1e-6;
  Eigen::VectorXd grad(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(m.dof(), i) * h;
    grad[i] = (potential(s.q + e) - potential(s.q - e)) / (2 * h);
  }
  EXPECT_MATRIX_NEAR(g, grad, 1e-8);
}

// --- fixed joints -------------------------------------------------------------------------------------

/// base -j1 rev-> l1 -j2 pri-> l2 -jx-> heavy -j4 rev-> l4 -fixed-> tool (massless); jx fixed or revolute.
Model<double> chainWithHeavyLink(JointType jx_type) {
  Random rng(77);
  ModelBuilder<double> b;
  b.addLink("base");
  for (const char* name : {"l1", "l2", "heavy", "l4"}) b.addLink(name, test::randomRigidBodyInertia<double>(rng));
  b.addLink("tool");
  auto origin = [&] { return Transform<double>(rng.rotation(), rng.vector3(-0.4, 0.4)); };
  b.addJoint("j1", JointType::Revolute, "base", "l1", origin(), rng.unitVector());
  b.addJoint("j2", JointType::Prismatic, "l1", "l2", origin(), rng.unitVector());
  b.addJoint("jx", jx_type, "l2", "heavy", origin(), rng.unitVector());
  b.addJoint("j4", JointType::Revolute, "heavy", "l4", origin(), rng.unitVector());
  b.addJoint("jt", JointType::Fixed, "l4", "tool", origin());
  return b.build();
}

TEST(FixedJoints, MergedModelHasTheDynamicsOfTheUnmergedOneHeldAtZero) {
  const Model<double> merged = chainWithHeavyLink(JointType::Fixed);
  const Model<double> full = chainWithHeavyLink(JointType::Revolute);
  ASSERT_EQ(merged.dof(), 3);
  ASSERT_EQ(full.dof(), 4);
  ASSERT_EQ(full.joint(full.jointOfBody(BodyIndex(2))).name, "jx");
  const int shared[] = {0, 1, 3};
  auto expand = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd x(4);
    x << v[0], v[1], 0.0, v[2];
    return x;
  };
  Random rng(78);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = test::randomState(merged, rng);
    const Eigen::MatrixXd m_merged = test::massMatrix(merged, s.q);
    const Eigen::MatrixXd m_full = test::massMatrix(full, expand(s.q));
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(m_merged(a, c), m_full(shared[a], shared[c]), 1e-13);
    const LinkWrenches<double> w = {LinkWrench<double>{merged.linkIndex("heavy"), ReferenceFrame::Link, Force<double>(rng.vector3(), rng.vector3())},
                                    LinkWrench<double>{merged.linkIndex("tool"), ReferenceFrame::Base, Force<double>(rng.vector3(), rng.vector3())}};
    LinkWrenches<double> w_full = w;
    for (auto& x : w_full) x.link = full.linkIndex(merged.linkName(x.link));
    const Eigen::VectorXd tau_merged = test::inverseDynamics(merged, s.q, s.qd, s.qdd, test::standardGravity(), w);
    const Eigen::VectorXd tau_full =
        test::inverseDynamics(full, expand(s.q), expand(s.qd), expand(s.qdd), test::standardGravity(), w_full);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(tau_merged[a], tau_full[shared[a]], 1e-12 * (1 + tau_full.norm()));
    // ABA of the merged model produces accelerations the unmerged one realises with the same torques.
    const Eigen::VectorXd qdd = test::forwardDynamics(merged, s.q, s.qd, s.tau, test::standardGravity(), w);
    const Eigen::VectorXd tau_back =
        test::inverseDynamics(full, expand(s.q), expand(s.qd), expand(qdd), test::standardGravity(), w_full);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(tau_back[shared[a]], s.tau[a], 1e-10);
    // And the tool sits at the same place.
    EXPECT_TRUE(test::poseAt(merged, s.q, merged.linkIndex("tool"))
                    .isApprox(test::poseAt(full, expand(s.q), full.linkIndex("tool")), 1e-13));
  }
}

TEST(FixedJoints, WrenchOnALinkFixedToTheRootDoesNothing) {
  ModelBuilder<double> b;
  Random rng(90);
  b.addLink("base").addLink("pedestal", test::randomRigidBodyInertia<double>(rng));
  b.addLink("l1", test::randomRigidBodyInertia<double>(rng));
  b.addJoint("jp", JointType::Fixed, "base", "pedestal", Transform<double>(rng.rotation(), rng.vector3()));
  b.addJoint("j1", JointType::Revolute, "pedestal", "l1", Transform<double>(rng.rotation(), rng.vector3()), rng.unitVector());
  const Model<double> m = b.build();
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.3), qd = Eigen::VectorXd::Constant(1, -0.5);
  const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(1, 2.0);
  const Eigen::VectorXd tau = test::inverseDynamics(m, q, qd, qdd, test::standardGravity());
  for (ReferenceFrame frame : {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned}) {
    const LinkWrenches<double> w = {LinkWrench<double>{m.linkIndex("pedestal"), frame, Force<double>(rng.vector3(), rng.vector3())}};
    EXPECT_MATRIX_NEAR(test::inverseDynamics(m, q, qd, qdd, test::standardGravity(), w), tau, 0.0);
  }
  EXPECT_MATRIX_NEAR(test::jacobianAt(m, q, m.linkIndex("pedestal"), ReferenceFrame::Base), test::Jacobian::Zero(6, 1), 0.0);
}

}  // namespace
}  // namespace vereshchagin
