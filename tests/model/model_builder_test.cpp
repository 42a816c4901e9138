// ModelBuilder, the model's topology and link bookkeeping, chain/subtree extraction, rotor inertias,
// and every validation error (each must name the offending link or joint).

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/matrix_compare.hpp"
#include "support/random_spatial.hpp"

namespace vereshchagin {
namespace {

using test::Random;
using ::testing::HasSubstr;
using Builder = ModelBuilder<double>;
using Inertia = RigidBodyInertia<double>;
using X = Transform<double>;

Inertia body(double mass = 1.0) {
  return Inertia(mass, Eigen::Vector3d(0.1, 0.0, 0.0), Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal().toDenseMatrix());
}

X offset(double x, double y, double z) { return X::fromTranslation(Eigen::Vector3d(x, y, z)); }

/// The message of the ModelError that building throws (fails the test when nothing is thrown).
std::string buildError(const Builder& builder, const BuildOptions& options = BuildOptions()) {
  try {
    builder.build(options);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "build() did not throw";
  return "";
}

/// base -> l1 (revolute) -> l2 (revolute) — a valid two-joint chain to break in the error tests.
Builder twoLinkChain() {
  Builder b;
  b.addLink("base").addLink("l1", body()).addLink("l2", body());
  b.addJoint("j1", JointType::Revolute, "base", "l1", offset(0, 0, 0.3));
  b.addJoint("j2", JointType::Revolute, "l1", "l2", offset(0.5, 0, 0), Eigen::Vector3d::UnitY());
  return b;
}

// --- programmatic build and model order ---------------------------------------------------------------

TEST(ModelBuilder, BuildsAChainWithNormalisedAxesAndPlacements) {
  Builder b;
  b.addLink("base").addLink("l1", body(2.0)).addLink("l2", body(3.0));
  b.addJoint("j1", JointType::Revolute, "base", "l1", offset(0, 0, 0.3), Eigen::Vector3d(0, 0, 2));
  b.addJoint("j2", JointType::Prismatic, "l1", "l2", offset(0.5, 0, 0), Eigen::Vector3d(3, 4, 0));
  const Model<double> m = b.build();
  ASSERT_EQ(m.dof(), 2);
  ASSERT_EQ(m.linkCount(), 3);
  EXPECT_EQ(m.rootLinkName(), "base");
  const BodyIndex b0(0), b1(1);
  EXPECT_EQ(m.parent(b0), kRootBody);
  EXPECT_EQ(m.parent(b1), b0);
  EXPECT_EQ(m.bodyJointType(b0), JointType::Revolute);
  EXPECT_EQ(m.bodyJointType(b1), JointType::Prismatic);
  EXPECT_MATRIX_NEAR(m.bodyJointAxis(b0), Eigen::Vector3d(0, 0, 1), 1e-15);
  EXPECT_MATRIX_NEAR(m.bodyJointAxis(b1), Eigen::Vector3d(0.6, 0.8, 0), 1e-15);
  // Revolute: S = [0; axis]; prismatic: S = [axis; 0].
  EXPECT_MATRIX_NEAR(m.motionSubspace(b0).toVector(), (Vector6<double>() << 0, 0, 0, 0, 0, 1).finished(), 1e-15);
  EXPECT_MATRIX_NEAR(m.motionSubspace(b1).toVector(), (Vector6<double>() << 0.6, 0.8, 0, 0, 0, 0).finished(), 1e-15);
  EXPECT_MATRIX_NEAR(m.treePlacement(b1).translation(), Eigen::Vector3d(0.5, 0, 0), 0.0);
  EXPECT_EQ(m.jointNames(), (std::vector<std::string>{"j1", "j2"}));
  EXPECT_EQ(m.bodyOfJoint(m.jointIndex("j2")), b1);
  EXPECT_EQ(m.linkOfBody(b1), m.linkIndex("l2"));
  EXPECT_DOUBLE_EQ(m.bodyInertia(b1).mass(), 3.0);
  EXPECT_DOUBLE_EQ(m.totalMass(), 5.0);
  EXPECT_EQ(m.tipLinks(), std::vector<LinkIndex>{LinkIndex(2)});
  EXPECT_STREQ(jointTypeName(m.bodyJointType(b1)), "prismatic");
}

TEST(ModelBuilder, ModelOrderIsDepthFirstPreOrderWithChildrenInJointInsertionOrder) {
  Builder b;
  // Links in a scrambled order: the root is whichever link has no parent joint.
  for (const char* name : {"a1", "base", "b1", "a", "b", "a2"}) b.addLink(name, body());
  b.addJoint("jb", JointType::Revolute, "base", "b", offset(0.1, 0, 0));
  b.addJoint("ja", JointType::Revolute, "base", "a", offset(0, 0.1, 0));
  b.addJoint("ja2", JointType::Prismatic, "a", "a2", offset(0, 0, 0.1));
  b.addJoint("jb1", JointType::Continuous, "b", "b1", offset(0.2, 0, 0));
  b.addJoint("ja1", JointType::Revolute, "a", "a1", offset(0, 0.2, 0));
  const Model<double> m = b.build();
  std::vector<std::string> links;
  for (LinkIndex l(0); l < m.linkCount(); ++l) links.push_back(m.linkName(l));
  EXPECT_EQ(links, (std::vector<std::string>{"base", "b", "b1", "a", "a2", "a1"}));
  EXPECT_EQ(m.jointNames(), (std::vector<std::string>{"jb", "jb1", "ja", "ja2", "ja1"}));
  std::vector<BodyIndex> parents;
  for (BodyIndex i(0); i < m.dof(); ++i) parents.push_back(m.parent(i));
  EXPECT_EQ(parents, (std::vector<BodyIndex>{kRootBody, BodyIndex(0), kRootBody, BodyIndex(2), BodyIndex(2)}));
  for (LinkIndex l(1); l < m.linkCount(); ++l) EXPECT_LT(m.parentLink(l), l) << m.linkName(l);
  EXPECT_EQ(m.tipLinks(), (std::vector<LinkIndex>{LinkIndex(2), LinkIndex(4), LinkIndex(5)}));
  EXPECT_TRUE(m.isAncestorLink(m.linkIndex("a"), m.linkIndex("a1")));
  EXPECT_FALSE(m.isAncestorLink(m.linkIndex("b"), m.linkIndex("a1")));
  EXPECT_TRUE(m.isAncestorBody(kRootBody, BodyIndex(4)));
  EXPECT_FALSE(m.isAncestorBody(BodyIndex(0), BodyIndex(4)));
}

// --- fixed links ------------------------------------------------------------------------------------

TEST(ModelBuilder, FixedLinksAreMergedAndStayAddressable) {
  Random rng(101);
  const Inertia i1 = test::randomRigidBodyInertia<double>(rng);
  const Inertia i2 = test::randomRigidBodyInertia<double>(rng);
  const Inertia i_flange = test::randomRigidBodyInertia<double>(rng);
  const Inertia i_stand = test::randomRigidBodyInertia<double>(rng);
  const X o1 = test::randomTransform<double>(rng, 0.5), o2 = test::randomTransform<double>(rng, 0.5);
  const X o_flange = test::randomTransform<double>(rng, 0.5), o_tool = test::randomTransform<double>(rng, 0.5);
  const X o_stand = test::randomTransform<double>(rng, 0.5);
  Builder b;
  b.addLink("base").addLink("stand", i_stand).addLink("l1", i1).addLink("l2", i2);
  b.addLink("flange", i_flange).addLink("tool0");
  b.addJoint("stand_joint", JointType::Fixed, "base", "stand", o_stand);
  b.addJoint("j1", JointType::Revolute, "stand", "l1", o1, rng.unitVector());
  b.addJoint("j2", JointType::Revolute, "l1", "l2", o2, rng.unitVector());
  b.addJoint("flange_joint", JointType::Fixed, "l2", "flange", o_flange);
  b.addJoint("tool_joint", JointType::Fixed, "flange", "tool0", o_tool);
  const Model<double> m = b.build();

  ASSERT_EQ(m.dof(), 2);
  ASSERT_EQ(m.linkCount(), 6);
  ASSERT_EQ(m.jointCount(), 5);
  // The stand is fixed to the root: part of no body, and the first body's placement includes it.
  EXPECT_EQ(m.bodyOfLink(m.linkIndex("stand")), kRootBody);
  const BodyIndex b0(0), b1(1);
  EXPECT_TRUE(m.treePlacement(b0).isApprox(o_stand * o1, 1e-14));
  // tool0 is addressable: it belongs to l2's body, placed by both fixed joints.
  const LinkIndex tool = m.linkIndex("tool0");
  EXPECT_EQ(m.bodyOfLink(tool), b1);
  EXPECT_EQ(m.bodyOfLink(m.linkIndex("flange")), b1);
  EXPECT_TRUE(m.linkPlacement(tool).isApprox(o_flange * o_tool, 1e-14));
  EXPECT_TRUE(m.linkPlacement(m.linkIndex("l2")).isApprox(X(), 0.0));
  EXPECT_EQ(m.tipLinks(), std::vector<LinkIndex>{tool});
  // Body inertia = l2's inertia + the flange's transformed into l2's frame (tool0 is massless).
  const Inertia expected = i2 + i_flange.transformed(o_flange);
  EXPECT_MATRIX_NEAR(m.bodyInertia(b1).matrix(), expected.matrix(), 1e-13);
  EXPECT_NEAR(m.bodyInertia(b1).mass(), i2.mass() + i_flange.mass(), 1e-14);
  EXPECT_MATRIX_NEAR(m.bodyInertia(b0).matrix(), i1.matrix(), 1e-15);
  EXPECT_MATRIX_NEAR(m.linkInertia(m.linkIndex("flange")).matrix(), i_flange.matrix(), 0.0);
  // Fixed joints have no coordinate: bodyOfJoint gives an invalid index for them (it used to throw),
  // while the movable joints map to their bodies. The fixed joints are still joints of the model.
  for (const char* fixed : {"stand_joint", "flange_joint", "tool_joint"}) {
    const JointIndex j = m.jointIndex(fixed);
    EXPECT_EQ(m.joint(j).name, fixed);
    EXPECT_EQ(m.joint(j).type, JointType::Fixed) << fixed;
    EXPECT_FALSE(m.bodyOfJoint(j).isValid()) << fixed;
  }
  EXPECT_EQ(m.jointOfLink(m.linkIndex("stand")), m.jointIndex("stand_joint"));
  EXPECT_EQ(m.bodyOfJoint(m.jointIndex("j1")), b0);
  EXPECT_EQ(m.bodyOfJoint(m.jointIndex("j2")), b1);
  EXPECT_FALSE(m.jointOfLink(m.rootLink()).isValid());
  EXPECT_THAT([&] { m.linkIndex("no_such_link"); }, ::testing::ThrowsMessage<ModelError>(HasSubstr("'no_such_link'")));
  EXPECT_THAT([&] { m.jointIndex("no_such_joint"); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("'no_such_joint'")));
  EXPECT_TRUE(m.hasLink("tool0"));
  EXPECT_FALSE(m.hasLink("tool1"));
}

// --- extraction -------------------------------------------------------------------------------------

/// A tree: base -> l1 -> l2 -> l3 -> tool (fixed, massless), and a branch l1 -> s1 -> s2 whose joints
/// only carry rotor inertia (massless links), plus a massless fixed sensor frame on l2.
Model<double> treeWithMasslessBranch(std::uint32_t seed) {
  Random rng(seed);
  Builder b;
  b.addLink("base", test::randomRigidBodyInertia<double>(rng));
  for (const char* l : {"l1", "l2", "l3"}) b.addLink(l, test::randomRigidBodyInertia<double>(rng));
  b.addLink("tool").addLink("s1").addLink("s2").addLink("sensor");
  b.addJoint("j1", JointType::Revolute, "base", "l1", test::randomTransform<double>(rng, 0.4), rng.unitVector());
  b.addJoint("js1", JointType::Revolute, "l1", "s1", test::randomTransform<double>(rng, 0.4), rng.unitVector(), 0.1);
  b.addJoint("j2", JointType::Prismatic, "l1", "l2", test::randomTransform<double>(rng, 0.4), rng.unitVector());
  b.addJoint("sensor_joint", JointType::Fixed, "l2", "sensor", test::randomTransform<double>(rng, 0.4));
  b.addJoint("js2", JointType::Prismatic, "s1", "s2", test::randomTransform<double>(rng, 0.4), rng.unitVector(), 0.2);
  b.addJoint("j3", JointType::Continuous, "l2", "l3", test::randomTransform<double>(rng, 0.4), rng.unitVector());
  b.addJoint("tool_joint", JointType::Fixed, "l3", "tool", test::randomTransform<double>(rng, 0.4));
  return b.build();
}

TEST(ModelEdit, ExtractChainKeepsThePathAndItsDynamics) {
  const Model<double> full = treeWithMasslessBranch(7);
  ASSERT_EQ(full.jointNames(), (std::vector<std::string>{"j1", "js1", "js2", "j2", "j3"}));
  const Model<double> chain = extractChain(full, "base", "tool");
  std::vector<std::string> links;
  for (LinkIndex l(0); l < chain.linkCount(); ++l) links.push_back(chain.linkName(l));
  EXPECT_EQ(links, (std::vector<std::string>{"base", "l1", "l2", "l3", "tool"}));
  EXPECT_EQ(chain.jointNames(), (std::vector<std::string>{"j1", "j2", "j3"}));
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_FALSE(chain.hasLink("sensor"));  // off the path

  // The removed branch carries no mass: the chain's dynamics are the full model's on the kept joints,
  // whatever the branch does.
  Random rng(8);
  const std::vector<int> kept = {0, 3, 4};  // j1, j2, j3 in the full model's order
  for (int trial = 0; trial < 5; ++trial) {
    const test::State s = test::randomState(full, rng);
    Eigen::VectorXd q(3), qd(3), qdd(3);
    for (int k = 0; k < 3; ++k) {
      q[k] = s.q[kept[k]];
      qd[k] = s.qd[kept[k]];
      qdd[k] = s.qdd[kept[k]];
    }
    const Eigen::VectorXd tau_full = test::inverseDynamics(full, s.q, s.qd, s.qdd, test::standardGravity());
    const Eigen::VectorXd tau_chain = test::inverseDynamics(chain, q, qd, qdd, test::standardGravity());
    const Eigen::MatrixXd m_full = test::massMatrix(full, s.q), m_chain = test::massMatrix(chain, q);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(tau_chain[a], tau_full[kept[a]], 1e-11 * (1.0 + tau_full.cwiseAbs().maxCoeff()));
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(m_chain(a, c), m_full(kept[a], kept[c]), 1e-12);
    }
    // Tool pose is unchanged.
    EXPECT_TRUE(test::poseAt(chain, q, chain.linkIndex("tool")).isApprox(test::poseAt(full, s.q, full.linkIndex("tool")), 1e-12));
  }
}

TEST(ModelEdit, ExtractFromAnInnerLinkMatchesTheFullModelWithTheUpperJointsAtRest) {
  // A chain extracted below link_2: the upper joints at q = q̇ = q̈ = 0 carry the new root, and gravity
  // must be written in the new root's frame.
  RandomModelOptions o;
  o.links = 8;
  o.prismatic_fraction = 0.2;
  o.fixed_fraction = 0.2;
  const Model<double> full = randomModel<double>(o, 31);
  const Model<double> chain = extractChain(full, "link_2", "link_8");
  const Model<double> subtree = extractSubtree(full, "link_2");
  EXPECT_EQ(chain.rootLinkName(), "link_2");
  EXPECT_EQ(chain.linkCount(), 7);
  EXPECT_EQ(subtree.linkCount(), 7);
  const int shift = full.dof() - chain.dof();  // movable joints above link_2
  ASSERT_GE(shift, 1);
  ASSERT_EQ(subtree.dof(), chain.dof());
  const Eigen::Matrix3d r_root = test::poseAt(full, Eigen::VectorXd::Zero(full.dof()), full.linkIndex("link_2")).rotation();
  const Eigen::Vector3d g_local = r_root.transpose() * test::standardGravity();
  Random rng(32);
  for (int trial = 0; trial < 5; ++trial) {
    test::State s = test::randomState(full, rng);
    s.q.head(shift).setZero();
    s.qd.head(shift).setZero();
    s.qdd.head(shift).setZero();
    const Eigen::VectorXd tau_full = test::inverseDynamics(full, s.q, s.qd, s.qdd, test::standardGravity());
    const Eigen::VectorXd q = s.q.tail(chain.dof()), qd = s.qd.tail(chain.dof()), qdd = s.qdd.tail(chain.dof());
    for (const Model<double>* part : {&chain, &subtree}) {
      const Eigen::VectorXd tau = test::inverseDynamics(*part, q, qd, qdd, g_local);
      EXPECT_MATRIX_NEAR(tau, tau_full.tail(chain.dof()), 1e-11);
      EXPECT_MATRIX_NEAR(test::massMatrix(*part, q),
                         test::massMatrix(full, s.q).bottomRightCorner(chain.dof(), chain.dof()), 1e-12);
    }
  }
}

TEST(ModelEdit, ExtractSubtreeKeepsEverythingBelowTheRoot) {
  const Model<double> full = treeWithMasslessBranch(9);
  const Model<double> sub = extractSubtree(full, "l1");
  std::vector<std::string> links;
  for (LinkIndex l(0); l < sub.linkCount(); ++l) links.push_back(sub.linkName(l));
  EXPECT_EQ(links, (std::vector<std::string>{"l1", "s1", "s2", "l2", "sensor", "l3", "tool"}));
  EXPECT_EQ(sub.jointNames(), (std::vector<std::string>{"js1", "js2", "j2", "j3"}));
  EXPECT_EQ(sub.dof(), 4);
  EXPECT_DOUBLE_EQ(sub.rotorInertia(BodyIndex(1)), 0.2);
}

TEST(ModelEdit, ExtractChainNeedsAnAncestor) {
  const Model<double> full = treeWithMasslessBranch(7);
  EXPECT_THAT([&] { extractChain(full, "l3", "l1"); },
              ::testing::ThrowsMessage<ModelError>(AllOf(HasSubstr("'l3'"), HasSubstr("'l1'"))));
  EXPECT_THAT([&] { extractChain(full, "s1", "tool"); },
              ::testing::ThrowsMessage<ModelError>(AllOf(HasSubstr("'s1'"), HasSubstr("'tool'"))));
  EXPECT_THAT([&] { extractChain(full, "base", "nowhere"); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("'nowhere'")));
  // A one-link chain is allowed and has no joints.
  EXPECT_EQ(extractChain(full, "l2", "l2").dof(), 0);
}

TEST(ModelEdit, WithRotorInertiasAddsExactlyDOnTheDiagonal) {
  RandomModelOptions o;
  o.links = 6;
  o.tree = true;
  const Model<double> m = randomModel<double>(o, 41);
  Random rng(42);
  const Eigen::VectorXd d = rng.matrix(m.dof(), 1, 0.05, 0.5);
  const Model<double> md = withRotorInertias(m, d);
  for (BodyIndex b(0); b < m.dof(); ++b) {
    EXPECT_EQ(m.rotorInertia(b), 0.0);
    EXPECT_EQ(md.rotorInertia(b), d[b]);
  }
  const Eigen::VectorXd q = rng.matrix(m.dof(), 1, -2.0, 2.0);
  const Eigen::MatrixXd diff = test::massMatrix(md, q) - test::massMatrix(m, q);
  EXPECT_MATRIX_NEAR(diff, Eigen::MatrixXd(d.asDiagonal()), 1e-14);
  EXPECT_THAT([&] { withRotorInertias(m, Eigen::VectorXd::Zero(m.dof() + 1)); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("expected " + std::to_string(m.dof()))));
  EXPECT_THAT([&] { withRotorInertias(m, Eigen::VectorXd::Constant(m.dof(), -1.0)); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("rotor inertia")));
  // A free-flyer's six bodies are one joint: a value on any of them is refused (only the last one
  // used to be checked, and the others were dropped without a word).
  const Model<double> flyer = withRootJoint(m, RootJoint::FreeFlyer);
  for (int k = 0; k < 6; ++k) {
    Eigen::VectorXd on_base = Eigen::VectorXd::Zero(flyer.dof());
    on_base[k] = 50.0;
    EXPECT_THAT([&] { withRotorInertias(flyer, on_base); },
                ::testing::ThrowsMessage<ModelError>(AllOf(HasSubstr("entry " + std::to_string(k)), HasSubstr("'root_joint'"),
                                                           HasSubstr("one-DoF joints only"))));
  }
  Eigen::VectorXd on_arm = Eigen::VectorXd::Zero(flyer.dof());
  on_arm.tail(m.dof()) = d;
  const Model<double> flyer_d = withRotorInertias(flyer, on_arm);
  for (BodyIndex b(0); b < flyer.dof(); ++b) EXPECT_EQ(flyer_d.rotorInertia(b), on_arm[b]);
}

// --- validation errors ------------------------------------------------------------------------------

TEST(ModelValidation, TheReferenceChainBuilds) { EXPECT_NO_THROW(twoLinkChain().build()); }

TEST(ModelValidation, DuplicateNames) {
  Builder b = twoLinkChain();
  b.addLink("l1", body());
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("duplicate link"), HasSubstr("'l1'")));
  Builder c = twoLinkChain();
  c.addLink("l3", body());
  c.addJoint("j2", JointType::Revolute, "l2", "l3", offset(0.5, 0, 0));
  EXPECT_THAT(buildError(c), AllOf(HasSubstr("duplicate joint"), HasSubstr("'j2'")));
}

TEST(ModelValidation, UnknownLinks) {
  Builder b = twoLinkChain();
  b.addLink("l3", body());
  b.addJoint("j3", JointType::Revolute, "ghost", "l3", X());
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j3'"), HasSubstr("parent link 'ghost'")));
  Builder c = twoLinkChain();
  c.addJoint("j3", JointType::Revolute, "l2", "phantom", X());
  EXPECT_THAT(buildError(c), AllOf(HasSubstr("'j3'"), HasSubstr("child link 'phantom'")));
}

TEST(ModelValidation, TwoParents) {
  Builder b = twoLinkChain();
  b.addJoint("j3", JointType::Revolute, "base", "l2", X());
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("'l2'"), HasSubstr("two parent joints"), HasSubstr("'j2'"),
                                   HasSubstr("'j3'")));
}

TEST(ModelValidation, SeveralRootsAreListed) {
  Builder b = twoLinkChain();
  b.addLink("floating_a", body()).addLink("floating_b", body());
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("3 root links"), HasSubstr("'base'"), HasSubstr("'floating_a'"),
                                   HasSubstr("'floating_b'")));
}

TEST(ModelValidation, Cycles) {
  // A loop hanging off a proper root: the links of the loop are not connected to the root.
  Builder b = twoLinkChain();
  b.addLink("c1", body()).addLink("c2", body());
  b.addJoint("jc1", JointType::Revolute, "c2", "c1", X());
  b.addJoint("jc2", JointType::Revolute, "c1", "c2", X());
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("cycle"), HasSubstr("'c1'"), HasSubstr("'base'")));
  // Every link in a loop: no root at all; the joints of the loop are named.
  Builder c;
  c.addLink("a", body()).addLink("b", body()).addLink("c", body());
  c.addJoint("ab", JointType::Revolute, "a", "b", X());
  c.addJoint("bc", JointType::Revolute, "b", "c", X());
  c.addJoint("ca", JointType::Revolute, "c", "a", X());
  EXPECT_THAT(buildError(c), AllOf(HasSubstr("cycle"), HasSubstr("'ab'"), HasSubstr("'bc'"), HasSubstr("'ca'")));
}

TEST(ModelValidation, SelfLoop) {
  Builder b = twoLinkChain();
  b.addJoint("loop", JointType::Revolute, "l2", "l2", X());
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("'loop'"), HasSubstr("'l2'"), HasSubstr("itself")));
}

TEST(ModelValidation, EmptyModelAndEmptyNames) {
  EXPECT_THAT(buildError(Builder()), HasSubstr("no links"));
  Builder b = twoLinkChain();
  b.addLink("", body());
  EXPECT_THAT(buildError(b), HasSubstr("empty name"));
}

TEST(ModelValidation, NonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  {
    Builder b = twoLinkChain();
    b.addLink("l3", body());
    b.addJoint("j3", JointType::Revolute, "l2", "l3", offset(nan, 0, 0));
    EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j3'"), HasSubstr("origin is not finite")));
  }
  {
    Builder b = twoLinkChain();
    b.addLink("l3", body());
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    r(1, 2) = inf;
    b.addJoint("j3", JointType::Revolute, "l2", "l3", X(r, Eigen::Vector3d::Zero()));
    EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j3'"), HasSubstr("origin is not finite")));
  }
  {
    Builder b = twoLinkChain();
    b.addLink("l3", body());
    b.addJoint("j3", JointType::Prismatic, "l2", "l3", X(), Eigen::Vector3d(0, nan, 1));
    EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j3'"), HasSubstr("axis is not finite")));
  }
  for (int which = 0; which < 3; ++which) {
    Inertia bad = body();
    if (which == 0) bad = Inertia(nan, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    if (which == 1) bad = Inertia(1.0, Eigen::Vector3d(0, 0, nan), Eigen::Matrix3d::Identity());
    if (which == 2) bad = Inertia(1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Constant(inf));
    Builder b = twoLinkChain();
    b.addLink("bad_link", bad);
    b.addJoint("j3", JointType::Revolute, "l2", "bad_link", X());
    EXPECT_THAT(buildError(b), AllOf(HasSubstr("'bad_link'"), HasSubstr("not finite"))) << which;
    // Finiteness is checked even when non-physical inertias are accepted.
    EXPECT_THAT(buildError(b, BuildOptions{false}), HasSubstr("'bad_link'")) << which;
  }
  {
    Builder b = twoLinkChain();
    b.addLink("l3", body());
    b.addJoint("j3", JointType::Revolute, "l2", "l3", X(), Eigen::Vector3d::UnitZ(), nan);
    EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j3'"), HasSubstr("rotor inertia")));
  }
}

TEST(ModelValidation, JointLimitsThatCannotBe) {
  // Nothing checked them: randomConfiguration ignored a lower limit above the upper one without a word.
  auto withLimits = [](double lower, double upper, double velocity, double effort) {
    Builder b = twoLinkChain();
    b.addLink("l3", body());
    JointDescription<double> j;
    j.name = "j3";
    j.type = JointType::Revolute;
    j.parent = "l2";
    j.child = "l3";
    j.limits = {lower, upper, velocity, effort};
    b.addJoint(j);
    return b;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(buildError(withLimits(1.0, -1.0, 1.0, 1.0)), AllOf(HasSubstr("'j3'"), HasSubstr("lower limit is above the upper")));
  for (const auto& l : {std::array<double, 4>{nan, 1, 1, 1}, {-1, nan, 1, 1}, {-1, 1, nan, 1}, {-1, 1, 1, nan}})
    EXPECT_THAT(buildError(withLimits(l[0], l[1], l[2], l[3])), AllOf(HasSubstr("'j3'"), HasSubstr("a limit is NaN")));
  EXPECT_THAT(buildError(withLimits(-1, 1, -5, 1)), HasSubstr("velocity and effort limits must not be negative"));
  EXPECT_THAT(buildError(withLimits(-1, 1, 1, -5)), HasSubstr("velocity and effort limits must not be negative"));
  // Equal limits (URDF's continuous joints give 0, 0), unlimited ones, and zero velocity and effort build.
  EXPECT_NO_THROW(withLimits(0, 0, 0, 0).build());
  EXPECT_NO_THROW(withLimits(-inf, inf, inf, inf).build());
}

TEST(ModelValidation, ZeroAxis) {
  Builder b = twoLinkChain();
  b.addLink("l3", body());
  b.addJoint("j3", JointType::Continuous, "l2", "l3", X(), Eigen::Vector3d::Zero());
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j3'"), HasSubstr("axis is zero")));
  // An axis whose norm overflows is a direction all the same (it used to be normalised to zero).
  for (const double big : {1e200, 1e308}) {
    Builder h = twoLinkChain();
    h.addLink("l3", body());
    h.addJoint("j3", JointType::Continuous, "l2", "l3", X(), Eigen::Vector3d(0, -big, big));
    const Model<double> m = h.build();
    const BodyIndex j3 = m.bodyOfLink(m.linkIndex("l3"));
    EXPECT_MATRIX_NEAR(m.joint(m.jointOfBody(j3)).axis, Eigen::Vector3d(0, -1, 1).normalized(), 1e-16) << big;
  }
  // A fixed joint's axis is ignored.
  Builder c = twoLinkChain();
  c.addLink("l3", body());
  c.addJoint("j3", JointType::Fixed, "l2", "l3", X(), Eigen::Vector3d::Zero());
  EXPECT_NO_THROW(c.build());
}

TEST(ModelValidation, OriginMustBeAProperRotation) {
  Random rng(5);
  const Eigen::Matrix3d r = rng.rotation();
  const Eigen::Matrix3d bad[] = {1.01 * r, -r, r * Eigen::Vector3d(1, 1, -1).asDiagonal(),
                                 r + 1e-3 * Eigen::Matrix3d::Ones()};
  for (const Eigen::Matrix3d& m : bad) {
    Builder b = twoLinkChain();
    b.addLink("l3", body());
    b.addJoint("j3", JointType::Fixed, "l2", "l3", X(m, Eigen::Vector3d::Zero()));
    EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j3'"), HasSubstr("not a proper rotation")));
  }
  Builder ok = twoLinkChain();
  ok.addLink("l3", body());
  ok.addJoint("j3", JointType::Fixed, "l2", "l3", X(r, Eigen::Vector3d::Zero()));
  EXPECT_NO_THROW(ok.build());
}

TEST(ModelValidation, NegativeRotorInertia) {
  Builder b = twoLinkChain();
  b.setRotorInertia("j2", -0.01);
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("'j2'"), HasSubstr("non-negative")));
  EXPECT_THAT([&] { b.setRotorInertia("j9", 0.1); }, ::testing::ThrowsMessage<ModelError>(HasSubstr("'j9'")));
}

TEST(ModelValidation, NonPhysicalInertiaIsRejectedUnlessAllowed) {
  const Inertia negative_mass(-1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 0.01);
  const Inertia triangle(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.01, 0.01, 0.03).asDiagonal().toDenseMatrix());
  const Inertia indefinite(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.01, 0.01, -0.001).asDiagonal().toDenseMatrix());
  const Inertia zero_mass_with_inertia(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 0.01);
  const std::pair<Inertia, const char*> cases[] = {{negative_mass, "mass is not positive"},
                                                   {triangle, "triangle inequality"},
                                                   {indefinite, "not positive definite"},
                                                   {zero_mass_with_inertia, "mass is not positive"}};
  for (const auto& [inertia, reason] : cases) {
    Builder b = twoLinkChain();
    b.addLink("odd", inertia);
    b.addJoint("j3", JointType::Revolute, "l2", "odd", offset(0.2, 0, 0));
    EXPECT_THAT(buildError(b), AllOf(HasSubstr("'odd'"), HasSubstr(reason), HasSubstr("require_physical_inertia")));
    Model<double> m = b.build(BuildOptions{false});
    EXPECT_EQ(m.dof(), 3);
    EXPECT_DOUBLE_EQ(m.bodyInertia(BodyIndex(2)).mass(), inertia.mass());
  }
}

TEST(ModelValidation, MasslessMovingSubtreeIsRejected) {
  Builder b = twoLinkChain();
  b.addLink("ghost").addLink("ghost_tip");
  b.addJoint("jg", JointType::Revolute, "l2", "ghost", offset(0.2, 0, 0));
  b.addJoint("jg_fixed", JointType::Fixed, "ghost", "ghost_tip", offset(0.2, 0, 0));
  EXPECT_THAT(buildError(b), AllOf(HasSubstr("'jg'"), HasSubstr("moves no mass")));
  // Also when non-physical inertias are allowed: a joint that moves nothing makes M singular whatever
  // the other inertias are (before, such a model loaded and ABA divided by D = 0).
  BuildOptions lenient;
  lenient.require_physical_inertia = false;
  EXPECT_THAT(buildError(b, lenient), AllOf(HasSubstr("'jg'"), HasSubstr("moves no mass")));
  // A massless link below it on a further movable joint does not help either: both are named in turn.
  Builder c = twoLinkChain();
  c.addLink("ghost").addLink("ghost2");
  c.addJoint("jg", JointType::Revolute, "l2", "ghost", offset(0.2, 0, 0));
  c.addJoint("jg2", JointType::Prismatic, "ghost", "ghost2", offset(0.2, 0, 0));
  EXPECT_THAT(buildError(c), AllOf(HasSubstr("'jg'"), HasSubstr("moves no mass")));
  // Rotor inertia, or mass further down, makes it valid.
  b.setRotorInertia("jg", 0.05);
  EXPECT_NO_THROW(b.build());
  Builder d = twoLinkChain();
  d.addLink("ghost").addLink("weight", body());
  d.addJoint("jg", JointType::Revolute, "l2", "ghost", offset(0.2, 0, 0));
  d.addJoint("jw", JointType::Fixed, "ghost", "weight", offset(0.2, 0, 0));
  EXPECT_NO_THROW(d.build());
}

}  // namespace
}  // namespace vereshchagin
