// The random-robot generator: determinism, naming, topology, and that what it draws is what the
// options promise (physical inertias, general axes and origins, the joint-type mix, rotors, tools).

#include <algorithm>
#include <cstdio>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/matrix_compare.hpp"
#include "vereshchagin/model/random_model.hpp"

namespace vereshchagin {
namespace {

using ::testing::HasSubstr;

bool sameModel(const Model<double>& a, const Model<double>& b) {
  if (a.linkCount() != b.linkCount() || a.dof() != b.dof() || a.jointCount() != b.jointCount()) return false;
  for (LinkIndex l(0); l < a.linkCount(); ++l)
    if (a.linkName(l) != b.linkName(l) || a.linkInertia(l).matrix() != b.linkInertia(l).matrix()) return false;
  for (JointIndex j(0); j < a.jointCount(); ++j) {
    const auto &x = a.joint(j), &y = b.joint(j);
    if (x.name != y.name || x.type != y.type || x.parent != y.parent || x.axis != y.axis ||
        x.origin.rotation() != y.origin.rotation() || x.origin.translation() != y.origin.translation() ||
        x.rotor_inertia != y.rotor_inertia)
      return false;
  }
  return true;
}

TEST(RandomModel, IsDeterministicInTheSeed) {
  RandomModelOptions o;
  o.links = 20;
  o.tree = true;
  o.rotor_inertia_fraction = 0.5;
  o.tool_frames = 2;
  EXPECT_TRUE(sameModel(randomModel<double>(o, 5), randomModel<double>(o, 5)));
  EXPECT_FALSE(sameModel(randomModel<double>(o, 5), randomModel<double>(o, 6)));
  // The draws are mt19937's standard-fixed sequence mapped by u = x / 2^32: the 10000th output of
  // std::mt19937 with the default seed 5489 is 4123659995 (C++ standard, [rand.predef]).
  detail::RandomDraws draws(5489);
  for (int k = 1; k < 10000; ++k) draws.uniform(0.0, 1.0);
  EXPECT_EQ(draws.uniform(0.0, 4294967296.0), 4123659995.0);
  EXPECT_EQ(randomJointVector<double>(4, 9, 2.0), randomJointVector<double>(4, 9, 2.0));
  EXPECT_NE(randomJointVector<double>(4, 9, 2.0), randomJointVector<double>(4, 10, 2.0));
  EXPECT_LE(randomJointVector<double>(50, 9, 2.0).cwiseAbs().maxCoeff(), 2.0);
  EXPECT_GT(randomJointVector<double>(50, 9, 2.0).cwiseAbs().maxCoeff(), 1.5);
}

TEST(RandomModel, FloatAndDoubleDescribeTheSameRobot) {
  RandomModelOptions o;
  o.links = 9;
  o.tree = true;
  const Model<double> d = randomModel<double>(o, 77);
  const Model<float> f = randomModel<float>(o, 77);
  ASSERT_EQ(d.dof(), f.dof());
  ASSERT_EQ(d.linkCount(), f.linkCount());
  for (BodyIndex b(0); b < d.dof(); ++b) {
    EXPECT_EQ(d.joint(d.jointOfBody(b)).name, f.joint(f.jointOfBody(b)).name);
    EXPECT_MATRIX_NEAR(d.bodyInertia(b).matrix().cast<float>(), f.bodyInertia(b).matrix(), 1e-5);
    EXPECT_MATRIX_NEAR(d.treePlacement(b).motionMatrix().cast<float>(), f.treePlacement(b).motionMatrix(), 1e-5);
  }
}

TEST(RandomModel, ChainNamingAndTopology) {
  RandomModelOptions o;
  o.links = 12;
  const Model<double> m = randomModel<double>(o, 3);
  ASSERT_EQ(m.linkCount(), 13);
  ASSERT_EQ(m.jointCount(), 12);
  for (LinkIndex l(0); l < m.linkCount(); ++l) {
    EXPECT_EQ(m.linkName(l), "link_" + std::to_string(l.value()));  // a chain's model order is its numbering
    if (l > 0) {
      EXPECT_EQ(m.parentLink(l), LinkIndex(l - 1));
      EXPECT_EQ(m.joint(m.jointOfLink(l)).name, "joint_" + std::to_string(l.value()));
    }
  }
  EXPECT_EQ(m.tipLinks(), std::vector<LinkIndex>{LinkIndex(12)});
}

TEST(RandomModel, TreesBranch) {
  RandomModelOptions o;
  o.links = 30;
  o.tree = true;
  const Model<double> m = randomModel<double>(o, 4);
  ASSERT_EQ(m.linkCount(), 31);
  std::vector<int> children(31, 0);
  for (LinkIndex l(1); l < m.linkCount(); ++l) {
    ++children[static_cast<std::size_t>(m.parentLink(l).value())];
    // joint_k always has child link_k.
    const JointDescription<double>& jd = m.joint(m.jointOfLink(l));
    EXPECT_EQ(jd.name, "joint_" + jd.child.substr(5));
  }
  EXPECT_GE(*std::max_element(children.begin(), children.end()), 3);
  EXPECT_GE(m.tipLinks().size(), 5u);
}

TEST(RandomModel, DrawsWhatTheOptionsPromise) {
  RandomModelOptions o;
  o.links = 400;
  o.tree = true;
  o.prismatic_fraction = 0.3;
  o.fixed_fraction = 0.2;
  o.rotor_inertia_fraction = 0.5;
  o.tool_frames = 3;
  const Model<double> m = randomModel<double>(o, 8);
  ASSERT_EQ(m.linkCount(), 404);
  int fixed = 0, prismatic = 0, revolute = 0, continuous = 0, rotors = 0, general_axes = 0;
  for (LinkIndex l(0); l < m.linkCount(); ++l) {
    const RigidBodyInertia<double>& inertia = m.linkInertia(l);
    if (m.linkName(l).rfind("tool_", 0) == 0) {
      EXPECT_TRUE(isMassless(inertia));
      const std::vector<LinkIndex> tips = m.tipLinks();
      EXPECT_NE(std::find(tips.begin(), tips.end(), l), tips.end()) << m.linkName(l);
      EXPECT_EQ(m.joint(m.jointOfLink(l)).type, JointType::Fixed);
      continue;
    }
    EXPECT_TRUE(inertia.isPhysicallyValid()) << m.linkName(l);
    EXPECT_GE(inertia.mass(), 0.5);
    EXPECT_LE(inertia.mass(), 5.0);
    EXPECT_LE(inertia.com().cwiseAbs().maxCoeff(), 0.2);
  }
  for (JointIndex j(0); j < m.jointCount(); ++j) {
    const JointDescription<double>& jd = m.joint(j);
    const double offset = jd.origin.translation().norm();
    EXPECT_GE(offset, 0.1 - 1e-12) << jd.name;
    EXPECT_LE(offset, 0.5 + 1e-12) << jd.name;
    EXPECT_NEAR((jd.origin.rotation().transpose() * jd.origin.rotation() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
    if (jd.name.rfind("tool_joint_", 0) == 0) {
      EXPECT_EQ(jd.type, JointType::Fixed);
      continue;
    }
    fixed += jd.type == JointType::Fixed;
    prismatic += jd.type == JointType::Prismatic;
    revolute += jd.type == JointType::Revolute;
    continuous += jd.type == JointType::Continuous;
    rotors += jd.rotor_inertia > 0;
    if (isMovable(jd.type)) {
      EXPECT_NEAR(jd.axis.norm(), 1.0, 1e-14);
      general_axes += jd.axis.cwiseAbs().minCoeff() > 0.05;
      if (jd.rotor_inertia > 0) {
        EXPECT_GE(jd.rotor_inertia, 0.01);
        EXPECT_LE(jd.rotor_inertia, 0.2);
      }
    } else {
      EXPECT_EQ(jd.rotor_inertia, 0.0);
    }
  }
  // 400 draws: each share within a generous band around its probability.
  EXPECT_NEAR(fixed / 400.0, 0.2, 0.06);
  EXPECT_NEAR(prismatic / 400.0, 0.3, 0.07);
  EXPECT_NEAR(continuous / static_cast<double>(revolute + continuous), 0.3, 0.08);
  EXPECT_NEAR(rotors / static_cast<double>(400 - fixed), 0.5, 0.08);
  EXPECT_GT(general_axes, (400 - fixed) / 2);
  EXPECT_EQ(m.dof(), 400 - fixed);
}

TEST(RandomModel, OptionsSwitchFeaturesOff) {
  RandomModelOptions o;
  o.links = 50;
  o.prismatic_fraction = 0.0;
  o.fixed_fraction = 0.0;
  o.random_axes = false;
  o.massive_root = false;
  const Model<double> m = randomModel<double>(o, 10);
  EXPECT_EQ(m.dof(), 50);
  EXPECT_TRUE(isMassless(m.linkInertia(m.rootLink())));
  for (BodyIndex b(0); b < m.dof(); ++b) {
    EXPECT_TRUE(isRotational(m.bodyJointType(b)));
    EXPECT_EQ(m.bodyJointAxis(b), Eigen::Vector3d::UnitZ());
    EXPECT_EQ(m.rotorInertia(b), 0.0);
  }
  o.links = 0;
  const Model<double> lone = randomModel<double>(o, 10);
  EXPECT_EQ(lone.dof(), 0);
  EXPECT_EQ(lone.linkCount(), 1);
}

TEST(RandomModel, TheSuiteRobotsCoverEveryFeature) {
  // The robots the dynamics and kinematics tests run on must, between them, exercise everything.
  int trees = 0, branching = 0, prismatic = 0, revolute = 0, continuous = 0, fixed_in_body = 0, fixed_to_root = 0,
      rotors = 0, tools = 0, max_dof = 0;
  for (const test::RobotCase& c : test::robotCases()) {
    const Model<double> m = randomModel<double>(c.options, c.seed);
    max_dof = std::max(max_dof, m.dof());
    trees += c.options.tree;
    std::vector<int> children(static_cast<std::size_t>(m.linkCount()), 0);
    for (LinkIndex l(1); l < m.linkCount(); ++l) {
      ++children[static_cast<std::size_t>(m.parentLink(l).value())];
      const JointType t = m.joint(m.jointOfLink(l)).type;
      const bool tool = m.linkName(l).rfind("tool_", 0) == 0;
      tools += tool;
      if (t == JointType::Fixed && !tool) (m.bodyOfLink(l) == kRootBody ? fixed_to_root : fixed_in_body) += 1;
    }
    branching += *std::max_element(children.begin(), children.end()) >= 2;
    for (BodyIndex b(0); b < m.dof(); ++b) {
      prismatic += m.bodyJointType(b) == JointType::Prismatic;
      revolute += m.bodyJointType(b) == JointType::Revolute;
      continuous += m.bodyJointType(b) == JointType::Continuous;
      rotors += m.rotorInertia(b) > 0;
    }
  }
  EXPECT_GE(trees, 3);
  EXPECT_GE(branching, 3);
  EXPECT_GE(prismatic, 5);
  EXPECT_GE(revolute, 5);
  EXPECT_GE(continuous, 3);
  EXPECT_GE(fixed_in_body, 3);
  EXPECT_GE(rotors, 5);
  EXPECT_GE(tools, 6);
  EXPECT_GE(max_dof, 20);
  std::printf("suite robots: %d prismatic, %d revolute, %d continuous, %d fixed links in a body, %d fixed to the root, "
              "%d rotors, %d tools, up to %d dof\n",
              prismatic, revolute, continuous, fixed_in_body, fixed_to_root, rotors, tools, max_dof);
}

TEST(RandomModel, RejectsInconsistentOptions) {
  auto error = [](RandomModelOptions o) {
    try {
      randomModel<double>(o, 1);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  RandomModelOptions o;
  o.links = -1;
  EXPECT_THAT(error(o), HasSubstr("links"));
  o = RandomModelOptions();
  o.prismatic_fraction = 0.7;
  o.fixed_fraction = 0.5;
  EXPECT_THAT(error(o), HasSubstr("fraction"));
  o = RandomModelOptions();
  o.min_mass = 0.0;
  EXPECT_THAT(error(o), HasSubstr("min_mass"));
  o = RandomModelOptions();
  o.min_offset = 0.6;
  EXPECT_THAT(error(o), HasSubstr("min_offset"));
  o = RandomModelOptions();
  o.tool_frames = -2;
  EXPECT_THAT(error(o), HasSubstr("tool_frames"));
}

}  // namespace
}  // namespace vereshchagin
