// Independent cross-check against KDL (orocos_kdl 1.5.1 + kdl_parser): the same URDF file parsed by
// kdl_parser, the chain root → tool0 (fixed tool0 segment included; KDL's FK/RNE/FD handle fixed
// segments), compared at random states: tip and per-link FK, RNEA with and without a tool wrench, and
// forward dynamics (ChainFdSolver_RNE) against our ABA, also with KDL's joint (rotor) inertia.
//
// KDL conventions used: ChainIdSolver_RNE / ChainFdSolver_RNE take gravity g itself;
// f_ext[i] is the wrench applied by the environment on segment i, in segment i's tip frame (= the URDF
// link frame) with the reference point at its origin — our ReferenceFrame::Link.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "support/random.hpp"
#include "support/status_assertions.hpp"
#include "vereshchagin/io/urdf.hpp"
#include "vereshchagin/precompiled.hpp"

namespace vereshchagin {
namespace {

std::string robotPath(const std::string& file) { return std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/" + file; }

KDL::JntArray toKdl(const VectorX<double>& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}
Transform<double> fromKdl(const KDL::Frame& f) {
  Matrix3<double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = f.M(i, j);
  return Transform<double>(r, Vector3<double>(f.p.x(), f.p.y(), f.p.z()));
}
VectorX<double> uniformVector(test::Random& rng, int n, double lo, double hi) {
  VectorX<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = rng.uniform(lo, hi);
  return v;
}

/// The same chain with KDL joint inertia d[k] on the k-th movable joint (kdl_parser 1.14 ignores
/// rotor inertia, so the joints are rebuilt).
KDL::Chain withJointInertia(const KDL::Chain& chain, const std::vector<double>& d) {
  KDL::Chain out;
  std::size_t k = 0;
  for (unsigned i = 0; i < chain.getNrOfSegments(); ++i) {
    const KDL::Segment& s = chain.getSegment(i);
    const KDL::Joint& j = s.getJoint();
    if (j.getType() == KDL::Joint::Fixed) {
      out.addSegment(s);
      continue;
    }
    const KDL::Joint jd(j.getName(), j.JointOrigin(), j.JointAxis(), j.getType(), 1.0, 0.0, d.at(k++));
    out.addSegment(KDL::Segment(s.getName(), jd, s.getFrameToTip(), s.getInertia()));
  }
  return out;
}

/// max |a − b| and the same relative to max(1, max |a|, max |b|).
struct Difference {
  double absolute = 0.0;
  double relative = 0.0;
  double magnitude = 0.0;  // largest |value| seen
  void add(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    const double abs_diff = (a - b).cwiseAbs().maxCoeff();
    const double scale = std::max({1.0, a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()});
    absolute = std::max(absolute, abs_diff);
    relative = std::max(relative, abs_diff / scale);
    magnitude = std::max(magnitude, scale);
  }
};

struct CrossCheckCase {
  std::string file;
  bool physical;
  std::string root;
  std::string tip;
  std::vector<double> rotor_inertia;  // empty: none
  // Tolerances on the relative differences.
  double fk_tol, rnea_tol, fd_tol;
};

void crossCheck(const CrossCheckCase& c) {
  const std::string path = robotPath(c.file);
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(path, tree)) << path;
  KDL::Chain parsed_chain;
  ASSERT_TRUE(tree.getChain(c.root, c.tip, parsed_chain));
  const KDL::Chain chain = c.rotor_inertia.empty() ? parsed_chain : withJointInertia(parsed_chain, c.rotor_inertia);

  UrdfOptions options;
  options.build.require_physical_inertia = c.physical;
  const Model<double> full = loadUrdfFile(path, options);
  if (!c.rotor_inertia.empty())
    for (BodyIndex b(0); b < full.dof(); ++b)
      options.rotor_inertia[full.joint(full.jointOfBody(b)).name] = c.rotor_inertia[b];
  const Model<double> model = extractChain(loadUrdfFile(path, options), c.root, c.tip, options.build);
  const int n = model.dof();
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), n);
  const unsigned ns = chain.getNrOfSegments();
  const LinkIndex tip = model.linkIndex(c.tip);
  ASSERT_EQ(chain.getSegment(ns - 1).getName(), c.tip);

  const Vector3<double> gravity(0, 0, -9.81);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIdSolver_RNE id(chain, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
  KDL::ChainFdSolver_RNE fd(chain, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
  KDL::ChainDynParam dyn(chain, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
  Workspace<double> ws(model);

  Difference fk_diff, rnea_diff, rnea_wrench_diff, fd_diff, fd_wrench_diff, mass_diff;
  test::Random rng(2024);
  for (int k = 0; k < 20; ++k) {
    const VectorX<double> q = uniformVector(rng, n, -2.0, 2.0), qd = uniformVector(rng, n, -2.0, 2.0),
                          qdd = uniformVector(rng, n, -3.0, 3.0), tau = uniformVector(rng, n, -10.0, 10.0);
    const Force<double> wrench(Vector3<double>(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20)),
                               Vector3<double>(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)));
    const KDL::JntArray kq = toKdl(q), kqd = toKdl(qd), kqdd = toKdl(qdd), ktau = toKdl(tau);

    // Forward kinematics: every segment tip = the URDF link of that name.
    ASSERT_TRUE(test::isOk(forwardKinematics(model, ws, q)));
    for (unsigned s = 0; s < ns; ++s) {
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(kq, f, static_cast<int>(s) + 1), 0);
      const Transform<double> kdl_pose = fromKdl(f);
      const Transform<double> ours = linkPose(model, ws, model.linkIndex(chain.getSegment(s).getName()));
      fk_diff.add(ours.rotation(), kdl_pose.rotation());
      fk_diff.add(ours.translation(), kdl_pose.translation());
    }

    // Inverse dynamics, free and with the tool wrench.
    KDL::Wrenches no_wrench(ns, KDL::Wrench::Zero()), tool_wrench(ns, KDL::Wrench::Zero());
    tool_wrench[ns - 1] = KDL::Wrench(KDL::Vector(wrench.linear().x(), wrench.linear().y(), wrench.linear().z()),
                                      KDL::Vector(wrench.angular().x(), wrench.angular().y(), wrench.angular().z()));
    const LinkWrenches<double> our_wrench = {LinkWrench<double>{tip, ReferenceFrame::Link, wrench}};
    KDL::JntArray ktau_out(n);
    VectorX<double> tau_ours(n);
    ASSERT_GE(id.CartToJnt(kq, kqd, kqdd, no_wrench, ktau_out), 0);
    ASSERT_TRUE(test::isOk(rnea(model, ws, q, qd, qdd, gravity, tau_ours)));
    rnea_diff.add(tau_ours, ktau_out.data);
    ASSERT_GE(id.CartToJnt(kq, kqd, kqdd, tool_wrench, ktau_out), 0);
    ASSERT_TRUE(test::isOk(rnea(model, ws, q, qd, qdd, gravity, our_wrench, tau_ours)));
    rnea_wrench_diff.add(tau_ours, ktau_out.data);

    // Mass matrix.
    KDL::JntSpaceInertiaMatrix kmass(n);
    ASSERT_GE(dyn.JntToMass(kq, kmass), 0);
    MatrixX<double> mass(n, n);
    ASSERT_TRUE(test::isOk(crba(model, ws, q, mass)));
    mass_diff.add(mass, kmass.data);

    // Forward dynamics, free and with the tool wrench.
    KDL::JntArray kqdd_out(n);
    VectorX<double> qdd_ours(n);
    ASSERT_GE(fd.CartToJnt(kq, kqd, ktau, no_wrench, kqdd_out), 0);
    ASSERT_TRUE(test::isOk(aba(model, ws, q, qd, tau, gravity, qdd_ours)));
    fd_diff.add(qdd_ours, kqdd_out.data);
    ASSERT_GE(fd.CartToJnt(kq, kqd, ktau, tool_wrench, kqdd_out), 0);
    ASSERT_TRUE(test::isOk(aba(model, ws, q, qd, tau, gravity, our_wrench, qdd_ours)));
    fd_wrench_diff.add(qdd_ours, kqdd_out.data);
  }

  std::printf("[ KDL      ] %s%s (%s -> %s, %u segments, %d joints)\n", c.file.c_str(),
              c.rotor_inertia.empty() ? "" : " + rotor inertia", c.root.c_str(), c.tip.c_str(), ns, n);
  const auto report = [](const char* what, const Difference& d) {
    std::printf("[ KDL      ]   %-22s max |diff| %.3g   relative %.3g   (max |value| %.3g)\n", what, d.absolute,
                d.relative, d.magnitude);
  };
  report("FK (every link)", fk_diff);
  report("RNEA", rnea_diff);
  report("RNEA + tool wrench", rnea_wrench_diff);
  report("mass matrix", mass_diff);
  report("FD vs ABA", fd_diff);
  report("FD vs ABA + wrench", fd_wrench_diff);
  ::testing::Test::RecordProperty("fk_max_abs", std::to_string(fk_diff.absolute));
  ::testing::Test::RecordProperty("rnea_max_rel", std::to_string(std::max(rnea_diff.relative, rnea_wrench_diff.relative)));
  ::testing::Test::RecordProperty("fd_max_rel", std::to_string(std::max(fd_diff.relative, fd_wrench_diff.relative)));

  EXPECT_LE(fk_diff.absolute, c.fk_tol);
  EXPECT_LE(rnea_diff.relative, c.rnea_tol);
  EXPECT_LE(rnea_wrench_diff.relative, c.rnea_tol);
  EXPECT_LE(mass_diff.relative, c.rnea_tol);
  EXPECT_LE(fd_diff.relative, c.fd_tol);
  EXPECT_LE(fd_wrench_diff.relative, c.fd_tol);
}

const std::vector<double> kLwrRotorInertia = {3.19, 3.05, 1.98, 2.05, 0.787, 0.391, 0.394};

TEST(urdf_kdl_crosscheck, KukaLwrKdlInertias) {
  crossCheck({"kuka_lwr_kdl.urdf", false, "link_0", "tool0", {}, 1e-14, 1e-13, 1e-12});
}
TEST(urdf_kdl_crosscheck, KukaLwrKdlInertiasWithRotorInertia) {
  crossCheck({"kuka_lwr_kdl.urdf", false, "link_0", "tool0", kLwrRotorInertia, 1e-14, 1e-13, 1e-12});
}
TEST(urdf_kdl_crosscheck, KukaLwr) { crossCheck({"kuka_lwr.urdf", true, "link_0", "tool0", {}, 1e-14, 1e-13, 1e-12}); }
TEST(urdf_kdl_crosscheck, KukaLwrWithRotorInertia) {
  crossCheck({"kuka_lwr.urdf", true, "link_0", "tool0", kLwrRotorInertia, 1e-14, 1e-13, 1e-12});
}
TEST(urdf_kdl_crosscheck, Ur5) { crossCheck({"ur5.urdf", true, "base_link", "tool0", {}, 1e-14, 1e-13, 1e-12}); }
TEST(urdf_kdl_crosscheck, Planar3r) { crossCheck({"planar_3r.urdf", true, "base_link", "tool0", {}, 1e-14, 1e-13, 1e-12}); }
TEST(urdf_kdl_crosscheck, KukaLwrChainToLink7) {
  // A chain that ends at the last moving link (no fixed segment at all).
  crossCheck({"kuka_lwr.urdf", true, "link_0", "link_7", {}, 1e-14, 1e-13, 1e-12});
}

}  // namespace
}  // namespace vereshchagin
