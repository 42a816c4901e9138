// Forward kinematics, link velocities and accelerations, Jacobians and J̇q̇ in all three frames, each
// against finite differences of the link poses (which only forwardKinematics produces).

#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

using test::Jacobian;
using test::Random;
using test::RobotCase;
using test::State;

constexpr ReferenceFrame kFrames[] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};

std::vector<Transform<double>> linkPoses(const Model<double>& model, const Eigen::VectorXd& q) {
  Workspace<double> ws(model);
  EXPECT_TRUE(test::isOk(forwardKinematics(model, ws, q)));
  std::vector<Transform<double>> poses;
  for (LinkIndex l(0); l < model.linkCount(); ++l) poses.push_back(linkPose(model, ws, l));
  return poses;
}

/// The twist of a link in `frame` from its pose and the pose's time derivative (ṗ, Ṙ).
Vector6<double> twistFromPoseRate(const Transform<double>& pose, const Eigen::Vector3d& p_dot,
                                  const Eigen::Matrix3d& r_dot, ReferenceFrame frame) {
  const Eigen::Matrix3d& r = pose.rotation();
  const Eigen::Vector3d omega_world = test::veeOfSkewPart(r_dot * r.transpose());
  Vector6<double> v;
  switch (frame) {
    case ReferenceFrame::BaseAligned:  // velocity of the link origin, root axes
      v << p_dot, omega_world;
      break;
    case ReferenceFrame::Link:  // body twist: Rᵀṗ and vee(RᵀṘ)
      v << r.transpose() * p_dot, test::veeOfSkewPart(r.transpose() * r_dot);
      break;
    case ReferenceFrame::Base:  // velocity of the body point at the root origin: ṗ + ω × (0 − p)
      v << p_dot - omega_world.cross(pose.translation()), omega_world;
      break;
  }
  return v;
}

class Kinematics : public ::testing::TestWithParam<RobotCase> {
 protected:
  Model<double> model() const { return randomModel<double>(GetParam().options, GetParam().seed); }
};

std::string robotName(const ::testing::TestParamInfo<RobotCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Robots, Kinematics, ::testing::ValuesIn(test::robotCases()), robotName);

TEST_P(Kinematics, JacobianColumnsAreFiniteDifferencesOfThePose) {
  const Model<double> m = model();
  const int n = m.dof();
  Random rng(GetParam().seed + 100);
  const double h = 1e-6;
  for (int trial = 0; trial < 2; ++trial) {
    const State s = test::randomState(m, rng);
    const std::vector<Transform<double>> pose = linkPoses(m, s.q);
    std::vector<Jacobian> fd(static_cast<std::size_t>(3 * m.linkCount()), Jacobian(6, n));
    for (int j = 0; j < n; ++j) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j) * h;
      const std::vector<Transform<double>> plus = linkPoses(m, s.q + e), minus = linkPoses(m, s.q - e);
      for (LinkIndex l(0); l < m.linkCount(); ++l) {
        const Eigen::Vector3d p_dot = (plus[l].translation() - minus[l].translation()) / (2 * h);
        const Eigen::Matrix3d r_dot = (plus[l].rotation() - minus[l].rotation()) / (2 * h);
        for (int f = 0; f < 3; ++f) fd[static_cast<std::size_t>(3 * l + f)].col(j) = twistFromPoseRate(pose[l], p_dot, r_dot, kFrames[f]);
      }
    }
    Workspace<double> ws(m);
    ASSERT_TRUE(test::isOk(forwardKinematics(m, ws, s.q)));
    Jacobian jac(6, n);
    for (LinkIndex l(0); l < m.linkCount(); ++l)
      for (int f = 0; f < 3; ++f) {
        ASSERT_TRUE(test::isOk(linkJacobian(m, ws, l, kFrames[f], jac)));
        EXPECT_MATRIX_NEAR(jac, fd[static_cast<std::size_t>(3 * l + f)], 1e-8) << m.linkName(l) << " in " << referenceFrameName(kFrames[f]);
        // Columns of joints that do not move the link are exactly zero.
        for (BodyIndex j(0); j < n; ++j) {
          if (!m.isAncestorBody(j, m.bodyOfLink(l))) {
            EXPECT_EQ(jac.col(j).cwiseAbs().maxCoeff(), 0.0);
          }
        }
      }
  }
}

TEST_P(Kinematics, JacobianDotTimesQdIsTheDerivativeOfJAlongQd) {
  const Model<double> m = model();
  const int n = m.dof();
  Random rng(GetParam().seed + 200);
  const double h = 1e-5;
  for (int trial = 0; trial < 2; ++trial) {
    const State s = test::randomState(m, rng);
    Workspace<double> ws(m), ws_plus(m), ws_minus(m);
    ASSERT_TRUE(test::isOk(forwardKinematics(m, ws, s.q, s.qd)));
    ASSERT_TRUE(test::isOk(forwardKinematics(m, ws_plus, Eigen::VectorXd(s.q + h * s.qd))));
    ASSERT_TRUE(test::isOk(forwardKinematics(m, ws_minus, Eigen::VectorXd(s.q - h * s.qd))));
    Jacobian j_plus(6, n), j_minus(6, n);
    Motion<double> jdqd;
    for (LinkIndex l(0); l < m.linkCount(); ++l)
      for (ReferenceFrame frame : kFrames) {
        ASSERT_TRUE(test::isOk(linkJacobian(m, ws_plus, l, frame, j_plus)));
        ASSERT_TRUE(test::isOk(linkJacobian(m, ws_minus, l, frame, j_minus)));
        const Vector6<double> expected = (j_plus - j_minus) * s.qd / (2 * h);
        ASSERT_TRUE(test::isOk(linkJacobianDotTimesQd(m, ws, l, frame, jdqd)));
        EXPECT_MATRIX_NEAR(jdqd.toVector(), expected, 1e-7)
            << m.linkName(l) << " in " << referenceFrameName(frame);
      }
  }
}

TEST_P(Kinematics, ClassicalAccelerationIsTheSecondDerivativeOfThePose) {
  // Along q(t) = q0 + q̇0 t + ½ q̈0 t²: p̈ of the link origin and ω̇ = vee of the skew part of R̈ Rᵀ.
  const Model<double> m = model();
  Random rng(GetParam().seed + 300);
  const double h = 1e-4;
  for (int trial = 0; trial < 2; ++trial) {
    const State s = test::randomState(m, rng);
    const std::vector<Transform<double>> pose = linkPoses(m, s.q);
    const std::vector<Transform<double>> plus = linkPoses(m, s.q + h * s.qd + 0.5 * h * h * s.qdd);
    const std::vector<Transform<double>> minus = linkPoses(m, s.q - h * s.qd + 0.5 * h * h * s.qdd);
    Workspace<double> ws(m);
    ASSERT_TRUE(test::isOk(forwardKinematics(m, ws, s.q, s.qd, s.qdd)));
    for (LinkIndex l(0); l < m.linkCount(); ++l) {
      const Eigen::Vector3d p_ddot = (plus[l].translation() - 2 * pose[l].translation() + minus[l].translation()) / (h * h);
      const Eigen::Matrix3d r_ddot = (plus[l].rotation() - 2 * pose[l].rotation() + minus[l].rotation()) / (h * h);
      const Eigen::Matrix3d& r = pose[l].rotation();
      const Eigen::Vector3d omega_dot = test::veeOfSkewPart(r_ddot * r.transpose());
      Vector6<double> aligned, local;
      aligned << p_ddot, omega_dot;
      local << r.transpose() * p_ddot, r.transpose() * omega_dot;
      EXPECT_MATRIX_NEAR(linkAcceleration(m, ws, l, ReferenceFrame::BaseAligned, AccelerationKind::Classical).toVector(),
                         aligned, 1e-6)
          << m.linkName(l);
      EXPECT_MATRIX_NEAR(linkAcceleration(m, ws, l, ReferenceFrame::Link, AccelerationKind::Classical).toVector(), local, 1e-6)
          << m.linkName(l);
    }
  }
}

TEST_P(Kinematics, VelocityAndAccelerationAreJacobianProducts) {
  const Model<double> m = model();
  const int n = m.dof();
  Random rng(GetParam().seed + 400);
  for (int trial = 0; trial < 3; ++trial) {
    const State s = test::randomState(m, rng);
    Workspace<double> ws(m), ws_rest(m);
    ASSERT_TRUE(test::isOk(forwardKinematics(m, ws, s.q, s.qd, s.qdd)));
    ASSERT_TRUE(test::isOk(forwardKinematics(m, ws_rest, s.q, s.qd, Eigen::VectorXd::Zero(n))));
    Jacobian jac(6, n);
    Motion<double> jdqd_motion;
    for (LinkIndex l(0); l < m.linkCount(); ++l) {
      for (ReferenceFrame frame : kFrames) {
        ASSERT_TRUE(test::isOk(linkJacobian(m, ws, l, frame, jac)));
        ASSERT_TRUE(test::isOk(linkJacobianDotTimesQd(m, ws, l, frame, jdqd_motion)));
        const Vector6<double> jdqd = jdqd_motion.toVector();
        EXPECT_MATRIX_NEAR(linkVelocity(m, ws, l, frame).toVector(), Vector6<double>(jac * s.qd), 1e-12)
            << m.linkName(l) << " in " << referenceFrameName(frame);
        // J̇q̇ is spatial for Base and Link, classical for BaseAligned (see jacobian.hpp).
        const AccelerationKind kind = frame == ReferenceFrame::BaseAligned ? AccelerationKind::Classical : AccelerationKind::Spatial;
        EXPECT_MATRIX_NEAR(linkAcceleration(m, ws, l, frame, kind).toVector(), Vector6<double>(jac * s.qdd + jdqd), 1e-11)
            << m.linkName(l) << " in " << referenceFrameName(frame);
        EXPECT_MATRIX_NEAR(linkAcceleration(m, ws_rest, l, frame, kind).toVector(), jdqd, 1e-11)
            << m.linkName(l) << " in " << referenceFrameName(frame);
      }
      // Spatial and classical differ by ω × v in every frame, and only in the linear part.
      for (ReferenceFrame frame : kFrames) {
        const Motion<double> v = linkVelocity(m, ws, l, frame);
        const Motion<double> spatial = linkAcceleration(m, ws, l, frame, AccelerationKind::Spatial);
        const Motion<double> classical = linkAcceleration(m, ws, l, frame, AccelerationKind::Classical);
        EXPECT_MATRIX_NEAR(classical.linear() - spatial.linear(), v.angular().cross(v.linear()), 1e-11);
        EXPECT_MATRIX_NEAR(classical.angular(), spatial.angular(), 0.0);
      }
    }
  }
}

TEST_P(Kinematics, LinkPosesComposeThePlacementsOfTheDescription) {
  // Every link's pose is its parent link's pose times the joint origin times the joint motion (built
  // here with Eigen's AngleAxis; jointMotion must be the same, and forwardKinematics' displacedPlacement
  // must compose to it).
  const Model<double> m = model();
  Random rng(GetParam().seed + 500);
  const State s = test::randomState(m, rng);
  const std::vector<Transform<double>> pose = linkPoses(m, s.q);
  EXPECT_TRUE(pose[0].isApprox(Transform<double>(), 0.0));
  for (LinkIndex l(1); l < m.linkCount(); ++l) {
    const JointDescription<double>& jd = m.joint(m.jointOfLink(l));
    const BodyIndex b = m.bodyOfLink(l);
    const double q = isMovable(jd.type) && m.linkOfBody(b) == l ? s.q[b] : 0.0;
    Transform<double> motion;
    if (jd.type == JointType::Prismatic) motion = Transform<double>::fromTranslation(jd.axis * q);
    if (isRotational(jd.type)) motion = Transform<double>::fromRotation(Eigen::AngleAxisd(q, jd.axis).toRotationMatrix());
    EXPECT_TRUE(jointMotion(jd.type, jd.axis, q).isApprox(motion, 1e-14)) << m.linkName(l);
    EXPECT_TRUE(pose[l].isApprox(pose[m.parentLink(l)] * jd.origin * motion, 1e-12)) << m.linkName(l);
  }
}

}  // namespace
}  // namespace vereshchagin
