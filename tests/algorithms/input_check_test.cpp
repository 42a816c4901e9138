// The input checks of the free algorithms. Every one of forwardKinematics (all three overloads), rnea
// and aba (with and without external wrenches), crba, linkJacobian and linkJacobianDotTimesQd must
// reject, with the InputError that names the problem:
//   - a joint vector (q, q̇, q̈, τ, each separately) one entry short or one entry too long (the
//     expected and the actual size reported), or with a NaN or an infinite entry (row = that entry);
//   - a non-finite gravity vector;
//   - an external wrench on a link past the end or with a negative index (LinkOutOfRange) or with a
//     non-finite entry (NonFiniteWrench), item = the index of that wrench in the list;
//   - an output vector or matrix too small or too large (OutputSize);
//   - a Workspace sized for another model: a chain of another length, and a tree with the same
//     number of bodies and links in another topology (WorkspaceMismatch);
//   - a link index past the end or negative for the Jacobians (LinkOutOfRange).
// A rejected call must write nothing: the output and every field of the workspace are filled with a
// sentinel before the call and must still hold it afterwards. Also: the value accessors (linkPose,
// linkVelocity, linkAcceleration, frameInBody) throw std::out_of_range for a bad link index and
// std::invalid_argument for a frame or kind cast from an integer,
// describe() gives a readable sentence, and a workspace that saw rejected calls (and holds garbage)
// gives exactly the results of a fresh one on the next valid call.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

using test::failedWith;
using test::isOk;
using ::testing::HasSubstr;

constexpr double kSentinel = 12345.0;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
constexpr ReferenceFrame kFrames[] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};

// --- models and inputs ------------------------------------------------------------------------------

/// The robot most checks run on: a tree with fixed and prismatic joints and a tool frame.
const Model<double>& robot() {
  static const Model<double> model = [] {
    RandomModelOptions o;
    o.links = 9;
    o.tree = true;
    o.prismatic_fraction = 0.25;
    o.fixed_fraction = 0.2;
    o.tool_frames = 1;
    return randomModel<double>(o, 2024);
  }();
  return model;
}

/// base → l1 … ln, every joint revolute; the parent of link k (1-based) is link parent_of[k − 1]
/// (0 = base). Used for the workspace checks, where the topology is what differs.
Model<double> revoluteRobot(const std::vector<int>& parent_of) {
  const RigidBodyInertia<double> body(1.0, Eigen::Vector3d(0.1, 0.0, 0.0),
                                      Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal().toDenseMatrix());
  auto link = [](int k) { return k == 0 ? std::string("base") : "l" + std::to_string(k); };
  ModelBuilder<double> b;
  b.addLink("base");
  for (std::size_t k = 1; k <= parent_of.size(); ++k) b.addLink(link(static_cast<int>(k)), body);
  for (std::size_t k = 1; k <= parent_of.size(); ++k)
    b.addJoint("j" + std::to_string(k), JointType::Revolute, link(parent_of[k - 1]), link(static_cast<int>(k)),
               Transform<double>::fromTranslation(Eigen::Vector3d(0.3, 0.0, 0.0)), Eigen::Vector3d::UnitY());
  return b.build();
}

/// Every input an algorithm may take; the checks break one at a time.
struct Inputs {
  Eigen::VectorXd q, qd, qdd, tau;
  Eigen::Vector3d gravity;
  LinkWrenches<double> wrenches;  ///< three valid wrenches
  LinkIndex link;                 ///< for the Jacobians
  ReferenceFrame frame = ReferenceFrame::BaseAligned;
};

Inputs validInputs(const Model<double>& model) {
  test::Random rng(7);
  const test::State s = test::randomState(model, rng);
  return Inputs{s.q, s.qd, s.qdd, s.tau, test::standardGravity(), test::randomWrenches(model, rng, 3),
                model.tipLinks().back(), ReferenceFrame::BaseAligned};
}

// --- "wrote nothing" --------------------------------------------------------------------------------

/// Sets every field of the workspace to the sentinel.
void fillWithSentinel(Workspace<double>& ws) {
  const Eigen::Vector3d s = Eigen::Vector3d::Constant(kSentinel);
  for (auto* poses : {&ws.x_parent, &ws.x_base})
    for (auto& x : *poses) x = Transform<double>(Eigen::Matrix3d::Constant(kSentinel), s);
  for (auto* motions : {&ws.v, &ws.a, &ws.c, &ws.subspace_aligned, &ws.c_aligned, &ws.a_aligned})
    for (auto& m : *motions) m = Motion<double>(s, s);
  for (auto* forces : {&ws.f, &ws.f_ext, &ws.bias_articulated, &ws.u_force})
    for (auto& f : *forces) f = Force<double>(s, s);
  for (auto& i : ws.inertia_composite) i = RigidBodyInertia<double>(kSentinel, s, Eigen::Matrix3d::Constant(kSentinel));
  for (auto& i : ws.inertia_articulated) i = ArticulatedBodyInertia<double>(Matrix6<double>::Constant(kSentinel));
  ws.d.setConstant(kSentinel);
  ws.d_inverse.setConstant(kSentinel);
  ws.u.setConstant(kSentinel);
}

template <typename Derived>
bool isSentinel(const Eigen::MatrixBase<Derived>& m) {
  return (m.array() == kSentinel).all();
}

/// Names every field of the workspace that no longer holds the sentinel.
::testing::AssertionResult workspaceUntouched(const Workspace<double>& ws) {
  std::string written;
  auto check = [&written](const char* field, bool all_sentinel) {
    if (!all_sentinel) written += std::string(written.empty() ? "" : ", ") + "ws." + field;
  };
  auto all = [](const auto& items, auto&& holds_sentinel) {
    for (const auto& x : items)
      if (!holds_sentinel(x)) return false;
    return true;
  };
  auto pose = [](const Transform<double>& x) { return isSentinel(x.rotation()) && isSentinel(x.translation()); };
  auto spatial = [](const auto& v) { return isSentinel(v.toVector()); };
  check("x_parent", all(ws.x_parent, pose));
  check("x_base", all(ws.x_base, pose));
  check("v", all(ws.v, spatial));
  check("a", all(ws.a, spatial));
  check("c", all(ws.c, spatial));
  check("subspace_aligned", all(ws.subspace_aligned, spatial));
  check("c_aligned", all(ws.c_aligned, spatial));
  check("a_aligned", all(ws.a_aligned, spatial));
  check("f", all(ws.f, spatial));
  check("f_ext", all(ws.f_ext, spatial));
  check("bias_articulated", all(ws.bias_articulated, spatial));
  check("u_force", all(ws.u_force, spatial));
  check("inertia_composite", all(ws.inertia_composite, [](const RigidBodyInertia<double>& i) {
          return i.mass() == kSentinel && isSentinel(i.com()) && isSentinel(i.inertiaAboutCom());
        }));
  check("inertia_articulated",
        all(ws.inertia_articulated, [](const ArticulatedBodyInertia<double>& i) { return isSentinel(i.matrix()); }));
  check("d", isSentinel(ws.d));
  check("d_inverse", isSentinel(ws.d_inverse));
  check("u", isSentinel(ws.u));
  if (written.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the rejected call wrote " << written;
}

/// forwardKinematics has no output argument: it writes only the workspace.
struct NoOutput {};

/// What a call may write (the workspace and its output argument): fill() puts the sentinel in all of
/// it before the call, untouched() checks afterwards that it is all still there.
class Writes {
 public:
  Writes(Workspace<double>& ws, NoOutput&) : ws_(&ws) {}
  Writes(Workspace<double>& ws, Eigen::VectorXd& v) : ws_(&ws), vector_(&v) {}
  Writes(Workspace<double>& ws, Eigen::MatrixXd& m) : ws_(&ws), matrix_(&m) {}
  Writes(Workspace<double>& ws, Motion<double>& m) : ws_(&ws), motion_(&m) {}

  void fill() const {
    fillWithSentinel(*ws_);
    if (vector_) vector_->setConstant(kSentinel);
    if (matrix_) matrix_->setConstant(kSentinel);
    if (motion_) *motion_ = Motion<double>(Eigen::Vector3d::Constant(kSentinel), Eigen::Vector3d::Constant(kSentinel));
  }

  ::testing::AssertionResult untouched() const {
    if (vector_ && !isSentinel(*vector_)) return ::testing::AssertionFailure() << "the rejected call wrote its output vector";
    if (matrix_ && !isSentinel(*matrix_)) return ::testing::AssertionFailure() << "the rejected call wrote its output matrix";
    if (motion_ && !isSentinel(motion_->toVector()))
      return ::testing::AssertionFailure() << "the rejected call wrote its output motion";
    return workspaceUntouched(*ws_);
  }

 private:
  Workspace<double>* ws_;
  Eigen::VectorXd* vector_ = nullptr;
  Eigen::MatrixXd* matrix_ = nullptr;
  Motion<double>* motion_ = nullptr;
};

// --- the checks, for any algorithm --------------------------------------------------------------------

/// One algorithm under test: how to call it, and a correctly sized output for a model.
template <typename Output>
struct Algorithm {
  std::string name;
  std::function<Status(const Model<double>&, Workspace<double>&, const Inputs&, Output&)> run;
  std::function<Output(const Model<double>&)> output;
};

/// Calls the algorithm on robot() with `in` after filling everything it may write with the sentinel;
/// the status is returned and `untouched` tells whether it wrote anything.
template <typename Output>
Status runOnSentinels(const Algorithm<Output>& a, const Inputs& in, ::testing::AssertionResult& untouched) {
  Workspace<double> ws(robot());
  Output output = a.output(robot());
  const Writes writes(ws, output);
  writes.fill();
  const Status s = a.run(robot(), ws, in, output);
  untouched = writes.untouched();
  return s;
}

/// A joint-vector argument and the errors that name it.
struct JointArgument {
  const char* name;
  Eigen::VectorXd Inputs::*member;
  InputError size_error;
  InputError finite_error;
};
const JointArgument kQ{"q", &Inputs::q, InputError::ConfigurationSize, InputError::NonFiniteConfiguration};
const JointArgument kQd{"qd", &Inputs::qd, InputError::VelocitySize, InputError::NonFiniteVelocity};
const JointArgument kQdd{"qdd", &Inputs::qdd, InputError::AccelerationSize, InputError::NonFiniteAcceleration};
const JointArgument kTau{"tau", &Inputs::tau, InputError::TorqueSize, InputError::NonFiniteTorque};

/// `arg` one entry short and one entry too long, then with a NaN, an Inf and a −Inf entry.
template <typename Output>
void expectJointVectorChecked(const Algorithm<Output>& a, const JointArgument& arg) {
  const Inputs valid = validInputs(robot());
  const int n = robot().dof();
  ASSERT_GE(n, 3);
  ::testing::AssertionResult untouched = ::testing::AssertionSuccess();
  for (const int size : {n - 1, n + 1}) {
    Inputs in = valid;
    Eigen::VectorXd resized = Eigen::VectorXd::Constant(size, 0.25);
    resized.head(std::min(n, size)) = (valid.*arg.member).head(std::min(n, size));
    in.*arg.member = resized;
    const Status s = runOnSentinels(a, in, untouched);
    EXPECT_TRUE(failedWith(s, arg.size_error, -1, -1)) << a.name << " with " << arg.name << " of size " << size;
    EXPECT_EQ(s.expected, n) << a.name << " with " << arg.name << " of size " << size;
    EXPECT_EQ(s.actual, size) << a.name << " with " << arg.name << " of size " << size;
    EXPECT_TRUE(untouched) << a.name << " with " << arg.name << " of size " << size;
  }
  const std::pair<int, double> bad_entries[] = {{n / 2, kNaN}, {n - 1, kInf}, {0, -kInf}};
  for (const auto& [row, value] : bad_entries) {
    Inputs in = valid;
    (in.*arg.member)[row] = value;
    const Status s = runOnSentinels(a, in, untouched);
    EXPECT_TRUE(failedWith(s, arg.finite_error, -1, row)) << a.name << " with " << arg.name << "[" << row << "] = " << value;
    EXPECT_TRUE(untouched) << a.name << " with " << arg.name << "[" << row << "] = " << value;
  }
}

/// A NaN or infinite component of gravity, on each axis.
template <typename Output>
void expectGravityChecked(const Algorithm<Output>& a) {
  ::testing::AssertionResult untouched = ::testing::AssertionSuccess();
  for (int axis = 0; axis < 3; ++axis)
    for (const double value : {kNaN, kInf}) {
      Inputs in = validInputs(robot());
      in.gravity[axis] = value;
      EXPECT_TRUE(failedWith(runOnSentinels(a, in, untouched), InputError::NonFiniteGravity))
          << a.name << " with gravity[" << axis << "] = " << value;
      EXPECT_TRUE(untouched) << a.name << " with gravity[" << axis << "] = " << value;
    }
}

/// The middle one of three wrenches on a link past the end, on a negative link, or not finite.
template <typename Output>
void expectWrenchesChecked(const Algorithm<Output>& a) {
  const Inputs valid = validInputs(robot());
  ASSERT_EQ(valid.wrenches.size(), 3u);
  const int bad = 1;
  const int links = robot().linkCount();
  ::testing::AssertionResult untouched = ::testing::AssertionSuccess();
  for (const int link : {links, links + 7, -1, -3}) {
    Inputs in = valid;
    in.wrenches[bad].link = LinkIndex(link);
    const Status s = runOnSentinels(a, in, untouched);
    EXPECT_TRUE(failedWith(s, InputError::LinkOutOfRange, bad)) << a.name << " with a wrench on link " << link;
    EXPECT_EQ(s.expected, links) << a.name << " with a wrench on link " << link;
    EXPECT_EQ(s.actual, link) << a.name << " with a wrench on link " << link;
    EXPECT_TRUE(untouched) << a.name << " with a wrench on link " << link;
  }
  const std::pair<int, double> bad_components[] = {{0, kNaN}, {2, -kInf}, {4, kInf}, {5, kNaN}};
  for (const auto& [component, value] : bad_components) {
    Inputs in = valid;
    Vector6<double> w = in.wrenches[bad].wrench.toVector();
    w[component] = value;
    in.wrenches[bad].wrench = Force<double>::fromVector(w);
    EXPECT_TRUE(failedWith(runOnSentinels(a, in, untouched), InputError::NonFiniteWrench, bad))
        << a.name << " with wrench component " << component << " = " << value;
    EXPECT_TRUE(untouched) << a.name << " with wrench component " << component << " = " << value;
  }
}

/// Outputs of each of the wrong shapes (rows, cols): OutputSize, reporting both shapes.
template <typename Output>
void expectOutputSizeChecked(const Algorithm<Output>& a, const std::vector<std::pair<int, int>>& wrong_shapes) {
  const Model<double>& model = robot();
  const Inputs in = validInputs(model);
  const Output right = a.output(model);
  for (const auto& [rows, cols] : wrong_shapes) {
    Workspace<double> ws(model);
    Output output(rows, cols);
    const Writes writes(ws, output);
    writes.fill();
    const Status s = a.run(model, ws, in, output);
    EXPECT_TRUE(failedWith(s, InputError::OutputSize)) << a.name << " with a " << rows << "x" << cols << " output";
    EXPECT_EQ(s.expected, right.rows()) << a.name << " with a " << rows << "x" << cols << " output";
    EXPECT_EQ(s.expected_cols, right.cols()) << a.name << " with a " << rows << "x" << cols << " output";
    EXPECT_EQ(s.actual, rows) << a.name << " with a " << rows << "x" << cols << " output";
    EXPECT_EQ(s.actual_cols, cols) << a.name << " with a " << rows << "x" << cols << " output";
    EXPECT_TRUE(writes.untouched()) << a.name << " with a " << rows << "x" << cols << " output";
  }
}

/// Workspaces of two other models for a 4-body chain: a 5-body chain, and a tree with the same bodies,
/// links and joint types (only the parents differ, so only the topology check can tell).
template <typename Output>
void expectWorkspaceChecked(const Algorithm<Output>& a) {
  const Model<double> chain = revoluteRobot({0, 1, 2, 3});
  const Model<double> longer_chain = revoluteRobot({0, 1, 2, 3, 4});
  const Model<double> tree = revoluteRobot({0, 1, 1, 0});
  ASSERT_EQ(tree.dof(), chain.dof());
  ASSERT_EQ(tree.linkCount(), chain.linkCount());
  const Inputs in = validInputs(chain);
  for (const Model<double>* other : {&longer_chain, &tree}) {
    Workspace<double> foreign(*other);
    EXPECT_FALSE(foreign.fits(chain));
    Output output = a.output(chain);
    const Writes writes(foreign, output);
    writes.fill();
    EXPECT_TRUE(failedWith(a.run(chain, foreign, in, output), InputError::WorkspaceMismatch))
        << a.name << " with the workspace of a model with " << other->dof() << " bodies";
    EXPECT_TRUE(writes.untouched()) << a.name << " with the workspace of a model with " << other->dof() << " bodies";
  }
  // The chain's own workspace is accepted.
  Workspace<double> own(chain);
  Output output = a.output(chain);
  EXPECT_TRUE(isOk(a.run(chain, own, in, output))) << a.name;
}

/// A link index past the end or negative (in every frame): LinkOutOfRange for the argument (item −1).
template <typename Output>
void expectLinkChecked(const Algorithm<Output>& a) {
  const int links = robot().linkCount();
  ::testing::AssertionResult untouched = ::testing::AssertionSuccess();
  for (const ReferenceFrame frame : kFrames)
    for (const int link : {links, links + 1, -1, -100}) {
      Inputs in = validInputs(robot());
      in.link = LinkIndex(link);
      in.frame = frame;
      const Status s = runOnSentinels(a, in, untouched);
      EXPECT_TRUE(failedWith(s, InputError::LinkOutOfRange, -1)) << a.name << " for link " << link << " in " << referenceFrameName(frame);
      EXPECT_EQ(s.expected, links) << a.name << " for link " << link;
      EXPECT_EQ(s.actual, link) << a.name << " for link " << link;
      EXPECT_TRUE(untouched) << a.name << " for link " << link << " in " << referenceFrameName(frame);
    }
}

Eigen::VectorXd jointVector(const Model<double>& m) { return Eigen::VectorXd(m.dof()); }
Eigen::MatrixXd massMatrixOutput(const Model<double>& m) { return Eigen::MatrixXd(m.dof(), m.dof()); }
Eigen::MatrixXd jacobianOutput(const Model<double>& m) { return Eigen::MatrixXd(6, m.dof()); }

// --- one test per algorithm family ---------------------------------------------------------------------

TEST(InputCheck, ForwardKinematicsInAllThreeOverloads) {
  const auto no_output = [](const Model<double>&) { return NoOutput{}; };
  const Algorithm<NoOutput> positions{
      "forwardKinematics(q)",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, NoOutput&) { return forwardKinematics(m, ws, in.q); },
      no_output};
  const Algorithm<NoOutput> velocities{"forwardKinematics(q, qd)",
                                       [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, NoOutput&) {
                                         return forwardKinematics(m, ws, in.q, in.qd);
                                       },
                                       no_output};
  const Algorithm<NoOutput> accelerations{"forwardKinematics(q, qd, qdd)",
                                          [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, NoOutput&) {
                                            return forwardKinematics(m, ws, in.q, in.qd, in.qdd);
                                          },
                                          no_output};
  expectJointVectorChecked(positions, kQ);
  for (const JointArgument& arg : {kQ, kQd}) expectJointVectorChecked(velocities, arg);
  for (const JointArgument& arg : {kQ, kQd, kQdd}) expectJointVectorChecked(accelerations, arg);
  for (const auto* a : {&positions, &velocities, &accelerations}) expectWorkspaceChecked(*a);
}

TEST(InputCheck, RneaWithAndWithoutWrenches) {
  const Algorithm<Eigen::VectorXd> with_wrenches{
      "rnea with wrenches",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, Eigen::VectorXd& tau) {
        return rnea(m, ws, in.q, in.qd, in.qdd, in.gravity, in.wrenches, tau);
      },
      jointVector};
  const Algorithm<Eigen::VectorXd> without_wrenches{
      "rnea",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, Eigen::VectorXd& tau) {
        return rnea(m, ws, in.q, in.qd, in.qdd, in.gravity, tau);
      },
      jointVector};
  const int n = robot().dof();
  for (const auto* a : {&with_wrenches, &without_wrenches}) {
    for (const JointArgument& arg : {kQ, kQd, kQdd}) expectJointVectorChecked(*a, arg);
    expectGravityChecked(*a);
    expectOutputSizeChecked(*a, {{n - 1, 1}, {n + 1, 1}, {0, 1}});
    expectWorkspaceChecked(*a);
  }
  expectWrenchesChecked(with_wrenches);
}

TEST(InputCheck, Crba) {
  const Algorithm<Eigen::MatrixXd> crba_call{
      "crba",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, Eigen::MatrixXd& mass) {
        return crba(m, ws, in.q, mass);
      },
      massMatrixOutput};
  const int n = robot().dof();
  expectJointVectorChecked(crba_call, kQ);
  expectOutputSizeChecked(crba_call, {{n - 1, n - 1}, {n + 1, n + 1}, {n, n - 1}, {n, n + 1}, {n + 1, n}, {1, n * n}});
  expectWorkspaceChecked(crba_call);
}

TEST(InputCheck, AbaWithAndWithoutWrenches) {
  const Algorithm<Eigen::VectorXd> with_wrenches{
      "aba with wrenches",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, Eigen::VectorXd& qdd) {
        return aba(m, ws, in.q, in.qd, in.tau, in.gravity, in.wrenches, qdd);
      },
      jointVector};
  const Algorithm<Eigen::VectorXd> without_wrenches{
      "aba",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, Eigen::VectorXd& qdd) {
        return aba(m, ws, in.q, in.qd, in.tau, in.gravity, qdd);
      },
      jointVector};
  const int n = robot().dof();
  for (const auto* a : {&with_wrenches, &without_wrenches}) {
    for (const JointArgument& arg : {kQ, kQd, kTau}) expectJointVectorChecked(*a, arg);
    expectGravityChecked(*a);
    expectOutputSizeChecked(*a, {{n - 1, 1}, {n + 1, 1}, {0, 1}});
    expectWorkspaceChecked(*a);
  }
  expectWrenchesChecked(with_wrenches);
}

TEST(InputCheck, JacobianAndJacobianDotTimesQd) {
  const Algorithm<Eigen::MatrixXd> jacobian{
      "linkJacobian",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, Eigen::MatrixXd& j) {
        return linkJacobian(m, ws, in.link, in.frame, j);
      },
      jacobianOutput};
  const Algorithm<Motion<double>> jdot_qd{
      "linkJacobianDotTimesQd",
      [](const Model<double>& m, Workspace<double>& ws, const Inputs& in, Motion<double>& out) {
        return linkJacobianDotTimesQd(m, ws, in.link, in.frame, out);
      },
      [](const Model<double>&) { return Motion<double>(); }};
  const int n = robot().dof();
  ASSERT_NE(n, 6);  // so that the transposed shape below is a wrong shape
  expectLinkChecked(jacobian);
  expectLinkChecked(jdot_qd);
  // Too few or too many rows or columns, and the transpose (same number of entries, wrong shape).
  expectOutputSizeChecked(jacobian, {{5, n}, {7, n}, {6, n - 1}, {6, n + 1}, {n, 6}});
  expectWorkspaceChecked(jacobian);
  expectWorkspaceChecked(jdot_qd);
}

// --- the value accessors, describe(), and recovery -------------------------------------------------------

TEST(InputCheck, ValueAccessorsThrowForALinkIndexOutOfRange) {
  const Model<double>& m = robot();
  const Inputs in = validInputs(m);
  Workspace<double> ws(m);
  ASSERT_TRUE(isOk(forwardKinematics(m, ws, in.q, in.qd, in.qdd)));
  const int links = m.linkCount();
  for (const LinkIndex bad : {LinkIndex(links), LinkIndex(links + 10), LinkIndex(-1), LinkIndex()}) {
    EXPECT_THROW(linkPose(m, ws, bad), std::out_of_range) << bad.value();
    for (const ReferenceFrame frame : kFrames) {
      EXPECT_THROW(frameInBody(m, ws, bad, frame), std::out_of_range) << bad.value();
      EXPECT_THROW(linkVelocity(m, ws, bad, frame), std::out_of_range) << bad.value();
      EXPECT_THROW(linkAcceleration(m, ws, bad, frame, AccelerationKind::Spatial), std::out_of_range) << bad.value();
      EXPECT_THROW(linkAcceleration(m, ws, bad, frame, AccelerationKind::Classical), std::out_of_range) << bad.value();
    }
  }
  // The message names the function and the index.
  EXPECT_THAT([&] { (void)linkPose(m, ws, LinkIndex(links)); },
              ::testing::ThrowsMessage<std::out_of_range>(
                  ::testing::AllOf(HasSubstr("linkPose"), HasSubstr("link index " + std::to_string(links)))));
  // The first and the last link are fine.
  for (const LinkIndex good : {m.rootLink(), LinkIndex(links - 1)}) {
    EXPECT_NO_THROW(linkPose(m, ws, good));
    EXPECT_NO_THROW(frameInBody(m, ws, good, ReferenceFrame::Base));
    EXPECT_NO_THROW(linkVelocity(m, ws, good, ReferenceFrame::Link));
    EXPECT_NO_THROW(linkAcceleration(m, ws, good, ReferenceFrame::BaseAligned, AccelerationKind::Classical));
  }
}

TEST(InputCheck, ValueAccessorsThrowForAnUnknownFrameOrKind) {
  const Model<double>& m = robot();
  const Inputs in = validInputs(m);
  Workspace<double> ws(m);
  ASSERT_TRUE(isOk(forwardKinematics(m, ws, in.q, in.qd, in.qdd)));
  const LinkIndex tip(m.linkCount() - 1);
  // Without the check each read as some named frame or kind: Link's placement, Classical's term.
  for (const int bad : {3, -1, 200}) {
    const auto frame = static_cast<ReferenceFrame>(bad);
    EXPECT_THAT([&] { (void)frameInBody(m, ws, tip, frame); },
                ::testing::ThrowsMessage<std::invalid_argument>(
                    ::testing::AllOf(HasSubstr("frameInBody"), HasSubstr("unknown reference frame " + std::to_string(bad)))));
    EXPECT_THROW(linkVelocity(m, ws, tip, frame), std::invalid_argument) << bad;
    EXPECT_THROW(linkAcceleration(m, ws, tip, frame, AccelerationKind::Spatial), std::invalid_argument) << bad;
    const auto kind = static_cast<AccelerationKind>(bad);
    EXPECT_THAT([&] { (void)linkAcceleration(m, ws, tip, ReferenceFrame::Link, kind); },
                ::testing::ThrowsMessage<std::invalid_argument>(::testing::AllOf(
                    HasSubstr("linkAcceleration"), HasSubstr("unknown acceleration kind " + std::to_string(bad)))));
  }
}

TEST(InputCheck, DescribeGivesAReadableSentence) {
  const Model<double>& m = robot();
  const int n = m.dof();
  const Inputs in = validInputs(m);
  Workspace<double> ws(m);
  Eigen::VectorXd tau(n), long_tau(n + 1);
  const std::string size_of_q = describe(rnea(m, ws, in.q.head(n - 1), in.qd, in.qdd, in.gravity, tau));
  EXPECT_THAT(size_of_q, HasSubstr("configuration (q) size"));
  EXPECT_THAT(size_of_q, HasSubstr("expected " + std::to_string(n) + ", got " + std::to_string(n - 1)));
  const std::string size_of_output = describe(rnea(m, ws, in.q, in.qd, in.qdd, in.gravity, long_tau));
  EXPECT_THAT(size_of_output, HasSubstr("output size"));
  EXPECT_THAT(size_of_output, HasSubstr("expected " + std::to_string(n) + " x 1, got " + std::to_string(n + 1) + " x 1"));
  Eigen::MatrixXd transposed(n, 6);  // a Jacobian the wrong way round: the same count, another shape
  ASSERT_TRUE(isOk(forwardKinematics(m, ws, in.q)));
  EXPECT_THAT(describe(linkJacobian(m, ws, LinkIndex(m.linkCount() - 1), ReferenceFrame::Base, transposed)),
              HasSubstr("expected 6 x " + std::to_string(n) + ", got " + std::to_string(n) + " x 6"));
  Inputs bad = in;
  bad.qd[2] = kNaN;
  EXPECT_THAT(describe(rnea(m, ws, bad.q, bad.qd, bad.qdd, bad.gravity, tau)),
              ::testing::AllOf(HasSubstr("non-finite velocity (qd)"), HasSubstr("entry 2")));
  bad = in;
  bad.wrenches[1].link = LinkIndex(99);
  EXPECT_THAT(describe(rnea(m, ws, bad.q, bad.qd, bad.qdd, bad.gravity, bad.wrenches, tau)),
              ::testing::AllOf(HasSubstr("link index out of range"), HasSubstr("entry 1"), HasSubstr("index 99"),
                    HasSubstr(std::to_string(m.linkCount()) + " links")));
  EXPECT_EQ(describe(rnea(m, ws, in.q, in.qd, in.qdd, in.gravity, tau)), "ok");
}

TEST(InputCheck, ARejectedCallLeavesTheWorkspaceUsable) {
  // One workspace full of garbage sees a rejected call of each algorithm, then a valid one: the
  // results are exactly those of a fresh workspace.
  const Model<double>& m = robot();
  const int n = m.dof();
  const Inputs in = validInputs(m);
  Inputs bad = in;
  bad.q[n - 1] = kNaN;
  bad.tau[0] = kInf;
  bad.wrenches[2].link = LinkIndex(m.linkCount());
  Workspace<double> ws(m), fresh(m);
  fillWithSentinel(ws);

  EXPECT_FALSE(forwardKinematics(m, ws, bad.q, bad.qd, bad.qdd).ok());
  ASSERT_TRUE(isOk(forwardKinematics(m, ws, in.q, in.qd, in.qdd)));
  ASSERT_TRUE(isOk(forwardKinematics(m, fresh, in.q, in.qd, in.qdd)));
  for (LinkIndex l(0); l < m.linkCount(); ++l) {
    const Transform<double> pose = linkPose(m, ws, l), expected = linkPose(m, fresh, l);
    EXPECT_MATRIX_NEAR(pose.rotation(), expected.rotation(), 0.0) << m.linkName(l);
    EXPECT_MATRIX_NEAR(pose.translation(), expected.translation(), 0.0) << m.linkName(l);
    for (const ReferenceFrame frame : kFrames) {
      EXPECT_MATRIX_NEAR(linkVelocity(m, ws, l, frame).toVector(), linkVelocity(m, fresh, l, frame).toVector(), 0.0);
      EXPECT_MATRIX_NEAR(linkAcceleration(m, ws, l, frame, AccelerationKind::Classical).toVector(),
                         linkAcceleration(m, fresh, l, frame, AccelerationKind::Classical).toVector(), 0.0);
    }
  }

  Eigen::VectorXd tau(n), tau_fresh(n);
  EXPECT_FALSE(rnea(m, ws, in.q, in.qd, in.qdd, in.gravity, bad.wrenches, tau).ok());
  ASSERT_TRUE(isOk(rnea(m, ws, in.q, in.qd, in.qdd, in.gravity, in.wrenches, tau)));
  ASSERT_TRUE(isOk(rnea(m, fresh, in.q, in.qd, in.qdd, in.gravity, in.wrenches, tau_fresh)));
  EXPECT_MATRIX_NEAR(tau, tau_fresh, 0.0);

  Eigen::MatrixXd wrong(n + 1, n), mass(n, n), mass_fresh(n, n);
  EXPECT_FALSE(crba(m, ws, in.q, wrong).ok());
  ASSERT_TRUE(isOk(crba(m, ws, in.q, mass)));
  ASSERT_TRUE(isOk(crba(m, fresh, in.q, mass_fresh)));
  EXPECT_MATRIX_NEAR(mass, mass_fresh, 0.0);

  Eigen::VectorXd qdd(n), qdd_fresh(n);
  EXPECT_FALSE(aba(m, ws, in.q, in.qd, bad.tau, in.gravity, in.wrenches, qdd).ok());
  ASSERT_TRUE(isOk(aba(m, ws, in.q, in.qd, in.tau, in.gravity, in.wrenches, qdd)));
  ASSERT_TRUE(isOk(aba(m, fresh, in.q, in.qd, in.tau, in.gravity, in.wrenches, qdd_fresh)));
  EXPECT_MATRIX_NEAR(qdd, qdd_fresh, 0.0);
  for (BodyIndex b(0); b < n; ++b) EXPECT_MATRIX_NEAR(ws.a[b].toVector(), fresh.a[b].toVector(), 0.0);

  Eigen::MatrixXd jac(6, n), jac_fresh(6, n);
  Motion<double> jdqd, jdqd_fresh;
  EXPECT_FALSE(linkJacobian(m, ws, LinkIndex(-1), in.frame, jac).ok());
  EXPECT_FALSE(linkJacobianDotTimesQd(m, ws, LinkIndex(m.linkCount()), in.frame, jdqd).ok());
  for (const ReferenceFrame frame : kFrames) {
    ASSERT_TRUE(isOk(linkJacobian(m, ws, in.link, frame, jac)));
    ASSERT_TRUE(isOk(linkJacobian(m, fresh, in.link, frame, jac_fresh)));
    EXPECT_MATRIX_NEAR(jac, jac_fresh, 0.0);
    EXPECT_GT(jac.cwiseAbs().maxCoeff(), 0.0);
    ASSERT_TRUE(isOk(linkJacobianDotTimesQd(m, ws, in.link, frame, jdqd)));
    ASSERT_TRUE(isOk(linkJacobianDotTimesQd(m, fresh, in.link, frame, jdqd_fresh)));
    EXPECT_MATRIX_NEAR(jdqd.toVector(), jdqd_fresh.toVector(), 0.0);
  }
}

}  // namespace
}  // namespace vereshchagin
