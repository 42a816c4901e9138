// Floating bases (free-flyer, planar) and multi-DoF joints (spherical, planar) through the free
// algorithms and the configuration manifold (algorithms/configuration.hpp):
//  - one free rigid body: ABA's q̈ is the Newton–Euler solution, written here twice without the
//    library: classically (m a_c = f + m g, I_c ω̇ + ω × I_c ω = n − c × f) and spatially
//    (a = I⁻¹(τ + I a_g − v ×* I v)), with and without gravity and a joint origin; M = I; RNEA inverts it;
//  - random trees on a free-flyer or a planar base, with spherical and planar joints inside: ABA =
//    M⁻¹(τ − h) (CRBA, RNEA at q̈ = 0), RNEA(ABA(τ)) = τ, M symmetric positive definite and equal
//    column by column to RNEA(q, 0, e_i, 0); the arm block of M and the arm's RNEA torques (base at
//    rest) are the fixed-base arm's; free fall: gravity only adds Rᵀg to the free-flyer's linear q̈;
//  - momentum (no gravity, no wrenches): d/dt of the total spatial momentum Σ X*_0l I_l v_l, from
//    ABA's q̈, is the free-flyer's own wrench X* τ_root (zero when τ_root = 0, whatever the other
//    torques); 1,000 steps of semi-implicit Euler and of a fourth-order Runge–Kutta–Munthe-Kaas
//    integrator (q moved by `integrate`) keep momentum and energy to the integrator's order: the
//    drift shrinks ≈ 2× (Euler) and ≈ 16× (RK4) when dt is halved;
//  - a heavy base: as the base's inertia grows to 10⁶ times, the arm's q̈ tends to the fixed-base arm's;
//  - the manifold: integrate/difference round trips, difference(q, q ⊕ v dt) = v dt, one-parameter
//    subgroups, the free-flyer's exponential against an independent ODE solution of Ġ = G ξ̂,
//    neutral = the fixed-base model at 0, random configurations unit; d/dt of FK poses along
//    integrate = linkVelocity = J v in the three frames, and J̇q̇ = d/dt (J v) along the motion;
//  - bad input: q of length nv, q̇ / τ of length nq, non-unit quaternions (row = qw's index) in the
//    kinematics and dynamics and in integrate/difference, normalisation within the tolerance, a
//    floating joint below the root (the error names it), rotor inertia on a multi-DoF joint;
//  - nothing allocates.
// Worst errors seen are printed by the tests ([ floating ] lines) and quoted in the report.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/matrix_compare.hpp"
#include "support/no_allocation.hpp"
#include "support/robot_cases.hpp"

namespace vereshchagin {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using test::failedWith;
using test::isOk;
using test::modelErrorOf;
using test::Random;
using test::randomMultiDofTree;

const Eigen::Vector3d kNoGravity = Eigen::Vector3d::Zero();
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);
constexpr ReferenceFrame kFrames[] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};

double relErr(const MatrixXd& a, const MatrixXd& e) {
  const double scale = std::max({1.0, a.cwiseAbs().maxCoeff(), e.cwiseAbs().maxCoeff()});
  return (a - e).cwiseAbs().maxCoeff() / scale;
}

// --- spatial algebra of our own ([linear; angular]), independent of the library ---------------------

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

/// The rotation of a quaternion (w, x, y, z), normalised first.
Eigen::Matrix3d rotationOf(const Eigen::Vector4d& quaternion) {
  const Eigen::Vector4d q = quaternion.normalized();
  const double w = q(0);
  const Eigen::Vector3d u = q.tail<3>();
  return (w * w - u.squaredNorm()) * Eigen::Matrix3d::Identity() + 2.0 * u * u.transpose() + 2.0 * w * hat(u);
}

/// Spatial inertia at the frame origin: [m 1, m [c]×ᵀ; m [c]×, I_c + m [c]×[c]×ᵀ].
Mat6 spatialInertia(const RigidBodyInertia<double>& body) {
  const double m = body.mass();
  const Eigen::Matrix3d cx = hat(body.com());
  Mat6 i;
  i << m * Eigen::Matrix3d::Identity(), m * cx.transpose(), m * cx, body.inertiaAboutCom() + m * cx * cx.transpose();
  return i;
}

/// v ×* f.
Vec6 crossForce(const Vec6& v, const Vec6& f) {
  Vec6 r;
  r << v.tail<3>().cross(f.head<3>()), v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return r;
}

/// v × m (motion vectors): the Lie bracket of se(3) in these coordinates.
Vec6 crossMotion(const Vec6& v, const Vec6& m) {
  Vec6 r;
  r << v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>()), v.tail<3>().cross(m.tail<3>());
  return r;
}

/// X*: a force in frame B to frame A, for B's pose (R, p) in A.
Mat6 forceTransform(const Eigen::Matrix3d& r, const Eigen::Vector3d& p) {
  Mat6 x = Mat6::Zero();
  x.topLeftCorner<3, 3>() = r;
  x.bottomLeftCorner<3, 3>() = hat(p) * r;
  x.bottomRightCorner<3, 3>() = r;
  return x;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return test::veeOfSkewPart(m); }

// --- models ---------------------------------------------------------------------------------------

/// A physical body with a general rotational inertia (random principal axes) and a COM offset.
RigidBodyInertia<double> generalBody(Random& rng) {
  const double mass = rng.uniform(0.5, 5.0);
  const Eigen::Vector3d s(mass * rng.uniform(0.005, 0.06), mass * rng.uniform(0.005, 0.06), mass * rng.uniform(0.005, 0.06));
  const Eigen::Vector3d moments(s(1) + s(2), s(0) + s(2), s(0) + s(1));
  const Eigen::Matrix3d r = rng.rotation();
  const Eigen::Matrix3d ic = r * moments.asDiagonal() * r.transpose();
  return RigidBodyInertia<double>(mass, rng.vector3(-0.3, 0.3), Eigen::Matrix3d(0.5 * (ic + ic.transpose())));
}

/// A massless link `root` and one body on a free-flyer "free" whose joint frame sits at `origin`.
Model<double> freeBody(const RigidBodyInertia<double>& body, const Transform<double>& origin,
                       const std::string& root = "world") {
  ModelBuilder<double> b;
  b.addLink(root);
  b.addLink("body", body);
  b.addJoint("free", JointType::Floating, root, "body", origin);
  return b.build();
}

struct Robot {
  std::string name;
  Model<double> fixed;  ///< the tree as built
  Model<double> model;  ///< on its root joint
  RootJoint root;
};

Robot makeRobot(const std::string& name, const Model<double>& tree, RootJoint root) {
  return Robot{name, tree, withRootJoint(tree, root), root};
}

const std::vector<Robot>& robots() {
  static const std::vector<Robot> all = {
      makeRobot("free_tree8", randomMultiDofTree(8, 301, 0.0, false), RootJoint::FreeFlyer),
      makeRobot("free_tree12_rotors", randomMultiDofTree(12, 302, 0.4, false), RootJoint::FreeFlyer),
      makeRobot("free_tree10_spherical_planar", randomMultiDofTree(10, 303, 0.3, true), RootJoint::FreeFlyer),
      makeRobot("planar_tree8", randomMultiDofTree(8, 304, 0.0, false), RootJoint::Planar),
      makeRobot("planar_chain7_spherical_planar", randomMultiDofTree(7, 305, 0.2, true, false), RootJoint::Planar),
  };
  return all;
}

struct State {
  VectorXd q, v, tau;
};

State floatingState(const Model<double>& model, Random& rng, double speed = 1.5) {
  State s;
  s.q = randomConfiguration(model, rng.engine());
  s.v = rng.matrix(model.nv(), 1, -speed, speed);
  s.tau = rng.matrix(model.nv(), 1, -10.0, 10.0);
  return s;
}

/// max |a − b| over q, each quaternion of b first given the sign of a's (q and −q are one rotation).
double configurationDistance(const Model<double>& model, const VectorXd& a, VectorXd b) {
  for (JointIndex j(0); j < model.jointCount(); ++j) {
    const JointType t = model.joint(j).type;
    if (!hasQuaternion(t)) continue;
    const int k = model.configurationIndexOfJoint(j) + quaternionOffset(t);
    if (a.segment<4>(k).dot(b.segment<4>(k)) < 0.0) b.segment<4>(k) *= -1.0;
  }
  return (a - b).cwiseAbs().maxCoeff();
}

/// Largest |‖quaternion‖ − 1| in q.
double worstQuaternionNorm(const Model<double>& model, const VectorXd& q) {
  double worst = 0.0;
  for (JointIndex j(0); j < model.jointCount(); ++j) {
    const JointType t = model.joint(j).type;
    if (hasQuaternion(t))
      worst = std::max(worst, std::abs(q.segment<4>(model.configurationIndexOfJoint(j) + quaternionOffset(t)).norm() - 1.0));
  }
  return worst;
}

VectorXd forwardDynamics(const Model<double>& model, Workspace<double>& ws, const VectorXd& q, const VectorXd& v,
                         const VectorXd& tau, const Eigen::Vector3d& gravity) {
  VectorXd qdd(model.nv());
  EXPECT_TRUE(isOk(aba(model, ws, q, v, tau, gravity, qdd)));
  return qdd;
}

void printWorst(const char* what, double value) { std::printf("[ floating ] %-60s %.2e\n", what, value); }

// --- the model's sizes and names ------------------------------------------------------------------

TEST(FloatingBaseModel, SizesNamesAndIndices) {
  const Robot& r = robots()[2];  // free-flyer, spherical joint_2, planar joint_4
  const Model<double>& m = r.model;
  EXPECT_EQ(m.nv(), r.fixed.nv() + 6);
  EXPECT_EQ(m.nq(), r.fixed.nq() + 7);
  EXPECT_EQ(r.fixed.nq(), r.fixed.nv() + 1);  // the spherical joint's quaternion
  EXPECT_EQ(m.dof(), m.nv());
  const JointIndex root = m.jointIndex("root_joint");
  EXPECT_EQ(m.joint(root).type, JointType::Floating);
  EXPECT_EQ(m.rootLinkName(), "world");
  EXPECT_EQ(m.configurationIndexOfJoint(root), 0);
  EXPECT_EQ(m.bodyOfJoint(root).value(), 0);
  const std::vector<std::string> v_names = m.jointNames(), q_names = m.configurationNames();
  ASSERT_EQ(static_cast<int>(v_names.size()), m.nv());
  ASSERT_EQ(static_cast<int>(q_names.size()), m.nq());
  const std::vector<std::string> root_v = {"root_joint.vx", "root_joint.vy", "root_joint.vz",
                                           "root_joint.wx", "root_joint.wy", "root_joint.wz"};
  const std::vector<std::string> root_q = {"root_joint.x",  "root_joint.y",  "root_joint.z", "root_joint.qw",
                                           "root_joint.qx", "root_joint.qy", "root_joint.qz"};
  EXPECT_EQ(std::vector<std::string>(v_names.begin(), v_names.begin() + 6), root_v);
  EXPECT_EQ(std::vector<std::string>(q_names.begin(), q_names.begin() + 7), root_q);
  const JointIndex ball = m.jointIndex("joint_2"), plane = m.jointIndex("joint_4");
  EXPECT_EQ(q_names[m.configurationIndexOfJoint(ball)], "joint_2.qw");
  EXPECT_EQ(v_names[m.bodyOfJoint(ball)], "joint_2.wx");
  EXPECT_EQ(v_names[m.bodyOfJoint(plane) + 2], "joint_4.theta");
  EXPECT_EQ(q_names[m.configurationIndexOfJoint(plane) + 2], "joint_4.theta");
  // Every movable joint once, in model order; the fixed-base model's followed by nothing else.
  const std::vector<std::string> movable = m.movableJointNames();
  EXPECT_EQ(static_cast<int>(movable.size()), m.movableJointCount());
  EXPECT_EQ(m.movableJointCount(), r.fixed.movableJointCount() + 1);
  EXPECT_EQ(movable.front(), "root_joint");
  // q and q̇ of the floating model are the root joint's, then the fixed-base model's, in its order.
  const std::vector<std::string> fixed_q = r.fixed.configurationNames();
  EXPECT_EQ(std::vector<std::string>(q_names.begin() + 7, q_names.end()), fixed_q);
  // Planar base: three coordinates x, y, theta.
  const Model<double>& p = robots()[3].model;
  EXPECT_EQ(p.nq(), robots()[3].fixed.nq() + 3);
  EXPECT_EQ(p.nv(), robots()[3].fixed.nv() + 3);
  EXPECT_EQ(p.jointNames()[2], "root_joint.theta");
  EXPECT_EQ(jointVelocitySize(JointType::Floating), 6);
  EXPECT_EQ(jointConfigurationSize(JointType::Floating), 7);
  EXPECT_EQ(jointConfigurationSize(JointType::Spherical), 4);
  EXPECT_EQ(jointConfigurationSize(JointType::Planar), 3);
}

// --- 1. one free rigid body -----------------------------------------------------------------------

TEST(FloatingFreeBody, AbaIsTheNewtonEulerSolution) {
  Random rng(11);
  double worst_classical = 0.0, worst_spatial = 0.0, worst_mass = 0.0, worst_rnea = 0.0, worst_pose = 0.0;
  for (int trial = 0; trial < 36; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const RigidBodyInertia<double> body = generalBody(rng);
    const bool with_origin = trial % 2 == 1;
    const Transform<double> origin =
        with_origin ? Transform<double>(rng.rotation(), rng.vector3(-1.0, 1.0)) : Transform<double>();
    const Model<double> model = freeBody(body, origin);
    ASSERT_EQ(model.nq(), 7);
    ASSERT_EQ(model.nv(), 6);
    VectorXd q(7);
    q.head<3>() = rng.vector3(-2.0, 2.0);
    q.tail<4>() = rng.unitQuaternion();
    const VectorXd v = rng.matrix(6, 1, -2.0, 2.0);
    const VectorXd tau = rng.matrix(6, 1, -10.0, 10.0);  // the wrench [f; n] on the body, body frame
    const Eigen::Vector3d gravity =
        trial % 3 == 0 ? kNoGravity : (trial % 3 == 1 ? kGravity : Eigen::Vector3d(rng.vector3(-10.0, 10.0)));

    // The body's pose: origin · (R(quaternion), position).
    const Eigen::Matrix3d r_world_body = origin.rotation() * rotationOf(q.tail<4>());
    const Eigen::Vector3d p_world_body = origin.rotation() * q.head<3>() + origin.translation();
    const Transform<double> pose = test::poseAt(model, q, model.linkIndex("body"));
    worst_pose = std::max({worst_pose, relErr(pose.rotation(), r_world_body), relErr(pose.translation(), p_world_body)});
    EXPECT_MATRIX_NEAR(pose.rotation(), r_world_body, 1e-14);
    EXPECT_MATRIX_NEAR(pose.translation(), p_world_body, 1e-14);

    // Classical Newton–Euler in body axes: m a_c = f + m g, I_c ω̇ + ω × I_c ω = n − c × f.
    const double m = body.mass();
    const Eigen::Vector3d& c = body.com();
    const Eigen::Matrix3d& ic = body.inertiaAboutCom();
    const Eigen::Vector3d vo = v.head<3>(), w = v.tail<3>(), f = tau.head<3>(), n = tau.tail<3>();
    const Eigen::Vector3d g_body = r_world_body.transpose() * gravity;
    const Eigen::Vector3d w_dot = ic.inverse() * (n - c.cross(f) - w.cross(ic * w));
    const Eigen::Vector3d a_com = f / m + g_body;
    // Spatial acceleration (body frame) from the classical one of the COM: a_c = α + ω × v_o + ω̇ × c + ω × (ω × c).
    Vec6 classical;
    classical << a_com - w.cross(vo) - w_dot.cross(c) - w.cross(w.cross(c)), w_dot;

    // Spatial Newton–Euler: a = I⁻¹(τ + I a_g − v ×* I v), a_g = [Rᵀ g; 0].
    const Mat6 inertia = spatialInertia(body);
    Vec6 a_g;
    a_g << g_body, Eigen::Vector3d::Zero();
    const Vec6 spatial = inertia.inverse() * (Vec6(tau) + inertia * a_g - crossForce(v, inertia * v));

    Workspace<double> ws(model);
    const VectorXd qdd = forwardDynamics(model, ws, q, v, tau, gravity);
    EXPECT_MATRIX_NEAR(qdd, classical, 1e-13);
    EXPECT_MATRIX_NEAR(qdd, spatial, 1e-13);
    worst_classical = std::max(worst_classical, relErr(qdd, classical));
    worst_spatial = std::max(worst_spatial, relErr(qdd, spatial));
    // The body's true acceleration in its own frame is q̈ (S = 1, no velocity product at the root).
    EXPECT_MATRIX_NEAR(linkAcceleration(model, ws, model.linkIndex("body"), ReferenceFrame::Link, AccelerationKind::Spatial)
                           .toVector(),
                       qdd, 1e-14);
    // The velocity is the body's own twist.
    ASSERT_TRUE(isOk(forwardKinematics(model, ws, q, v)));
    EXPECT_MATRIX_NEAR(linkVelocity(model, ws, model.linkIndex("body"), ReferenceFrame::Link).toVector(), v, 1e-15);

    // M is the body's spatial inertia; RNEA gives τ back.
    const MatrixXd mass = test::massMatrix(model, q);
    EXPECT_MATRIX_NEAR(mass, inertia, 1e-14);
    worst_mass = std::max(worst_mass, relErr(mass, inertia));
    const VectorXd tau_back = test::inverseDynamics(model, q, v, classical, gravity);
    EXPECT_MATRIX_NEAR(tau_back, tau, 1e-12);
    worst_rnea = std::max(worst_rnea, relErr(tau_back, tau));
  }
  printWorst("free body: ABA vs classical Newton-Euler", worst_classical);
  printWorst("free body: ABA vs spatial Newton-Euler", worst_spatial);
  printWorst("free body: CRBA vs spatial inertia", worst_mass);
  printWorst("free body: RNEA(Newton-Euler a) vs tau", worst_rnea);
  printWorst("free body: FK pose vs origin*(R(q),p)", worst_pose);
}

// --- 2. random floating-base trees -----------------------------------------------------------------

TEST(FloatingTrees, AbaCrbaRneaAgree) {
  double worst_aba = 0.0, worst_rnea = 0.0, worst_columns = 0.0, worst_fall = 0.0, min_eig = INFINITY;
  for (const Robot& robot : robots()) {
    SCOPED_TRACE(robot.name);
    const Model<double>& model = robot.model;
    const int nv = model.nv();
    Random rng(500 + static_cast<std::uint32_t>(nv));
    Workspace<double> ws(model);
    for (int trial = 0; trial < 4; ++trial) {
      SCOPED_TRACE("trial " + std::to_string(trial));
      const State s = floatingState(model, rng);
      const Eigen::Vector3d gravity = trial % 2 ? kGravity : Eigen::Vector3d(rng.vector3(-10.0, 10.0));
      const LinkWrenches<double> wrenches = test::randomWrenches(model, rng, 3);
      MatrixXd mass(nv, nv);
      ASSERT_TRUE(isOk(crba(model, ws, s.q, mass)));
      EXPECT_EQ((mass - mass.transpose()).cwiseAbs().maxCoeff(), 0.0) << "M is not symmetric";
      const double smallest = test::smallestEigenvalue(mass);
      EXPECT_GT(smallest, 0.0) << "M is not positive definite";
      min_eig = std::min(min_eig, smallest / mass.diagonal().maxCoeff());
      // Column i of M is RNEA(q, 0, e_i) without gravity.
      MatrixXd columns(nv, nv);
      VectorXd col(nv);
      for (int i = 0; i < nv; ++i) {
        ASSERT_TRUE(isOk(rnea(model, ws, s.q, VectorXd::Zero(nv), VectorXd::Unit(nv, i), kNoGravity, col)));
        columns.col(i) = col;
      }
      EXPECT_MATRIX_NEAR(columns, mass, 1e-13);
      worst_columns = std::max(worst_columns, relErr(columns, mass));
      // ABA = M⁻¹(τ − h), h = RNEA(q, q̇, 0).
      VectorXd h(nv), qdd(nv), tau_back(nv);
      ASSERT_TRUE(isOk(rnea(model, ws, s.q, s.v, VectorXd::Zero(nv), gravity, wrenches, h)));
      ASSERT_TRUE(isOk(aba(model, ws, s.q, s.v, s.tau, gravity, wrenches, qdd)));
      const VectorXd expected = mass.llt().solve(s.tau - h);
      EXPECT_MATRIX_NEAR(qdd, expected, 1e-12);
      worst_aba = std::max(worst_aba, relErr(qdd, expected));
      ASSERT_TRUE(isOk(rnea(model, ws, s.q, s.v, qdd, gravity, wrenches, tau_back)));
      EXPECT_MATRIX_NEAR(tau_back, s.tau, 1e-12);
      worst_rnea = std::max(worst_rnea, relErr(tau_back, s.tau));

      // Free fall: with a free-flyer, gravity adds Rᵀ g to the base's linear acceleration and nothing else.
      if (robot.root == RootJoint::FreeFlyer) {
        const VectorXd qdd_g = forwardDynamics(model, ws, s.q, s.v, s.tau, gravity);
        VectorXd qdd_0 = forwardDynamics(model, ws, s.q, s.v, s.tau, kNoGravity);
        qdd_0.head<3>() += rotationOf(s.q.segment<4>(3)).transpose() * gravity;
        EXPECT_MATRIX_NEAR(qdd_g, qdd_0, 1e-12);
        worst_fall = std::max(worst_fall, relErr(qdd_g, qdd_0));
      }
    }
  }
  printWorst("trees: ABA vs M^-1 (tau - h)", worst_aba);
  printWorst("trees: RNEA(ABA(tau)) vs tau", worst_rnea);
  printWorst("trees: CRBA vs RNEA columns", worst_columns);
  printWorst("trees: free fall (gravity only moves the base)", worst_fall);
  printWorst("trees: smallest eigenvalue of M / largest diagonal (> 0)", min_eig);
}

// The arm part of the floating model is the fixed-base model: M's arm block at any base pose, and the
// arm torques of RNEA with the base at rest (gravity seen in the base frame).
TEST(FloatingTrees, ArmBlockIsTheFixedBaseModel) {
  double worst_mass = 0.0, worst_tau = 0.0;
  for (const Robot& robot : robots()) {
    SCOPED_TRACE(robot.name);
    const Model<double>& model = robot.model;
    const int base_v = robot.root == RootJoint::FreeFlyer ? 6 : 3;
    const int n = robot.fixed.nv();
    Random rng(600 + static_cast<std::uint32_t>(n));
    for (int trial = 0; trial < 3; ++trial) {
      const State s = floatingState(model, rng);
      const VectorXd q_arm = s.q.tail(robot.fixed.nq());
      VectorXd v = s.v, a = rng.matrix(model.nv(), 1, -3.0, 3.0);
      v.head(base_v).setZero();
      a.head(base_v).setZero();
      const MatrixXd m_float = test::massMatrix(model, s.q), m_fixed = test::massMatrix(robot.fixed, q_arm);
      EXPECT_MATRIX_NEAR(m_float.bottomRightCorner(n, n), m_fixed, 1e-12);
      worst_mass = std::max(worst_mass, relErr(m_float.bottomRightCorner(n, n), m_fixed));
      // Gravity in the base frame: R_world,base of the root joint.
      Eigen::Matrix3d r_base;
      if (robot.root == RootJoint::FreeFlyer) {
        r_base = rotationOf(s.q.segment<4>(3));
      } else {
        r_base = Eigen::AngleAxisd(s.q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
      }
      const Eigen::Vector3d g = rng.vector3(-10.0, 10.0);
      const VectorXd tau_float = test::inverseDynamics(model, s.q, v, a, g);
      const VectorXd tau_fixed =
          test::inverseDynamics(robot.fixed, q_arm, v.tail(n), a.tail(n), Eigen::Vector3d(r_base.transpose() * g));
      EXPECT_MATRIX_NEAR(tau_float.tail(n), tau_fixed, 1e-11);
      worst_tau = std::max(worst_tau, relErr(tau_float.tail(n), tau_fixed));
    }
  }
  printWorst("arm block of M vs fixed-base M", worst_mass);
  printWorst("arm torques (base at rest) vs fixed-base RNEA", worst_tau);
}

// --- 3. momentum --------------------------------------------------------------------------------------

/// Total spatial momentum Σ X*_0l I_l v_l in the root frame, over every link's own inertia (after
/// forwardKinematics(q, v)), and, with `rate`, Σ X*_0l (I_l a_l + v_l ×* I_l v_l) (after
/// forwardKinematics(q, v, a)); `scale` gets the largest entry of any term.
Vec6 totalMomentum(const Model<double>& model, const Workspace<double>& ws, Vec6* rate = nullptr,
                   double* scale = nullptr) {
  Vec6 h = Vec6::Zero();
  if (rate) rate->setZero();
  for (LinkIndex l(0); l < model.linkCount(); ++l) {
    if (model.linkInertia(l).mass() == 0.0) continue;
    const Mat6 inertia = spatialInertia(model.linkInertia(l));
    const Transform<double> pose = linkPose(model, ws, l);
    const Mat6 x = forceTransform(pose.rotation(), pose.translation());
    const Vec6 v = linkVelocity(model, ws, l, ReferenceFrame::Link).toVector();
    h += x * inertia * v;
    if (rate) {
      const Vec6 a = linkAcceleration(model, ws, l, ReferenceFrame::Link, AccelerationKind::Spatial).toVector();
      const Vec6 term = x * (inertia * a + crossForce(v, inertia * v));
      *rate += term;
      if (scale) *scale = std::max(*scale, term.cwiseAbs().maxCoeff());
    }
  }
  return h;
}

/// Kinetic energy Σ ½ v_lᵀ I_l v_l over the links, plus the rotors' ½ d q̇² (after forwardKinematics(q, v)).
double kineticEnergy(const Model<double>& model, const Workspace<double>& ws, const VectorXd& v_joints) {
  double e = 0.0;
  for (BodyIndex b(0); b < model.dof(); ++b) e += 0.5 * model.rotorInertia(b) * v_joints[b] * v_joints[b];
  for (LinkIndex l(0); l < model.linkCount(); ++l) {
    if (model.linkInertia(l).mass() == 0.0) continue;
    const Vec6 v = linkVelocity(model, ws, l, ReferenceFrame::Link).toVector();
    e += 0.5 * v.dot(spatialInertia(model.linkInertia(l)) * v);
  }
  return e;
}

TEST(FloatingMomentum, RateIsTheFreeFlyersWrench) {
  double worst_zero = 0.0, worst_wrench = 0.0;
  for (const Robot& robot : robots()) {
    if (robot.root != RootJoint::FreeFlyer) continue;
    SCOPED_TRACE(robot.name);
    const Model<double>& model = robot.model;
    Random rng(700 + static_cast<std::uint32_t>(model.nv()));
    Workspace<double> ws(model);
    for (int trial = 0; trial < 6; ++trial) {
      SCOPED_TRACE("trial " + std::to_string(trial));
      State s = floatingState(model, rng);
      const bool root_free = trial % 2 == 0;  // τ_root = 0: momentum conserved
      if (root_free) s.tau.head<6>().setZero();
      const VectorXd qdd = forwardDynamics(model, ws, s.q, s.v, s.tau, kNoGravity);
      ASSERT_TRUE(isOk(forwardKinematics(model, ws, s.q, s.v, qdd)));
      Vec6 rate;
      double scale = 1.0;
      totalMomentum(model, ws, &rate, &scale);
      // τ_root is the wrench on the root link in its own frame: in the world, X*_world,root τ_root.
      const Transform<double> root_pose = linkPose(model, ws, model.linkIndex(robot.fixed.rootLinkName()));
      const Vec6 expected = forceTransform(root_pose.rotation(), root_pose.translation()) * s.tau.head<6>();
      const double error = (rate - expected).cwiseAbs().maxCoeff() / std::max(scale, expected.cwiseAbs().maxCoeff());
      EXPECT_LE(error, 1e-12) << "dh/dt = " << rate.transpose() << ", expected " << expected.transpose();
      (root_free ? worst_zero : worst_wrench) = std::max(root_free ? worst_zero : worst_wrench, error);
    }
  }
  printWorst("momentum: |dh/dt| / largest term, tau_root = 0", worst_zero);
  printWorst("momentum: dh/dt vs X* tau_root, relative", worst_wrench);
}

/// Increment rate of q = q0 ⊕ δ for the velocity v: dexp⁻¹_{−δ}(v) = v + ½[δ, v] + 1/12 [δ, [δ, v]]
/// + O(δ⁴), per joint with its group's bracket (se(3) for a free-flyer, so(3) for a spherical joint,
/// zero for the additive coordinates): exact enough for a fourth-order Munthe-Kaas method.
VectorXd incrementRate(const Model<double>& model, const VectorXd& delta, const VectorXd& v) {
  VectorXd out = v;
  for (JointIndex j(0); j < model.jointCount(); ++j) {
    const JointType t = model.joint(j).type;
    const int b = model.bodyOfJoint(j).value();
    if (t == JointType::Floating) {
      const Vec6 d = delta.segment<6>(b), x = v.segment<6>(b);
      const Vec6 once = crossMotion(d, x);
      out.segment<6>(b) += 0.5 * once + crossMotion(d, once) / 12.0;
    } else if (t == JointType::Spherical) {
      const Eigen::Vector3d d = delta.segment<3>(b), x = v.segment<3>(b);
      const Eigen::Vector3d once = d.cross(x);
      out.segment<3>(b) += 0.5 * once + d.cross(once) / 12.0;
    }
  }
  return out;
}

struct Drift {
  double momentum = 0.0, energy = 0.0;
};

/// Integrates the passive system (τ = 0, no gravity) for `steps` steps of dt; returns the largest
/// relative change of the momentum and of the kinetic energy along the way.
Drift integrateAndMeasure(const Model<double>& model, VectorXd q, VectorXd v, double dt, int steps, bool rk4) {
  Workspace<double> ws(model);
  const VectorXd tau = VectorXd::Zero(model.nv());
  auto f = [&](const VectorXd& qq, const VectorXd& vv) { return forwardDynamics(model, ws, qq, vv, tau, kNoGravity); };
  auto measure = [&](const VectorXd& qq, const VectorXd& vv, Vec6& h, double& e) {
    EXPECT_TRUE(isOk(forwardKinematics(model, ws, qq, vv)));
    h = totalMomentum(model, ws);
    e = kineticEnergy(model, ws, vv);
  };
  Vec6 h0, h;
  double e0 = 0.0, e = 0.0;
  measure(q, v, h0, e0);
  Drift drift;
  for (int k = 1; k <= steps; ++k) {
    if (!rk4) {  // semi-implicit Euler
      v += dt * f(q, v);
      q = integrate(model, q, v, dt);
    } else {  // RKMK4: stages at q ⊕ δ, δ̇ = dexp⁻¹(v)
      const VectorXd k1v = f(q, v), k1d = v;
      const VectorXd d2 = 0.5 * dt * k1d, v2 = v + 0.5 * dt * k1v;
      const VectorXd k2v = f(integrate(model, q, d2, 1.0), v2), k2d = incrementRate(model, d2, v2);
      const VectorXd d3 = 0.5 * dt * k2d, v3 = v + 0.5 * dt * k2v;
      const VectorXd k3v = f(integrate(model, q, d3, 1.0), v3), k3d = incrementRate(model, d3, v3);
      const VectorXd d4 = dt * k3d, v4 = v + dt * k3v;
      const VectorXd k4v = f(integrate(model, q, d4, 1.0), v4), k4d = incrementRate(model, d4, v4);
      q = integrate(model, q, VectorXd(dt / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d)), 1.0);
      v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    if (k % 10 == 0 || k == steps) {
      measure(q, v, h, e);
      drift.momentum = std::max(drift.momentum, (h - h0).norm() / h0.norm());
      drift.energy = std::max(drift.energy, std::abs(e - e0) / e0);
    }
  }
  return drift;
}

TEST(FloatingMomentum, IntegrationConservesItToTheIntegratorsOrder) {
  // Two free-flyer trees, one with rotor inertias, one with spherical and planar joints; passive, no gravity.
  for (int which : {1, 2}) {
    const Robot& robot = robots()[which];
    SCOPED_TRACE(robot.name);
    int rotors = 0;
    for (BodyIndex b(0); b < robot.model.dof(); ++b) rotors += robot.model.rotorInertia(b) > 0.0 ? 1 : 0;
    if (which == 1) EXPECT_GT(rotors, 0) << "this robot should have rotor inertias";
    Random rng(800 + static_cast<std::uint32_t>(which));
    const State s = floatingState(robot.model, rng, 1.0);
    struct Run {
      const char* name;
      bool rk4;
      double dt;
      double min_ratio, max_ratio;  // drift(dt) / drift(dt / 2)
    };
    for (const Run& run : {Run{"semi-implicit Euler", false, 2e-3, 1.6, 2.6}, Run{"RKMK4", true, 2e-2, 10.0, 24.0}}) {
      SCOPED_TRACE(run.name);
      const Drift coarse = integrateAndMeasure(robot.model, s.q, s.v, run.dt, 1000, run.rk4);
      const Drift fine = integrateAndMeasure(robot.model, s.q, s.v, run.dt / 2, 2000, run.rk4);
      const double ratio_h = coarse.momentum / fine.momentum, ratio_e = coarse.energy / fine.energy;
      std::printf("[ floating ] %s %s: 1000 x dt %.0e: momentum drift %.2e, energy %.2e; 2000 x dt/2: %.2e, %.2e "
                  "(ratios %.2f, %.2f)\n",
                  robot.name.c_str(), run.name, run.dt, coarse.momentum, coarse.energy, fine.momentum, fine.energy,
                  ratio_h, ratio_e);
      EXPECT_LT(coarse.momentum, run.rk4 ? 1e-5 : 5e-2);
      EXPECT_GE(ratio_h, run.min_ratio);
      EXPECT_LE(ratio_h, run.max_ratio);
      EXPECT_GE(ratio_e, run.min_ratio);
      EXPECT_LE(ratio_e, run.max_ratio);
    }
  }
}

// --- 4. a heavy base ------------------------------------------------------------------------------------

TEST(FloatingHeavyBase, ArmAccelerationsTendToTheFixedBaseArm) {
  for (bool tree : {false, true}) {
    SCOPED_TRACE(tree ? "tree" : "chain");
    const Model<double> arm = randomMultiDofTree(tree ? 8 : 6, tree ? 402 : 401, 0.3, false, tree);
    const int n = arm.nv();
    Random rng(403);
    const State s = floatingState(arm, rng);
    Workspace<double> ws_arm(arm);
    const VectorXd qdd_fixed = forwardDynamics(arm, ws_arm, s.q, s.v, s.tau, kNoGravity);
    VectorXd q_base(7);
    q_base << rng.vector3(-1.0, 1.0), rng.unitQuaternion();
    std::vector<double> errors, base_accelerations;
    for (double scale : {1.0, 1e2, 1e4, 1e6}) {
      ModelBuilder<double> b;
      for (auto l : arm.linkDescriptions()) {
        if (l.name == arm.rootLinkName())
          l.inertia = RigidBodyInertia<double>(scale * l.inertia.mass(), l.inertia.com(), scale * l.inertia.inertiaAboutCom());
        b.addLink(l);
      }
      for (const auto& j : arm.jointDescriptions()) b.addJoint(j);
      const Model<double> floating = withRootJoint(b.build(), RootJoint::FreeFlyer);
      VectorXd q(7 + n), v = VectorXd::Zero(6 + n), tau = VectorXd::Zero(6 + n);
      q << q_base, s.q;
      v.tail(n) = s.v;
      tau.tail(n) = s.tau;
      Workspace<double> ws(floating);
      const VectorXd qdd = forwardDynamics(floating, ws, q, v, tau, kNoGravity);
      errors.push_back(relErr(qdd.tail(n), qdd_fixed));
      base_accelerations.push_back(qdd.head<6>().norm());
      std::printf("[ floating ] heavy base (%s), base inertia x %.0e: |qdd_arm - qdd_fixed| rel %.2e, |qdd_base| %.2e\n",
                  tree ? "tree" : "chain", scale, errors.back(), base_accelerations.back());
    }
    EXPECT_GT(errors[0], 1e-2) << "a light base should change the arm's accelerations";
    for (std::size_t k = 1; k < errors.size(); ++k) {
      EXPECT_LT(errors[k], errors[k - 1]) << "scale step " << k;
      EXPECT_LT(base_accelerations[k], base_accelerations[k - 1]) << "scale step " << k;
    }
    // Once the base outweighs the arm the difference falls as 1/scale: > 30× from 10² to 10⁴, and
    // 100× (err · scale constant within 20 %) from 10⁴ to 10⁶.
    EXPECT_GT(errors[1] / errors[2], 30.0);
    EXPECT_GT(base_accelerations[1] / base_accelerations[2], 30.0);
    EXPECT_GT(errors[2] / errors[3], 80.0);
    EXPECT_LT(errors[2] / errors[3], 120.0);
    EXPECT_GT(base_accelerations[2] / base_accelerations[3], 80.0);
    EXPECT_LT(base_accelerations[2] / base_accelerations[3], 120.0);
    EXPECT_LT(errors.back(), 5e-5);
    EXPECT_LT(base_accelerations.back(), 1e-3);
  }
}

// --- 5. the configuration manifold -------------------------------------------------------------------

TEST(FloatingConfiguration, IntegrateAndDifferenceAreInverse) {
  double worst_diff = 0.0, worst_round = 0.0, worst_group = 0.0, worst_norm = 0.0;
  for (const Robot& robot : robots()) {
    SCOPED_TRACE(robot.name);
    const Model<double>& model = robot.model;
    Random rng(900 + static_cast<std::uint32_t>(model.nv()));
    for (int trial = 0; trial < 10; ++trial) {
      SCOPED_TRACE("trial " + std::to_string(trial));
      const VectorXd q0 = randomConfiguration(model, rng.engine());
      const VectorXd v = rng.matrix(model.nv(), 1, -1.5, 1.5);
      const double dt = rng.uniform(0.05, 1.0);  // rotations below π: difference takes the shorter way
      const VectorXd q1 = integrate(model, q0, v, dt);
      ASSERT_EQ(q1.size(), model.nq());
      worst_norm = std::max(worst_norm, worstQuaternionNorm(model, q1));
      EXPECT_LE(worstQuaternionNorm(model, q1), 1e-15);
      // difference(q0, q0 ⊕ v dt) = v dt, and back.
      const VectorXd d = difference(model, q0, q1);
      EXPECT_MATRIX_NEAR(d, VectorXd(v * dt), 1e-12);
      EXPECT_MATRIX_NEAR(difference(model, q1, q0), VectorXd(-v * dt), 1e-12);
      worst_diff = std::max(worst_diff, relErr(d, v * dt));
      // q0 ⊕ (q ⊖ q0) = q for any q.
      const VectorXd target = randomConfiguration(model, rng.engine());
      const VectorXd back = integrate(model, q0, difference(model, q0, target), 1.0);
      EXPECT_LE(configurationDistance(model, target, back), 1e-12);
      worst_round = std::max(worst_round, configurationDistance(model, target, back));
      // One-parameter subgroup: (q ⊕ v a) ⊕ v b = q ⊕ v (a + b).
      const VectorXd two = integrate(model, VectorXd(integrate(model, q0, v, 0.3 * dt)), v, 0.7 * dt);
      EXPECT_LE(configurationDistance(model, q1, two), 1e-13);
      worst_group = std::max(worst_group, configurationDistance(model, q1, two));
      // Zero moves nothing.
      EXPECT_LE(configurationDistance(model, q0, integrate(model, q0, VectorXd::Zero(model.nv()), 1.0)), 1e-15);
      EXPECT_LE(difference(model, q0, q0).cwiseAbs().maxCoeff(), 1e-15);
      // −q is the same rotation: the difference does not see the sign.
      VectorXd flipped = q1;
      for (JointIndex j(0); j < model.jointCount(); ++j)
        if (hasQuaternion(model.joint(j).type))
          flipped.segment<4>(model.configurationIndexOfJoint(j) + quaternionOffset(model.joint(j).type)) *= -1.0;
      EXPECT_MATRIX_NEAR(difference(model, q0, flipped), d, 1e-12);
    }
  }
  printWorst("difference(q, q + v dt) vs v dt", worst_diff);
  printWorst("q0 + (q - q0) vs q", worst_round);
  printWorst("(q + v a) + v b vs q + v (a + b)", worst_group);
  printWorst("| |quaternion| - 1 | after integrate", worst_norm);
}

// The free-flyer's integrate is the exponential of its body twist: G(1) of Ġ = G ξ̂, G(0) = (R, p),
// solved here by 2,000 RK4 steps on the 4×4 matrix.
TEST(FloatingConfiguration, FreeFlyerIntegrateIsTheBodyTwistExponential) {
  Random rng(950);
  const Model<double> model = freeBody(generalBody(rng), Transform<double>());
  double worst = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    VectorXd q0(7);
    q0 << rng.vector3(-1.0, 1.0), rng.unitQuaternion();
    const VectorXd v = rng.matrix(6, 1, -2.0, 2.0);
    Eigen::Matrix4d xi = Eigen::Matrix4d::Zero();
    xi.topLeftCorner<3, 3>() = hat(v.tail<3>());
    xi.topRightCorner<3, 1>() = v.head<3>();
    Eigen::Matrix4d g = Eigen::Matrix4d::Identity();
    g.topLeftCorner<3, 3>() = rotationOf(q0.tail<4>());
    g.topRightCorner<3, 1>() = q0.head<3>();
    const int steps = 2000;
    const double h = 1.0 / steps;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Matrix4d k1 = g * xi, k2 = (g + 0.5 * h * k1) * xi, k3 = (g + 0.5 * h * k2) * xi,
                            k4 = (g + h * k3) * xi;
      g += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    const VectorXd q1 = integrate(model, q0, v, 1.0);
    EXPECT_MATRIX_NEAR(rotationOf(q1.tail<4>()), Eigen::Matrix3d(g.topLeftCorner<3, 3>()), 1e-11);
    EXPECT_MATRIX_NEAR(q1.head<3>(), Eigen::Vector3d(g.topRightCorner<3, 1>()), 1e-11);
    worst = std::max({worst, relErr(rotationOf(q1.tail<4>()), g.topLeftCorner<3, 3>()),
                      relErr(q1.head<3>(), g.topRightCorner<3, 1>())});
  }
  printWorst("free-flyer integrate vs ODE solution of dG/dt = G xi", worst);
}

// V(φ), the left Jacobian behind a free-flyer's integrate, against its power series Σ [φ]×ⁿ / (n + 1)!
// summed in long double (no closed form involved), from θ = 1e-6 through the small-angle switch at
// 1e-4 to 1.4. Its [φ]× coefficient (1 − cos θ)/θ² used to be formed as a difference, which erred by
// up to ε/θ: 2.4e-13 measured just above the switch (now 1.1e-16).
TEST(FloatingConfiguration, LeftJacobianIsExactToRoundingAtSmallAngles) {
  Random rng(951);
  double worst = 0.0;
  for (double theta = 1e-6; theta < 1.5; theta *= 1.25) {
    const Eigen::Vector3d phi = theta * rng.vector3(-1.0, 1.0).normalized();
    const Eigen::Matrix<long double, 3, 3> k = hat(phi).cast<long double>();
    Eigen::Matrix<long double, 3, 3> term = Eigen::Matrix<long double, 3, 3>::Identity(), series = term;
    for (int n = 1; n < 30; ++n) {
      term = term * k / static_cast<long double>(n + 1);
      series += term;
    }
    const Eigen::Matrix3d v = detail::se3LeftJacobian(phi);
    const double error = (v - series.cast<double>()).cwiseAbs().maxCoeff();
    EXPECT_LE(error, 4 * std::numeric_limits<double>::epsilon()) << "theta " << theta;
    const double inverse_error = (detail::se3LeftJacobianInverse(phi) * v - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    EXPECT_LE(inverse_error, 8 * std::numeric_limits<double>::epsilon()) << "theta " << theta;
    worst = std::max(worst, error);
  }
  printWorst("V(phi) vs its power series in long double, theta 1e-6 .. 1.4 (absolute)", worst);
}

TEST(FloatingConfiguration, NeutralIsTheFixedBaseModelAtZeroAndRandomIsUnit) {
  for (const Robot& robot : robots()) {
    SCOPED_TRACE(robot.name);
    const Model<double>& model = robot.model;
    const VectorXd q = neutralConfiguration(model);
    ASSERT_EQ(q.size(), model.nq());
    VectorXd expected = VectorXd::Zero(model.nq());
    for (JointIndex j(0); j < model.jointCount(); ++j)
      if (hasQuaternion(model.joint(j).type))
        expected[model.configurationIndexOfJoint(j) + quaternionOffset(model.joint(j).type)] = 1.0;
    EXPECT_EQ(q, expected);
    // At the neutral configuration every link is where the fixed-base model has it.
    Workspace<double> ws(model), ws_fixed(robot.fixed);
    ASSERT_TRUE(isOk(forwardKinematics(model, ws, q)));
    ASSERT_TRUE(isOk(forwardKinematics(robot.fixed, ws_fixed, neutralConfiguration(robot.fixed))));
    for (LinkIndex l(0); l < robot.fixed.linkCount(); ++l) {
      const Transform<double> a = linkPose(model, ws, model.linkIndex(robot.fixed.linkName(l)));
      const Transform<double> b = linkPose(robot.fixed, ws_fixed, l);
      EXPECT_MATRIX_NEAR(a.rotation(), b.rotation(), 1e-15) << robot.fixed.linkName(l);
      EXPECT_MATRIX_NEAR(a.translation(), b.translation(), 1e-15) << robot.fixed.linkName(l);
    }
    // Random configurations: unit quaternions, one-DoF coordinates within their limits.
    std::mt19937 engine(7);
    for (int trial = 0; trial < 20; ++trial) {
      const VectorXd r = randomConfiguration(model, engine);
      EXPECT_LE(worstQuaternionNorm(model, r), 1e-15);
      for (JointIndex j(0); j < model.jointCount(); ++j) {
        const auto& jd = model.joint(j);
        if (jointConfigurationSize(jd.type) != 1) continue;
        const double x = r[model.configurationIndexOfJoint(j)];
        if (std::isfinite(jd.limits.lower)) EXPECT_GE(x, jd.limits.lower) << jd.name;
        if (std::isfinite(jd.limits.upper)) EXPECT_LE(x, jd.limits.upper) << jd.name;
      }
    }
  }
}

/// Velocity of a frame from its poses at t ± h (central differences), in the three frames.
Vec6 velocityFromPoses(const Transform<double>& at, const Transform<double>& plus, const Transform<double>& minus, double h,
                       ReferenceFrame frame) {
  const Eigen::Matrix3d& r = at.rotation();
  const Eigen::Matrix3d r_dot = (plus.rotation() - minus.rotation()) / (2.0 * h);
  const Eigen::Vector3d p_dot = (plus.translation() - minus.translation()) / (2.0 * h);
  const Eigen::Vector3d w_world = vee(r_dot * r.transpose());
  Vec6 v;
  switch (frame) {
    case ReferenceFrame::Link: v << r.transpose() * p_dot, vee(r.transpose() * r_dot); break;
    case ReferenceFrame::BaseAligned: v << p_dot, w_world; break;
    case ReferenceFrame::Base: v << p_dot - w_world.cross(at.translation()), w_world; break;
  }
  return v;
}

TEST(FloatingConfiguration, KinematicsAreTheDerivativesAlongIntegrate) {
  const double h = 1e-5;
  double worst_velocity = 0.0, worst_jacobian = 0.0, worst_jdot = 0.0;
  for (const Robot& robot : robots()) {
    SCOPED_TRACE(robot.name);
    const Model<double>& model = robot.model;
    const int nv = model.nv();
    Random rng(1000 + static_cast<std::uint32_t>(nv));
    Workspace<double> ws(model), ws_plus(model), ws_minus(model);
    MatrixXd j(6, nv), j_plus(6, nv), j_minus(6, nv);
    for (int trial = 0; trial < 3; ++trial) {
      const State s = floatingState(model, rng);
      const VectorXd q_plus = integrate(model, s.q, s.v, h), q_minus = integrate(model, s.q, s.v, -h);
      ASSERT_TRUE(isOk(forwardKinematics(model, ws, s.q, s.v)));
      ASSERT_TRUE(isOk(forwardKinematics(model, ws_plus, q_plus)));
      ASSERT_TRUE(isOk(forwardKinematics(model, ws_minus, q_minus)));
      for (LinkIndex l(0); l < model.linkCount(); ++l) {
        for (ReferenceFrame frame : kFrames) {
          SCOPED_TRACE(model.linkName(l) + " in " + referenceFrameName(frame));
          const Vec6 fd = velocityFromPoses(linkPose(model, ws, l), linkPose(model, ws_plus, l),
                                            linkPose(model, ws_minus, l), h, frame);
          const Vec6 v = linkVelocity(model, ws, l, frame).toVector();
          ASSERT_TRUE(isOk(linkJacobian(model, ws, l, frame, j)));
          EXPECT_MATRIX_NEAR(v, fd, 1e-8);
          EXPECT_MATRIX_NEAR(Vec6(j * s.v), v, 1e-13);
          worst_velocity = std::max(worst_velocity, relErr(v, fd));
          worst_jacobian = std::max(worst_jacobian, relErr(j * s.v, v));
          // J̇q̇ = d/dt (J(q(t)) v) along q(t) = q ⊕ v t (v is constant along it).
          ASSERT_TRUE(isOk(linkJacobian(model, ws_plus, l, frame, j_plus)));
          ASSERT_TRUE(isOk(linkJacobian(model, ws_minus, l, frame, j_minus)));
          const Vec6 jdot_fd = (j_plus - j_minus) * s.v / (2.0 * h);
          Motion<double> jdot;
          ASSERT_TRUE(isOk(linkJacobianDotTimesQd(model, ws, l, frame, jdot)));
          EXPECT_MATRIX_NEAR(jdot.toVector(), jdot_fd, 1e-7);
          worst_jdot = std::max(worst_jdot, relErr(jdot.toVector(), jdot_fd));
        }
      }
    }
  }
  printWorst("linkVelocity vs d/dt of FK poses (central, h = 1e-5)", worst_velocity);
  printWorst("J v vs linkVelocity", worst_jacobian);
  printWorst("Jdot qd vs d/dt (J v) (central, h = 1e-5)", worst_jdot);
}

// --- 9. bad input --------------------------------------------------------------------------------------

TEST(FloatingBaseInput, ConfigurationOfLengthNvIsRejected) {
  const Model<double>& model = robots()[2].model;  // nq = nv + 2
  const int nq = model.nq(), nv = model.nv();
  ASSERT_EQ(nq, nv + 2);
  Random rng(1100);
  const State s = floatingState(model, rng);
  const VectorXd q_short = s.q.head(nv);  // the classic mistake: q sized like q̇
  Workspace<double> ws(model);
  VectorXd out(nv), q_out(nq);
  MatrixXd mass(nv, nv);
  auto size_error = [&](const Status& st, InputError e, int expected, int actual) {
    EXPECT_TRUE(failedWith(st, e));
    EXPECT_EQ(st.expected, expected);
    EXPECT_EQ(st.actual, actual);
  };
  size_error(forwardKinematics(model, ws, q_short), InputError::ConfigurationSize, nq, nv);
  size_error(forwardKinematics(model, ws, q_short, s.v), InputError::ConfigurationSize, nq, nv);
  size_error(forwardKinematics(model, ws, q_short, s.v, s.v), InputError::ConfigurationSize, nq, nv);
  size_error(rnea(model, ws, q_short, s.v, s.v, kGravity, out), InputError::ConfigurationSize, nq, nv);
  size_error(crba(model, ws, q_short, mass), InputError::ConfigurationSize, nq, nv);
  size_error(aba(model, ws, q_short, s.v, s.tau, kGravity, out), InputError::ConfigurationSize, nq, nv);
  size_error(integrate(model, q_short, s.v, 0.1, q_out), InputError::ConfigurationSize, nq, nv);
  size_error(difference(model, q_short, s.q, out), InputError::ConfigurationSize, nq, nv);
  size_error(difference(model, s.q, q_short, out), InputError::ConfigurationSize, nq, nv);
  // The other way round: q̇, q̈ or τ sized like q.
  const VectorXd v_long = VectorXd::Zero(nq);
  size_error(forwardKinematics(model, ws, s.q, v_long), InputError::VelocitySize, nv, nq);
  size_error(rnea(model, ws, s.q, s.v, v_long, kGravity, out), InputError::AccelerationSize, nv, nq);
  size_error(aba(model, ws, s.q, s.v, v_long, kGravity, out), InputError::TorqueSize, nv, nq);
  size_error(integrate(model, s.q, v_long, 0.1, q_out), InputError::VelocitySize, nv, nq);
  // Outputs sized the wrong way.
  VectorXd wrong_q_out(nv), wrong_v_out(nq);
  EXPECT_TRUE(failedWith(integrate(model, s.q, s.v, 0.1, wrong_q_out), InputError::OutputSize));
  EXPECT_TRUE(failedWith(difference(model, s.q, s.q, wrong_v_out), InputError::OutputSize));
  // The value overloads throw and say which argument.
  try {
    (void)integrate(model, q_short, s.v, 0.1);
    ADD_FAILURE() << "integrate accepted q of length nv";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("configuration"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)difference(model, s.q, q_short), std::invalid_argument);
}

TEST(FloatingBaseInput, NonUnitQuaternionIsRejectedWithItsRow) {
  const Model<double>& model = robots()[2].model;
  const int nv = model.nv();
  const int root_q = model.configurationIndexOfJoint(model.jointIndex("root_joint")) + 3;
  const int ball_q = model.configurationIndexOfJoint(model.jointIndex("joint_2"));
  ASSERT_EQ(root_q, 3);
  Random rng(1200);
  const State s = floatingState(model, rng);
  Workspace<double> ws(model);
  VectorXd out(nv);
  MatrixXd mass(nv, nv);
  for (int at : {root_q, ball_q}) {
    for (double factor : {1.0 + 1e-4, 1.0 - 3e-6, 0.0, 2.0}) {
      SCOPED_TRACE("quaternion at " + std::to_string(at) + " scaled by " + std::to_string(factor));
      VectorXd q = s.q;
      q.segment<4>(at) *= factor;
      EXPECT_TRUE(failedWith(forwardKinematics(model, ws, q), InputError::NonUnitQuaternion, -2, at));
      EXPECT_TRUE(failedWith(forwardKinematics(model, ws, q, s.v), InputError::NonUnitQuaternion, -2, at));
      EXPECT_TRUE(failedWith(forwardKinematics(model, ws, q, s.v, s.v), InputError::NonUnitQuaternion, -2, at));
      EXPECT_TRUE(failedWith(rnea(model, ws, q, s.v, s.v, kGravity, out), InputError::NonUnitQuaternion, -2, at));
      EXPECT_TRUE(failedWith(crba(model, ws, q, mass), InputError::NonUnitQuaternion, -2, at));
      EXPECT_TRUE(failedWith(aba(model, ws, q, s.v, s.tau, kGravity, out), InputError::NonUnitQuaternion, -2, at));
    }
    // A NaN is a non-finite entry first.
    VectorXd q = s.q;
    q[at + 1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(failedWith(aba(model, ws, q, s.v, s.tau, kGravity, out), InputError::NonFiniteConfiguration, -2, at + 1));
  }
  // Within the tolerance the quaternion is normalised: the results are those of the unit quaternion.
  VectorXd q = s.q;
  q.segment<4>(root_q) *= 1.0 + 0.5 * kQuaternionNormTolerance;
  q.segment<4>(ball_q) *= 1.0 - 0.5 * kQuaternionNormTolerance;
  const VectorXd a_unit = test::forwardDynamics(model, s.q, s.v, s.tau, kGravity);
  ASSERT_TRUE(isOk(aba(model, ws, q, s.v, s.tau, kGravity, out)));
  EXPECT_MATRIX_NEAR(out, a_unit, 1e-12);
  EXPECT_MATRIX_NEAR(test::inverseDynamics(model, q, s.v, a_unit, kGravity), s.tau, 1e-10);
  ASSERT_TRUE(isOk(crba(model, ws, q, mass)));
  EXPECT_MATRIX_NEAR(mass, test::massMatrix(model, s.q), 1e-13);
  const LinkIndex tip(model.linkCount() - 1);
  const Transform<double> pose = test::poseAt(model, q, tip), unit_pose = test::poseAt(model, s.q, tip);
  EXPECT_MATRIX_NEAR(pose.rotation(), unit_pose.rotation(), 1e-14);
  EXPECT_MATRIX_NEAR(pose.translation(), unit_pose.translation(), 1e-14);
  EXPECT_MATRIX_NEAR(test::jacobianAt(model, q, tip, ReferenceFrame::Link),
                     test::jacobianAt(model, s.q, tip, ReferenceFrame::Link), 1e-13);
}

// integrate and difference take q too: a quaternion off unit norm must fail the same way (and a zero
// quaternion must never give "ok" with a non-finite result).
TEST(FloatingBaseInput, IntegrateAndDifferenceRejectNonUnitQuaternions) {
  const Model<double>& model = robots()[2].model;
  const int ball_q = model.configurationIndexOfJoint(model.jointIndex("joint_2"));
  Random rng(1250);
  const State s = floatingState(model, rng);
  VectorXd q_out(model.nq()), v_out(model.nv());
  for (int at : {3, ball_q}) {
    for (double factor : {2.0, 0.0}) {
      SCOPED_TRACE("quaternion at " + std::to_string(at) + " scaled by " + std::to_string(factor));
      VectorXd q = s.q;
      q.segment<4>(at) *= factor;
      q_out.setZero();
      const Status si = integrate(model, q, s.v, 0.1, q_out);
      EXPECT_FALSE(si.ok() && !q_out.allFinite()) << "integrate says ok but returns " << q_out.transpose();
      EXPECT_TRUE(failedWith(si, InputError::NonUnitQuaternion, -2, at));
      v_out.setZero();
      const Status sd = difference(model, q, s.q, v_out);
      EXPECT_FALSE(sd.ok() && !v_out.allFinite()) << "difference says ok but returns " << v_out.transpose();
      EXPECT_TRUE(failedWith(sd, InputError::NonUnitQuaternion, -2, at));
    }
  }
}

TEST(FloatingBaseInput, FloatingJointBelowTheRootIsAModelError) {
  Random rng(1300);
  const RigidBodyInertia<double> body = generalBody(rng);
  const std::string below = modelErrorOf([&] {
    ModelBuilder<double> b;
    b.addLink("world");
    b.addLink("pelvis", body);
    b.addLink("torso", body);
    b.addJoint("waist", JointType::Revolute, "world", "pelvis", Transform<double>());
    b.addJoint("bad_free", JointType::Floating, "pelvis", "torso", Transform<double>());
    (void)b.build();
  });
  EXPECT_NE(below.find("bad_free"), std::string::npos) << "message: '" << below << "'";
  // A model that floats already, put on another root joint: its free-flyer no longer hangs from the root.
  const Model<double> floating = freeBody(body, Transform<double>(), "ground");
  const std::string twice = modelErrorOf([&] { (void)withRootJoint(floating, RootJoint::FreeFlyer); });
  EXPECT_NE(twice.find("'free'"), std::string::npos) << "message: '" << twice << "'";
  // withRootJoint on a model that already has a link "world".
  const std::string world = modelErrorOf([&] { (void)withRootJoint(freeBody(body, Transform<double>()), RootJoint::Planar); });
  EXPECT_NE(world.find("world"), std::string::npos) << "message: '" << world << "'";
  // Rotor inertia on a multi-DoF joint.
  for (JointType t : {JointType::Spherical, JointType::Planar, JointType::Floating}) {
    const std::string rotor = modelErrorOf([&] {
      ModelBuilder<double> b;
      b.addLink("world");
      b.addLink("body", body);
      b.addJoint("geared", t, "world", "body", Transform<double>(), Eigen::Vector3d::UnitZ(), 0.1);
      (void)b.build();
    });
    EXPECT_NE(rotor.find("geared"), std::string::npos) << jointTypeName(t) << ": '" << rotor << "'";
  }
  // A floating joint at the root is fine, and so is a spherical joint anywhere.
  EXPECT_NO_THROW((void)freeBody(body, Transform<double>()));
}

// --- nothing allocates ----------------------------------------------------------------------------------

TEST(FloatingBaseNoAllocation, AlgorithmsAndTheManifoldAllocateNothing) {
  const Model<double>& model = robots()[2].model;
  const int nq = model.nq(), nv = model.nv();
  Random rng(1400);
  const State s = floatingState(model, rng);
  const LinkWrenches<double> wrenches = test::randomWrenches(model, rng, 3);
  const LinkIndex tip(model.linkCount() - 1);
  Workspace<double> ws(model);
  VectorXd out(nv), q_out(nq), v_out(nv);
  MatrixXd mass(nv, nv), jacobian(6, nv);
  Motion<double> jdot;
  VectorXd bad_q = s.q;
  bad_q.segment<4>(3) *= 1.1;
  Status st[12];
  const std::size_t count = test::countAllocations([&] {
    st[0] = forwardKinematics(model, ws, s.q);
    st[1] = forwardKinematics(model, ws, s.q, s.v);
    st[2] = forwardKinematics(model, ws, s.q, s.v, s.v);
    st[3] = linkJacobian(model, ws, tip, ReferenceFrame::BaseAligned, jacobian);
    st[4] = linkJacobianDotTimesQd(model, ws, tip, ReferenceFrame::BaseAligned, jdot);
    st[5] = rnea(model, ws, s.q, s.v, s.v, kGravity, wrenches, out);
    st[6] = crba(model, ws, s.q, mass);
    st[7] = aba(model, ws, s.q, s.v, s.tau, kGravity, wrenches, out);
    st[8] = integrate(model, s.q, s.v, 0.01, q_out);
    st[9] = difference(model, s.q, q_out, v_out);
    st[10] = aba(model, ws, bad_q, s.v, s.tau, kGravity, out);  // rejected
    st[11] = integrate(model, s.q, s.tau, 0.01, q_out);
  });
  EXPECT_EQ(count, 0u);
  for (int k = 0; k < 12; ++k)
    if (k != 10) EXPECT_TRUE(isOk(st[k])) << "call " << k;
  EXPECT_TRUE(failedWith(st[10], InputError::NonUnitQuaternion, -2, 3));
}

}  // namespace
}  // namespace vereshchagin
