// The URDF loader on robots/ and robots/malformed/, and on small documents written inline: what each
// robot loads as, the frame and inertia conventions, joint order, rotor inertia, and every error.

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/matrix_compare.hpp"
#include "support/random.hpp"
#include "support/status_assertions.hpp"
#include "vereshchagin/io/urdf.hpp"
#include "vereshchagin/precompiled.hpp"

namespace vereshchagin {
namespace {

using test::isOk;
using test::Random;

std::string robotPath(const std::string& file) { return std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/" + file; }

UrdfOptions nonPhysical() {
  UrdfOptions o;
  o.build.require_physical_inertia = false;
  return o;
}

/// Runs `load`, expects a UrdfError, and returns its message ("" and a failure if nothing was thrown).
std::string errorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const UrdfError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a UrdfError, got another exception: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected a UrdfError, nothing was thrown";
  return std::string();
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

std::vector<std::string> linkNames(const Model<double>& m) {
  std::vector<std::string> names;
  for (LinkIndex l(0); l < m.linkCount(); ++l) names.push_back(m.linkName(l));
  return names;
}
std::vector<std::string> tipNames(const Model<double>& m) {
  std::vector<std::string> names;
  for (LinkIndex l : m.tipLinks()) names.push_back(m.linkName(l));
  return names;
}

VectorX<double> randomVector(Random& rng, int n, double lo, double hi) {
  VectorX<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = rng.uniform(lo, hi);
  return v;
}

// ---------------------------------------------------------------------------------------------------
// Every robot in robots/

struct RobotExpectation {
  std::string file;
  bool physical;
  int dof;
  std::string root;
  std::vector<std::string> joints;  // movable, model order
  std::vector<std::string> links;   // all, model order
  std::vector<std::string> tips;
  int described_joints;
  double total_mass;
};

std::vector<RobotExpectation> robotExpectations() {
  const std::vector<std::string> lwr_joints = {"joint_a1", "joint_a2", "joint_a3", "joint_a4",
                                               "joint_a5", "joint_a6", "joint_a7"};
  const std::vector<std::string> lwr_links = {"link_0", "link_1", "link_2", "link_3", "link_4",
                                              "link_5", "link_6", "link_7", "tool0"};
  return {
      {"kuka_lwr.urdf", true, 7, "link_0", lwr_joints, lwr_links, {"tool0"}, 8, 16.0},
      {"kuka_lwr_kdl.urdf", false, 7, "link_0", lwr_joints, lwr_links, {"tool0"}, 8, 14.0},
      {"planar_2r.urdf", true, 2, "base_link", {"joint_1", "joint_2"}, {"base_link", "link_1", "link_2", "tool0"},
       {"tool0"}, 3, 4.5},
      {"planar_3r.urdf", true, 3, "base_link", {"joint_1", "joint_2", "joint_3"},
       {"base_link", "link_1", "link_2", "link_3", "tool0"}, {"tool0"}, 4, 5.0},
      {"ur5.urdf", true, 6, "base_link",
       {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"},
       {"base_link", "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link",
        "tool0"},
       {"tool0"}, 7, 4.0 + 3.7 + 8.393 + 2.275 + 1.219 + 1.219 + 0.1879},
      {"torso_two_arms.urdf", true, 9, "torso",
       {"waist_joint", "left_shoulder_joint", "left_upper_arm_joint", "left_forearm_joint", "left_wrist_joint",
        "right_shoulder_joint", "right_upper_arm_joint", "right_forearm_joint", "right_wrist_joint"},
       {"torso", "chest", "head", "left_shoulder_link", "left_upper_arm_link", "left_forearm_link", "left_wrist_link",
        "left_tool0", "right_shoulder_link", "right_upper_arm_link", "right_forearm_link", "right_wrist_link",
        "right_tool0"},
       {"head", "left_tool0", "right_tool0"}, 12, 38.9},
  };
}

TEST(urdf_robots, EveryRobotLoadsWithTheExpectedStructure) {
  for (const auto& r : robotExpectations()) {
    SCOPED_TRACE(r.file);
    const Model<double> m = loadUrdfFile(robotPath(r.file), r.physical ? UrdfOptions() : nonPhysical());
    EXPECT_EQ(m.dof(), r.dof);
    EXPECT_EQ(m.rootLinkName(), r.root);
    EXPECT_EQ(m.jointNames(), r.joints);
    EXPECT_EQ(linkNames(m), r.links);
    EXPECT_EQ(tipNames(m), r.tips);
    EXPECT_EQ(m.jointCount(), r.described_joints);
    EXPECT_NEAR(m.totalMass(), r.total_mass, 1e-12);
    for (BodyIndex b(0); b < m.dof(); ++b) {
      EXPECT_NEAR(m.bodyJointAxis(b).norm(), 1.0, 1e-15);
      EXPECT_EQ(m.rotorInertia(b), 0.0);
    }
  }
}

TEST(urdf_robots, KdlLwrNeedsTheNonPhysicalOptOut) {
  const std::string path = robotPath("kuka_lwr_kdl.urdf");
  const std::string msg = errorOf([&] { loadUrdfFile(path); });
  EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
  // link_1 (a singular tensor, Ixx = Iyy = 0) is the first of the seven invalid links in the file;
  // link_2 and link_4 (negative moments) follow.
  EXPECT_CONTAINS(msg, "link 'link_1'");
  EXPECT_CONTAINS(msg, "not physical");
  EXPECT_CONTAINS(msg, "require_physical_inertia");
  EXPECT_NO_THROW(loadUrdfFile(path, nonPhysical()));
}

TEST(urdf_robots, KdlLwrRejectsEachOfItsNegativeLinks) {
  // link_2 and link_4 have negative principal moments: each alone is rejected, by name.
  for (const std::string link : {"link_2", "link_4"}) {
    SCOPED_TRACE(link);
    const Model<double> kdl = loadUrdfFile(robotPath("kuka_lwr_kdl.urdf"), nonPhysical());
    const Model<double> good = loadUrdfFile(robotPath("kuka_lwr.urdf"));
    ModelBuilder<double> b;
    for (LinkIndex l(0); l < good.linkCount(); ++l)
      b.addLink(good.linkName(l), good.linkName(l) == link ? kdl.linkInertia(l) : good.linkInertia(l));
    for (const auto& j : good.jointDescriptions()) b.addJoint(j);
    try {
      b.build();
      ADD_FAILURE() << "accepted " << link;
    } catch (const ModelError& e) {
      EXPECT_CONTAINS(e.what(), "link '" + link + "'");
      EXPECT_CONTAINS(e.what(), "positive definite");
    }
  }
}

TEST(urdf_robots, RootLinkInertiaIsKept) {
  const Model<double> lwr = loadUrdfFile(robotPath("kuka_lwr.urdf"));
  const RigidBodyInertia<double>& base = lwr.linkInertia(lwr.rootLink());
  EXPECT_EQ(base.mass(), 2.0);
  EXPECT_MATRIX_NEAR(base.com(), Vector3<double>(0, 0, 0.055), 0.0);
  EXPECT_MATRIX_NEAR(base.inertiaAboutCom().diagonal(), Vector3<double>(0.0044666666666666665, 0.0044666666666666665, 0.0049),
                     1e-16);
  EXPECT_EQ(lwr.bodyOfLink(lwr.rootLink()), kRootBody);

  const Model<double> torso = loadUrdfFile(robotPath("torso_two_arms.urdf"));
  EXPECT_EQ(torso.linkInertia(torso.linkIndex("torso")).mass(), 15.0);
  // KDL's LWR file has no <inertial> on link_0: a massless root.
  const Model<double> kdl = loadUrdfFile(robotPath("kuka_lwr_kdl.urdf"), nonPhysical());
  EXPECT_TRUE(isMassless(kdl.linkInertia(kdl.rootLink())));
}

TEST(urdf_robots, MasslessLinksAndLimits) {
  const Model<double> lwr = loadUrdfFile(robotPath("kuka_lwr.urdf"));
  EXPECT_TRUE(isMassless(lwr.linkInertia(lwr.linkIndex("tool0"))));
  const auto limitsOf = [](const Model<double>& m, BodyIndex b) -> const JointLimits<double>& {
    return m.joint(m.jointOfBody(b)).limits;
  };
  EXPECT_EQ(lwr.bodyJointType(BodyIndex(0)), JointType::Revolute);
  EXPECT_EQ(limitsOf(lwr, BodyIndex(0)).lower, -2.9670597283903604);
  EXPECT_EQ(limitsOf(lwr, BodyIndex(0)).upper, 2.9670597283903604);
  EXPECT_EQ(limitsOf(lwr, BodyIndex(0)).effort, 176.0);
  EXPECT_EQ(limitsOf(lwr, BodyIndex(0)).velocity, 1.92);
  EXPECT_EQ(limitsOf(lwr, BodyIndex(6)).effort, 38.0);
  EXPECT_EQ(lwr.joint(lwr.jointIndex("joint_tool0")).type, JointType::Fixed);
  // A fixed joint moves no body: bodyOfJoint gives an invalid index (it used to throw), and the
  // massless tool0 behind it belongs to link_7's body.
  EXPECT_FALSE(lwr.bodyOfJoint(lwr.jointIndex("joint_tool0")).isValid());
  EXPECT_EQ(lwr.jointOfLink(lwr.linkIndex("tool0")), lwr.jointIndex("joint_tool0"));
  EXPECT_FALSE(lwr.jointOfLink(lwr.rootLink()).isValid());

  const Model<double> torso = loadUrdfFile(robotPath("torso_two_arms.urdf"));
  const BodyIndex forearm = torso.bodyOfJoint(torso.jointIndex("left_forearm_joint"));
  ASSERT_TRUE(forearm.isValid());
  EXPECT_EQ(torso.jointOfBody(forearm), torso.jointIndex("left_forearm_joint"));
  EXPECT_EQ(torso.bodyJointType(forearm), JointType::Prismatic);
  EXPECT_MATRIX_NEAR(torso.bodyJointAxis(forearm), Vector3<double>(0, 0, -1), 0.0);
  EXPECT_EQ(limitsOf(torso, forearm).lower, 0.0);
  EXPECT_EQ(limitsOf(torso, forearm).upper, 0.15);
  // Non-axis-aligned axis, as written (already unit).
  EXPECT_MATRIX_NEAR(torso.bodyJointAxis(torso.bodyOfJoint(torso.jointIndex("right_shoulder_joint"))),
                     Vector3<double>(0, -0.6, 0.8), 1e-16);
}

TEST(urdf_robots, FixedHeadIsMergedIntoTheChestBodyAndStaysAddressable) {
  const Model<double> m = loadUrdfFile(robotPath("torso_two_arms.urdf"));
  const BodyIndex chest = m.bodyOfJoint(m.jointIndex("waist_joint"));
  const LinkIndex head = m.linkIndex("head");
  EXPECT_EQ(m.bodyOfLink(head), chest);
  EXPECT_EQ(m.bodyInertia(chest).mass(), 13.5);
  const RigidBodyInertia<double> expected =
      m.linkInertia(m.linkIndex("chest")) + m.linkInertia(head).transformed(m.linkPlacement(head));
  EXPECT_MATRIX_NEAR(m.bodyInertia(chest).matrix(), expected.matrix(), 1e-14);
  // head_joint: xyz (0, 0, 0.4), rpy (0, 0.15, 0) on the chest.
  EXPECT_MATRIX_NEAR(m.linkPlacement(head).translation(), Vector3<double>(0, 0, 0.4), 0.0);
  EXPECT_MATRIX_NEAR(m.linkPlacement(head).rotation(), rotationY(0.15), 1e-15);
}

TEST(urdf_robots, InertialFrameRotatesTheTensorIntoLinkAxes) {
  // chest: <inertial><origin xyz="0.02 0 0.175" rpy="0 0 0.3"/>, box tensor diag(0.2354…, 0.1541…, 0.1854…).
  const Model<double> m = loadUrdfFile(robotPath("torso_two_arms.urdf"));
  const RigidBodyInertia<double>& chest = m.linkInertia(m.linkIndex("chest"));
  const Matrix3<double> r = rotationRollPitchYaw(0.0, 0.0, 0.3);
  const Matrix3<double> i_urdf =
      Vector3<double>(0.23541666666666666, 0.15416666666666667, 0.18541666666666667).asDiagonal();
  EXPECT_MATRIX_NEAR(chest.inertiaAboutCom(), Matrix3<double>(r * i_urdf * r.transpose()), 1e-15);
  EXPECT_MATRIX_NEAR(chest.com(), Vector3<double>(0.02, 0, 0.175), 0.0);
  EXPECT_EQ(chest.mass(), 10.0);
  // left wrist: rpy (0.3, 0.2, 0).
  const RigidBodyInertia<double>& wrist = m.linkInertia(m.linkIndex("left_wrist_link"));
  const Matrix3<double> rw = rotationRollPitchYaw(0.3, 0.2, 0.0);
  const Matrix3<double> iw = Vector3<double>(0.0006833333333333333, 0.0005666666666666667, 0.0004166666666666667).asDiagonal();
  EXPECT_MATRIX_NEAR(wrist.inertiaAboutCom(), Matrix3<double>(rw * iw * rw.transpose()), 1e-15);
}

TEST(urdf_robots, RotorInertiaMapIsApplied) {
  const std::vector<double> d = {3.19, 3.05, 1.98, 2.05, 0.787, 0.391, 0.394};
  UrdfOptions o;
  for (int i = 0; i < 7; ++i) o.rotor_inertia["joint_a" + std::to_string(i + 1)] = d[i];
  const Model<double> with = loadUrdfFile(robotPath("kuka_lwr.urdf"), o);
  const Model<double> without = loadUrdfFile(robotPath("kuka_lwr.urdf"));
  for (BodyIndex b(0); b < 7; ++b) EXPECT_EQ(with.rotorInertia(b), d[b]);

  Random rng(11);
  const VectorX<double> q = randomVector(rng, 7, -2, 2);
  Workspace<double> ws_with(with), ws_without(without);
  MatrixX<double> m_with(7, 7), m_without(7, 7);
  ASSERT_TRUE(isOk(crba(with, ws_with, q, m_with)));
  ASSERT_TRUE(isOk(crba(without, ws_without, q, m_without)));
  const VectorX<double> diff = (m_with - m_without).diagonal();
  EXPECT_MATRIX_NEAR(diff, Eigen::Map<const VectorX<double>>(d.data(), 7), 1e-13);

  // A partial map: only the named joint changes.
  UrdfOptions one;
  one.rotor_inertia["joint_a4"] = 0.5;
  const Model<double> partial = loadUrdfFile(robotPath("kuka_lwr.urdf"), one);
  for (BodyIndex b(0); b < 7; ++b) EXPECT_EQ(partial.rotorInertia(b), b == 3 ? 0.5 : 0.0);
}

TEST(urdf_robots, RotorInertiaMapRejectsUnknownFixedAndNegativeEntries) {
  const std::string path = robotPath("kuka_lwr.urdf");
  UrdfOptions unknown;
  unknown.rotor_inertia["joint_a8"] = 1.0;
  std::string msg = errorOf([&] { loadUrdfFile(path, unknown); });
  EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
  EXPECT_CONTAINS(msg, "'joint_a8'");
  EXPECT_CONTAINS(msg, "not a joint");

  UrdfOptions fixed;
  fixed.rotor_inertia["joint_tool0"] = 1.0;
  msg = errorOf([&] { loadUrdfFile(path, fixed); });
  EXPECT_CONTAINS(msg, "'joint_tool0'");
  EXPECT_CONTAINS(msg, "fixed");

  UrdfOptions negative;
  negative.rotor_inertia["joint_a2"] = -1.0;
  msg = errorOf([&] { loadUrdfFile(path, negative); });
  EXPECT_CONTAINS(msg, "joint 'joint_a2'");
  EXPECT_CONTAINS(msg, "rotor inertia");
}

// ---------------------------------------------------------------------------------------------------
// Kinematics from the files

TEST(urdf_kinematics, KukaLwrStretchedUpAtZero) {
  const Model<double> m = loadUrdfFile(robotPath("kuka_lwr.urdf"));
  Workspace<double> ws(m);
  ASSERT_TRUE(isOk(forwardKinematics(m, ws, VectorX<double>::Zero(7))));
  const Transform<double> tip = linkPose(m, ws, m.linkIndex("link_7"));
  EXPECT_MATRIX_NEAR(tip.translation(), Vector3<double>(0, 0, 0.31 + 0.4 + 0.39), 1e-7);  // 1.5707963 ≠ π/2
  EXPECT_NEAR(tip.translation().z(), 1.1, 1e-12);
  EXPECT_MATRIX_NEAR(tip.rotation(), Matrix3<double>::Identity(), 1e-7);
  const Transform<double> tool = linkPose(m, ws, m.linkIndex("tool0"));
  EXPECT_MATRIX_NEAR(tool.translation(), tip.translation(), 0.0);
  EXPECT_EQ(m.bodyOfLink(m.linkIndex("tool0")), m.bodyOfLink(m.linkIndex("link_7")));
}

TEST(urdf_kinematics, Ur5Tool0AtZeroAndUnderMotion) {
  const Model<double> m = loadUrdfFile(robotPath("ur5.urdf"));
  Workspace<double> ws(m);
  ASSERT_TRUE(isOk(forwardKinematics(m, ws, VectorX<double>::Zero(6))));
  const LinkIndex tool0 = m.linkIndex("tool0");
  const Transform<double> x = linkPose(m, ws, tool0);
  EXPECT_MATRIX_NEAR(x.translation(), Vector3<double>(0.81725, 0.19145, -0.005491), 1e-14);
  const double pi = 3.141592653589793;
  EXPECT_MATRIX_NEAR(x.rotation(), rotationRollPitchYaw(pi / 2, 0.0, pi), 1e-15);
  // tool0 sits behind a fixed joint: it belongs to wrist_3's body, at ee_fixed_joint's origin.
  EXPECT_EQ(m.bodyOfLink(tool0), m.bodyOfJoint(m.jointIndex("wrist_3_joint")));
  EXPECT_MATRIX_NEAR(m.linkPlacement(tool0).translation(), Vector3<double>(0, 0.0823, 0), 0.0);
  EXPECT_MATRIX_NEAR(m.linkPlacement(tool0).rotation(), rotationX(-pi / 2), 1e-15);
  Random rng(3);
  for (int k = 0; k < 5; ++k) {
    const VectorX<double> q = randomVector(rng, 6, -3, 3);
    ASSERT_TRUE(isOk(forwardKinematics(m, ws, q)));
    const Transform<double> wrist = linkPose(m, ws, m.linkIndex("wrist_3_link"));
    const Transform<double> expected = wrist * Transform<double>(rotationX(-pi / 2), Vector3<double>(0, 0.0823, 0));
    EXPECT_MATRIX_NEAR(linkPose(m, ws, tool0).rotation(), expected.rotation(), 1e-15);
    EXPECT_MATRIX_NEAR(linkPose(m, ws, tool0).translation(), expected.translation(), 1e-15);
  }
}

TEST(urdf_kinematics, Tool0IsAddressableForWrenchesAndJacobians) {
  // A wrench on the massless tool0 acts on link_2's body at tool0's origin: τ = −Jᵀ F.
  const Model<double> m = loadUrdfFile(robotPath("planar_2r.urdf"));
  Workspace<double> ws(m);
  const VectorX<double> q = (VectorX<double>(2) << 0.4, -0.9).finished();
  const VectorX<double> zero = VectorX<double>::Zero(2);
  const LinkIndex tool0 = m.linkIndex("tool0");
  const Force<double> f(Vector3<double>(3.0, -2.0, 0.5), Vector3<double>(0.1, 0.2, -0.7));
  VectorX<double> tau(2);
  const LinkWrenches<double> wrenches = {LinkWrench<double>{tool0, ReferenceFrame::BaseAligned, f}};
  ASSERT_TRUE(isOk(rnea(m, ws, q, zero, zero, Vector3<double>(Vector3<double>::Zero()), wrenches, tau)));
  MatrixX<double> j(6, 2);
  ASSERT_TRUE(isOk(forwardKinematics(m, ws, q)));
  ASSERT_TRUE(isOk(linkJacobian(m, ws, tool0, ReferenceFrame::BaseAligned, j)));
  EXPECT_MATRIX_NEAR(tau, VectorX<double>(-j.transpose() * f.toVector()), 1e-13);
  // The Jacobian's linear rows are those of the tool point (l1 c1 + l2 c12, l1 s1 + l2 s12).
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix<double, 2, 2> jp;
  jp << -1.0 * s1 - 0.8 * s12, -0.8 * s12, 1.0 * c1 + 0.8 * c12, 0.8 * c12;
  EXPECT_MATRIX_NEAR(j.topRows(2), jp, 1e-15);
  EXPECT_MATRIX_NEAR(linkPose(m, ws, tool0).translation(), Vector3<double>(c1 + 0.8 * c12, s1 + 0.8 * s12, 0), 1e-15);
}

// ---------------------------------------------------------------------------------------------------
// Planar arms against the closed forms in robots/README.md (gravity (0, −g, 0))

TEST(urdf_planar, TwoLinkMatchesTheClosedForm) {
  const Model<double> m = loadUrdfFile(robotPath("planar_2r.urdf"));
  Workspace<double> ws(m);
  const double g = 9.81;
  const std::vector<std::array<double, 6>> states = {
      {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, {0.3, -1.2, 0.7, -0.4, 1.5, -2.0}, {2.5, 0.9, -1.1, 2.2, -0.3, 0.8}};
  for (const auto& s : states) {
    const VectorX<double> q = (VectorX<double>(2) << s[0], s[1]).finished();
    const VectorX<double> qd = (VectorX<double>(2) << s[2], s[3]).finished();
    const VectorX<double> qdd = (VectorX<double>(2) << s[4], s[5]).finished();
    const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]), c12 = std::cos(q[0] + q[1]);
    Eigen::Matrix2d mass;
    mass << 257.0 / 150.0 + 0.8 * c2, 16.0 / 75.0 + 0.4 * c2, 16.0 / 75.0 + 0.4 * c2, 16.0 / 75.0;
    const double h = -0.4 * s2;
    const Eigen::Vector2d cqd(h * (2 * qd[0] * qd[1] + qd[1] * qd[1]), -h * qd[0] * qd[0]);
    const Eigen::Vector2d grav(1.75 * g * c1 + 0.4 * g * c12, 0.4 * g * c12);
    MatrixX<double> mass_ours(2, 2);
    ASSERT_TRUE(isOk(crba(m, ws, q, mass_ours)));
    EXPECT_MATRIX_NEAR(mass_ours, mass, 1e-14);
    VectorX<double> tau(2);
    ASSERT_TRUE(isOk(rnea(m, ws, q, qd, qdd, Vector3<double>(0, -g, 0), tau)));
    EXPECT_MATRIX_NEAR(tau, Eigen::Vector2d(mass * qdd + cqd + grav), 1e-13);
    VectorX<double> qdd_aba(2);
    ASSERT_TRUE(isOk(aba(m, ws, q, qd, tau, Vector3<double>(0, -g, 0), qdd_aba)));
    EXPECT_MATRIX_NEAR(qdd_aba, qdd, 1e-12);
  }
}

TEST(urdf_planar, ThreeLinkMatchesTheClosedForm) {
  const Model<double> m = loadUrdfFile(robotPath("planar_3r.urdf"));
  Workspace<double> ws(m);
  const double g = 9.81, l1 = 1.0, l2 = 0.8, l3 = 0.5, m1 = 1.5, m2 = 1.0, m3 = 0.5;
  const double lc1 = l1 / 2, lc2 = l2 / 2, lc3 = l3 / 2, i1 = m1 * l1 * l1 / 12, i2 = m2 * l2 * l2 / 12,
               i3 = m3 * l3 * l3 / 12;
  Random rng(5);
  for (int k = 0; k < 3; ++k) {
    const VectorX<double> q = randomVector(rng, 3, -3, 3), qd = randomVector(rng, 3, -2, 2),
                          qdd = randomVector(rng, 3, -2, 2);
    const double c2 = std::cos(q[1]), c3 = std::cos(q[2]), c23 = std::cos(q[1] + q[2]);
    const double s2 = std::sin(q[1]), s3 = std::sin(q[2]), s23 = std::sin(q[1] + q[2]);
    const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]), c123 = std::cos(q[0] + q[1] + q[2]);
    Eigen::Matrix3d mm;
    mm(2, 2) = m3 * lc3 * lc3 + i3;
    mm(1, 2) = m3 * (lc3 * lc3 + l2 * lc3 * c3) + i3;
    mm(0, 2) = m3 * (lc3 * lc3 + l2 * lc3 * c3 + l1 * lc3 * c23) + i3;
    mm(1, 1) = m2 * lc2 * lc2 + i2 + m3 * (l2 * l2 + lc3 * lc3 + 2 * l2 * lc3 * c3) + i3;
    mm(0, 1) = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2 +
               m3 * (l2 * l2 + lc3 * lc3 + l1 * l2 * c2 + l1 * lc3 * c23 + 2 * l2 * lc3 * c3) + i3;
    mm(0, 0) = m1 * lc1 * lc1 + i1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + i2 +
               m3 * (l1 * l1 + l2 * l2 + lc3 * lc3 + 2 * l1 * l2 * c2 + 2 * l1 * lc3 * c23 + 2 * l2 * lc3 * c3) + i3;
    mm(1, 0) = mm(0, 1);
    mm(2, 0) = mm(0, 2);
    mm(2, 1) = mm(1, 2);
    const double a = m2 * l1 * lc2 * s2 + m3 * l1 * l2 * s2 + m3 * l1 * lc3 * s23, b = m3 * l1 * lc3 * s23,
                 e = m3 * l2 * lc3 * s3;
    const double w = 2 * qd[0] * qd[2] + 2 * qd[1] * qd[2] + qd[2] * qd[2];
    const Eigen::Vector3d cqd(-a * (2 * qd[0] * qd[1] + qd[1] * qd[1]) - (b + e) * w, a * qd[0] * qd[0] - e * w,
                              b * qd[0] * qd[0] + e * (qd[0] + qd[1]) * (qd[0] + qd[1]));
    const Eigen::Vector3d grav(m1 * g * lc1 * c1 + m2 * g * (l1 * c1 + lc2 * c12) + m3 * g * (l1 * c1 + l2 * c12 + lc3 * c123),
                               m2 * g * lc2 * c12 + m3 * g * (l2 * c12 + lc3 * c123), m3 * g * lc3 * c123);
    MatrixX<double> mass_ours(3, 3);
    ASSERT_TRUE(isOk(crba(m, ws, q, mass_ours)));
    EXPECT_MATRIX_NEAR(mass_ours, mm, 1e-14);
    VectorX<double> tau(3);
    ASSERT_TRUE(isOk(rnea(m, ws, q, qd, qdd, Vector3<double>(0, -g, 0), tau)));
    EXPECT_MATRIX_NEAR(tau, Eigen::Vector3d(mm * qdd + cqd + grav), 1e-13);
  }
}

// ---------------------------------------------------------------------------------------------------
// Malformed files: each must produce its own error, naming the file and the offender

struct MalformedCase {
  std::string file;
  std::vector<std::string> substrings;
};

TEST(urdf_malformed, EveryFileProducesItsSpecificError) {
  const std::vector<MalformedCase> cases = {
      {"not_xml.urdf", {"XML parse error", "line "}},
      {"planar_joint.urdf", {"joint 'slider_plane': axis is zero"}},
      {"floating_joint.urdf", {"joint 'free_joint': a floating joint must hang from the root link 'base_link', not from 'link_1'"}},
      {"negative_mass.urdf", {"link 'link_1'", "mass is not positive"}},
      {"bad_inertia.urdf", {"link 'link_1'", "triangle inequality"}},
      {"bad_inertia_rotated.urdf", {"link 'link_1'", "triangle inequality"}},
      {"indefinite_inertia.urdf", {"link 'link_1'", "not positive definite"}},
      {"zero_axis.urdf", {"joint 'joint_1'", "axis is zero"}},
      {"inverted_limits.urdf", {"joint 'joint_1'", "the lower limit is above the upper one"}},
      {"nan_value.urdf", {"URDF parse error", "[nan]", "joint [joint_1]"}},
      {"inf_value.urdf", {"mass [inf]", "Link [link_1]"}},
      {"two_roots.urdf", {"URDF parse error", "[base_link]", "[stray_link]"}},
      {"missing_parent.urdf", {"URDF parse error", "[no_such_link]", "[joint_1]"}},
      {"duplicate_link.urdf", {"URDF parse error", "'link_1' is not unique"}},
      {"two_parents.urdf", {"link 'link_2' has two parent joints", "'joint_2'", "'joint_3'"}},
      {"mimic_joint.urdf", {"mimic joints are not supported: joint 'joint_2' mimics 'joint_1'"}},
      {"revolute_no_limit.urdf", {"URDF parse error", "Joint [joint_1]", "limits"}},
      {"unknown_joint_type.urdf", {"URDF parse error", "Joint [joint_1]", "[hinge]"}},
      {"massless_leaf.urdf", {"joint 'joint_1' moves no mass"}},
      {"self_loop.urdf", {"joint 'loop' connects link 'link_1' to itself"}},
      {"joint_cycle.urdf", {"'joint_2'", "'joint_3'", "form a cycle"}},
      {"second_parent_loop.urdf", {"link 'link_1' has two parent joints, 'joint_1' and 'joint_3'"}},
      {"percent_in_number.urdf", {"line 15: <origin> xyz=\"0%nan 0.1\"", "a '%' is not allowed here"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = robotPath("malformed/" + c.file);
    const std::string msg = errorOf([&] { loadUrdfFile(path); });
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << "message does not start with the path: " << msg;
    for (const auto& s : c.substrings) EXPECT_CONTAINS(msg, s);
  }
}

TEST(urdf_malformed, ErrorsAreModelErrorsWithTheSourceSeparated) {
  const std::string path = robotPath("malformed/mimic_joint.urdf");
  try {
    loadUrdfFile(path);
    FAIL() << "mimic joint accepted";
  } catch (const UrdfError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.message().rfind("mimic joints are not supported", 0), 0u) << e.message();
    const ModelError& as_model_error = e;
    EXPECT_EQ(std::string(as_model_error.what()), path + ": " + e.message());
  }
}

TEST(urdf_malformed, MasslessLeafLoadsWithRotorInertiaOnly) {
  const std::string path = robotPath("malformed/massless_leaf.urdf");
  UrdfOptions o;
  o.rotor_inertia["joint_1"] = 0.1;
  const Model<double> m = loadUrdfFile(path, o);
  EXPECT_EQ(m.dof(), 1);
  EXPECT_EQ(m.rotorInertia(BodyIndex(0)), 0.1);
  // The non-physical opt-out does not make a joint that moves nothing acceptable: its mass matrix is
  // singular whatever the inertias (before, it loaded and ABA returned NaN).
  EXPECT_CONTAINS(errorOf([&] { loadUrdfFile(path, nonPhysical()); }), "moves no mass");
}

TEST(urdf_malformed, FileNotFoundNamesTheFile) {
  const std::string path = robotPath("no_such_robot.urdf");
  const std::string msg = errorOf([&] { loadUrdfFile(path); });
  EXPECT_EQ(msg, path + ": file not found");
  const std::string dir = robotPath("malformed");
  EXPECT_CONTAINS(errorOf([&] { loadUrdfFile(dir); }), dir + ": is a directory");
  // A path with a NUL: the file system would open the file named by what comes before it.
  const std::string with_nul = robotPath("kuka_lwr.urdf") + std::string(1, '\0') + "junk";
  EXPECT_EQ(errorOf([&] { loadUrdfFile(with_nul); }), robotPath("kuka_lwr.urdf") + "\\0...: the path contains a NUL character");
}

// ---------------------------------------------------------------------------------------------------
// Strings, and the conventions on small inline documents

const char* kRevoluteTemplate = R"(<?xml version="1.0"?>
<robot name="one">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.1 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/></inertial></link>
  <joint name="j" type="TYPE">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0.1 0.2 0.3" rpy="ROLL PITCH YAW"/>
    AXIS
    <limit lower="-1" upper="1" effort="5" velocity="2"/>
  </joint>
</robot>)";

std::string document(const std::string& type, const std::string& rpy, const std::string& axis) {
  std::string s = kRevoluteTemplate;
  auto replace = [&s](const std::string& from, const std::string& to) { s.replace(s.find(from), from.size(), to); };
  replace("TYPE", type);
  replace("ROLL PITCH YAW", rpy);
  replace("AXIS", axis);
  return s;
}

void expectSameModel(const Model<double>& a, const Model<double>& b) {
  ASSERT_EQ(a.linkCount(), b.linkCount());
  ASSERT_EQ(a.jointCount(), b.jointCount());
  ASSERT_EQ(a.dof(), b.dof());
  for (LinkIndex l(0); l < a.linkCount(); ++l) {
    EXPECT_EQ(a.linkName(l), b.linkName(l));
    EXPECT_EQ(a.bodyOfLink(l), b.bodyOfLink(l));
    EXPECT_EQ(a.linkInertia(l).matrix(), b.linkInertia(l).matrix());
    EXPECT_EQ(a.linkPlacement(l).rotation(), b.linkPlacement(l).rotation());
    EXPECT_EQ(a.linkPlacement(l).translation(), b.linkPlacement(l).translation());
  }
  for (JointIndex j(0); j < a.jointCount(); ++j) {
    EXPECT_EQ(a.joint(j).name, b.joint(j).name);
    EXPECT_EQ(a.joint(j).type, b.joint(j).type);
    EXPECT_EQ(a.joint(j).origin.rotation(), b.joint(j).origin.rotation());
    EXPECT_EQ(a.joint(j).origin.translation(), b.joint(j).origin.translation());
  }
  for (BodyIndex i(0); i < a.dof(); ++i) {
    EXPECT_EQ(a.parent(i), b.parent(i));
    EXPECT_EQ(a.jointOfBody(i), b.jointOfBody(i));
    EXPECT_EQ(a.linkOfBody(i), b.linkOfBody(i));
    EXPECT_EQ(a.bodyJointAxis(i), b.bodyJointAxis(i));
    EXPECT_EQ(a.bodyInertia(i).matrix(), b.bodyInertia(i).matrix());
    EXPECT_EQ(a.treePlacement(i).rotation(), b.treePlacement(i).rotation());
    EXPECT_EQ(a.treePlacement(i).translation(), b.treePlacement(i).translation());
    EXPECT_EQ(a.joint(a.jointOfBody(i)).limits.lower, b.joint(b.jointOfBody(i)).limits.lower);
    EXPECT_EQ(a.joint(a.jointOfBody(i)).limits.upper, b.joint(b.jointOfBody(i)).limits.upper);
    EXPECT_EQ(a.rotorInertia(i), b.rotorInertia(i));
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(urdf_string, LoadFromStringEqualsLoadFromFile) {
  for (const auto& r : robotExpectations()) {
    SCOPED_TRACE(r.file);
    const UrdfOptions o = r.physical ? UrdfOptions() : nonPhysical();
    expectSameModel(loadUrdfString(readFile(robotPath(r.file)), o), loadUrdfFile(robotPath(r.file), o));
  }
}

TEST(urdf_string, ErrorsNameTheStringSource) {
  EXPECT_EQ(errorOf([] { loadUrdfString(""); }).rfind("<string>: XML parse error", 0), 0u);
  EXPECT_EQ(errorOf([] { loadUrdfString("<robot name=\"x\"><link name=\"a\"/>"); }).rfind("<string>: XML parse error", 0), 0u);
  EXPECT_EQ(errorOf([] { loadUrdfString("<notarobot/>"); }).rfind("<string>: URDF parse error", 0), 0u);
  const std::string msg = errorOf([] { loadUrdfString(readFile(robotPath("malformed/floating_joint.urdf"))); });
  EXPECT_EQ(msg, "<string>: joint 'free_joint': a floating joint must hang from the root link 'base_link', not from 'link_1'");
  const std::string mimic = errorOf([] { loadUrdfString(readFile(robotPath("malformed/mimic_joint.urdf"))); });
  EXPECT_EQ(mimic.rfind("<string>: mimic joints are not supported: joint 'joint_2' mimics 'joint_1'", 0), 0u) << mimic;
}

TEST(urdf_conventions, MissingAxisDefaultsToX) {
  const Model<double> m = loadUrdfString(document("revolute", "0 0 0", ""));
  EXPECT_MATRIX_NEAR(m.bodyJointAxis(BodyIndex(0)), Vector3<double>(1, 0, 0), 0.0);
  const Model<double> p = loadUrdfString(document("prismatic", "0 0 0", ""));
  EXPECT_EQ(p.bodyJointType(BodyIndex(0)), JointType::Prismatic);
  EXPECT_MATRIX_NEAR(p.bodyJointAxis(BodyIndex(0)), Vector3<double>(1, 0, 0), 0.0);
}

TEST(urdf_conventions, AxisIsNormalised) {
  const Model<double> m = loadUrdfString(document("revolute", "0 0 0", R"(<axis xyz="0 3 4"/>)"));
  EXPECT_MATRIX_NEAR(m.bodyJointAxis(BodyIndex(0)), Vector3<double>(0, 0.6, 0.8), 1e-16);
}

TEST(urdf_conventions, ContinuousJointHasNoPositionLimits) {
  const Model<double> m = loadUrdfString(document("continuous", "0 0 0", R"(<axis xyz="0 0 1"/>)"));
  EXPECT_EQ(m.bodyJointType(BodyIndex(0)), JointType::Continuous);
  const JointLimits<double>& limits = m.joint(m.jointOfBody(BodyIndex(0))).limits;
  EXPECT_TRUE(std::isinf(limits.lower) && limits.lower < 0);
  EXPECT_TRUE(std::isinf(limits.upper) && limits.upper > 0);
  EXPECT_EQ(limits.effort, 5.0);
  EXPECT_EQ(limits.velocity, 2.0);
}

TEST(urdf_conventions, OriginIsChildPoseInParentWithRollPitchYaw) {
  // Including pitches next to ±π/2, where a quaternion → rpy round trip would snap the angles.
  const std::vector<Vector3<double>> angles = {
      {0.3, -0.7, 1.9}, {0.0, 1.5707963267948966, 0.0}, {0.4, 1.5705, -0.2}, {-2.0, -1.5703, 2.5}, {3.0, 0.1, -3.1}};
  for (const auto& rpy : angles) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "%.17g %.17g %.17g", rpy.x(), rpy.y(), rpy.z());
    SCOPED_TRACE(buf);
    const Model<double> m = loadUrdfString(document("revolute", buf, R"(<axis xyz="0 0 1"/>)"));
    const Transform<double>& x = m.treePlacement(BodyIndex(0));
    EXPECT_MATRIX_NEAR(x.rotation(), rotationRollPitchYaw(rpy.x(), rpy.y(), rpy.z()), 1e-15);
    EXPECT_MATRIX_NEAR(x.translation(), Vector3<double>(0.1, 0.2, 0.3), 0.0);
    // The child frame is the joint frame: at q the arm frame is origin · Rot(z, q).
    Workspace<double> ws(m);
    ASSERT_TRUE(isOk(forwardKinematics(m, ws, (VectorX<double>(1) << 0.7).finished())));
    const Transform<double> pose = linkPose(m, ws, m.linkIndex("arm"));
    EXPECT_MATRIX_NEAR(pose.rotation(), Matrix3<double>(x.rotation() * rotationZ(0.7)), 1e-15);
    EXPECT_MATRIX_NEAR(pose.translation(), x.translation(), 0.0);
  }
}

TEST(urdf_conventions, EveryRobotJointOriginUsesRollPitchYaw) {
  // The file values, parsed independently here, against what the loader built.
  const double pi = 3.141592653589793;
  const Model<double> ur5 = loadUrdfFile(robotPath("ur5.urdf"));
  EXPECT_MATRIX_NEAR(ur5.joint(ur5.jointIndex("shoulder_lift_joint")).origin.rotation(),
                     rotationRollPitchYaw(0.0, pi / 2, 0.0), 1e-15);
  EXPECT_MATRIX_NEAR(ur5.joint(ur5.jointIndex("wrist_1_joint")).origin.rotation(),
                     rotationRollPitchYaw(0.0, pi / 2, 0.0), 1e-15);
  const Model<double> torso = loadUrdfFile(robotPath("torso_two_arms.urdf"));
  EXPECT_MATRIX_NEAR(torso.joint(torso.jointIndex("left_upper_arm_joint")).origin.rotation(),
                     rotationRollPitchYaw(0.1, 0.0, 0.0), 1e-15);
  EXPECT_MATRIX_NEAR(torso.joint(torso.jointIndex("left_tool0_joint")).origin.rotation(),
                     rotationRollPitchYaw(pi, 0.0, 0.0), 1e-15);
}

TEST(urdf_conventions, InertialRpyRotatesTheTensor) {
  const std::string xml = R"(<robot name="r">
    <link name="base"/>
    <link name="arm"><inertial><origin xyz="0.1 -0.2 0.3" rpy="0.4 -0.5 1.2"/><mass value="2"/>
      <inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.003" izz="0.05"/></inertial></link>
    <joint name="j" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
  </robot>)";
  const Model<double> m = loadUrdfString(xml);
  const RigidBodyInertia<double>& in = m.linkInertia(m.linkIndex("arm"));
  Matrix3<double> i_urdf;
  i_urdf << 0.03, 0.001, -0.002, 0.001, 0.04, 0.003, -0.002, 0.003, 0.05;
  const Matrix3<double> r = rotationRollPitchYaw(0.4, -0.5, 1.2);
  EXPECT_EQ(in.mass(), 2.0);
  EXPECT_MATRIX_NEAR(in.com(), Vector3<double>(0.1, -0.2, 0.3), 0.0);
  EXPECT_MATRIX_NEAR(in.inertiaAboutCom(), Matrix3<double>(r * i_urdf * r.transpose()), 1e-16);
  EXPECT_EQ(in.inertiaAboutCom(), in.inertiaAboutCom().transpose());
  // The missing <origin> of the joint is the identity.
  EXPECT_EQ(m.treePlacement(BodyIndex(0)).rotation(), Matrix3<double>::Identity());
  EXPECT_EQ(m.treePlacement(BodyIndex(0)).translation(), Vector3<double>::Zero());
}

TEST(urdf_conventions, ChildrenTakeTheFileOrderOfTheirJointsNotTheAlphabet) {
  // urdfdom sorts joints by name; the model must follow the file: zzz before aaa, and the deeper
  // joint mmm (listed first) still comes after its parent joint in the depth-first pre-order.
  const std::string xml = R"(<robot name="order">
    <link name="base"/>
    <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="c"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="mmm" type="continuous"><parent link="b"/><child link="c"/></joint>
    <joint name="zzz" type="continuous"><parent link="base"/><child link="b"/></joint>
    <joint name="aaa" type="continuous"><parent link="base"/><child link="a"/></joint>
    <transmission name="t"><joint name="aaa"/></transmission>
  </robot>)";
  const Model<double> m = loadUrdfString(xml);
  EXPECT_EQ(m.jointNames(), (std::vector<std::string>{"zzz", "mmm", "aaa"}));
  EXPECT_EQ(linkNames(m), (std::vector<std::string>{"base", "b", "c", "a"}));
  EXPECT_EQ(m.parent(BodyIndex(1)), BodyIndex(0));
  EXPECT_EQ(m.parent(BodyIndex(2)), kRootBody);
}

TEST(urdf_conventions, IgnoredElementsDoNotChangeTheModel) {
  // visual, collision, dynamics, safety_controller, calibration, transmission and gazebo tags.
  const std::string plain = document("revolute", "0.1 0.2 0.3", R"(<axis xyz="0 1 0"/>)");
  std::string decorated = plain;
  decorated.insert(decorated.find("<limit"), R"(<dynamics damping="0.7" friction="0.2"/>
    <safety_controller soft_lower_limit="-0.9" soft_upper_limit="0.9" k_position="10" k_velocity="1"/>
    <calibration rising="0.1"/>)");
  decorated.insert(decorated.find("<inertial>"), R"(<visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
    <collision><geometry><cylinder radius="0.1" length="0.2"/></geometry></collision>)");
  decorated.insert(decorated.find("</robot>"), R"(<transmission name="t"><type>x</type><joint name="j"/></transmission>
    <gazebo reference="arm"><material>Gazebo/Red</material></gazebo>)");
  expectSameModel(loadUrdfString(decorated), loadUrdfString(plain));
}

// urdfdom formats some of its messages with the document's text as the printf format (the URDF fuzzer
// crashed it with "%n" in a bad number), so a '%' is refused before urdfdom sees the document:
// anywhere in <robot>'s own attributes and in its links, joints and materials, except in a file name,
// which urdfdom only stores. Elements urdfdom skips keep theirs.
TEST(urdf_string, PercentSignsAreRefusedWhereUrdfdomWouldFormatThem) {
  const std::string plain = document("revolute", "0 0 0", R"(<axis xyz="0 0 1"/>)");
  auto with = [&plain](const std::string& before, const std::string& insert) {
    std::string s = plain;
    s.insert(s.find(before), insert);
    return s;
  };
  const std::string material = with("<link name=\"base\"/>", R"(<material name="grey %s%s%n"/>)");
  EXPECT_CONTAINS(errorOf([&] { loadUrdfString(material); }), "<material> name=\"grey %s%s%n\": a '%' is not allowed here");
  const std::string link_name = with("<link name=\"base\"/>", R"(<link name="tip%n"/>)");
  EXPECT_CONTAINS(errorOf([&] { loadUrdfString(link_name); }), "<link> name=\"tip%n\"");
  const std::string version = with(" name=\"one\"", R"( version="1.%n")");
  EXPECT_CONTAINS(errorOf([&] { loadUrdfString(version); }), "<robot> version=\"1.%n\"");
  std::string mass = plain;
  mass.replace(mass.find("value=\"1\""), 9, "value=\"1%\"");
  EXPECT_CONTAINS(errorOf([&] { loadUrdfString(mass); }), "<mass> value=\"1%\"");
  // Allowed: a mesh file name (URL-encoded), and elements urdfdom does not read.
  const std::string mesh = with("<inertial>", R"(<visual><geometry><mesh filename="package://r/a%20b.stl"/></geometry></visual>)");
  const std::string gazebo = with("</robot>", R"(<gazebo reference="arm"><plugin name="p" filename="x"><load value="50%"/></plugin></gazebo>)");
  expectSameModel(loadUrdfString(mesh), loadUrdfString(plain));
  expectSameModel(loadUrdfString(gazebo), loadUrdfString(plain));
}

TEST(urdf_model, ChainAndSubtreeExtractionOnLoadedModels) {
  const Model<double> torso = loadUrdfFile(robotPath("torso_two_arms.urdf"));
  const Model<double> left = extractChain(torso, "torso", "left_tool0");
  EXPECT_EQ(left.dof(), 5);
  EXPECT_EQ(left.jointNames(), (std::vector<std::string>{"waist_joint", "left_shoulder_joint", "left_upper_arm_joint",
                                                         "left_forearm_joint", "left_wrist_joint"}));
  EXPECT_FALSE(left.hasLink("head"));
  const Model<double> arm = extractSubtree(torso, "right_shoulder_link");
  EXPECT_EQ(arm.rootLinkName(), "right_shoulder_link");
  EXPECT_EQ(arm.dof(), 3);
  const Model<double> lwr = loadUrdfFile(robotPath("kuka_lwr.urdf"));
  const Model<double> upper = extractChain(lwr, "link_0", "link_4");
  EXPECT_EQ(upper.dof(), 4);
}

}  // namespace
}  // namespace vereshchagin
