// What a careless or hostile caller can hand the library, beyond wrong sizes (algorithms/
// input_check_test.cpp, solver/no_allocation_test.cpp):
//  - a model built with non-physical inertias whose mass matrix is indefinite: aba and the solver
//    report IndefiniteMassMatrix (naming the body) instead of dividing by D ≤ 0, and write nothing;
//  - a 100,000-link chain: built, extracted, solved with six rows at the tip and reported, with
//    finite results (every path is iterative and linear; the recursive builder used to overflow the
//    stack at about 65,000 links, and the report and extractSubtree were quadratic);
//  - extreme but valid numbers: finite results;
//  - numbers so extreme that the results overflow: every algorithm says so (NonFiniteResult) rather
//    than returning inf or NaN, or reading the overflow as a non-physical inertia or a singular task.

#include <chrono>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

using test::PolicyKind;
using test::Problem;

class HostileInputTest : public ::testing::TestWithParam<PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, HostileInputTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

/// base -> l1 -> l2 about z; l2 has a negative moment about z, so that with it the articulated inertia
/// of the second joint is negative (only allowed with require_physical_inertia = false).
Model<double> indefiniteTwoLink() {
  ModelBuilder<double> b;
  b.addLink("base");
  b.addLink("l1", RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
  b.addLink("l2", RigidBodyInertia<double>(1.0, Vector3<double>::Zero(),
                                           Vector3<double>(0.01, 0.01, -0.5).asDiagonal().toDenseMatrix()));
  b.addJoint("j1", JointType::Revolute, "base", "l1", Transform<double>());
  b.addJoint("j2", JointType::Revolute, "l1", "l2", Transform<double>::fromTranslation(Vector3<double>(0.3, 0, 0)));
  BuildOptions lenient;
  lenient.require_physical_inertia = false;
  return b.build(lenient);
}

TEST_P(HostileInputTest, AnIndefiniteMassMatrixIsReportedNotDividedBy) {
  const Model<double> model = indefiniteTwoLink();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  Workspace<double> ws(model);
  Eigen::VectorXd qdd = Eigen::VectorXd::Constant(2, 12345.0);
  EXPECT_TRUE(test::failedWith(aba(model, ws, zero, zero, zero, test::standardGravity(), qdd),
                               InputError::IndefiniteMassMatrix, 1));
  EXPECT_EQ(qdd, Eigen::VectorXd::Constant(2, 12345.0));
  test::Random rng(5);
  for (int rows : {0, 1}) {
    const auto solver = test::makeSolver(GetParam(), model, rows);
    AccelerationConstraints<double> task;
    if (rows > 0)
      task = {test::randomConstraintSet(rng, model.linkIndex("l2"), 1, ReferenceFrame::Link, AccelerationKind::Spatial, true)};
    const Status s = solver->compute(zero, zero, zero, test::standardGravity(), {}, task);
    EXPECT_TRUE(test::failedWith(s, InputError::IndefiniteMassMatrix, 1)) << rows << " rows";
    EXPECT_NE(describe(s).find("body 1"), std::string::npos) << describe(s);
  }
}

/// A chain of `links` links, each a revolute joint about an axis that turns from link to link.
Model<double> longChain(int links) {
  ModelBuilder<double> b;
  b.addLink("link_0");
  const Matrix3<double> inertia = Vector3<double>(0.02, 0.03, 0.04).asDiagonal();
  for (int k = 1; k <= links; ++k) {
    const std::string name = "link_" + std::to_string(k);
    b.addLink(name, RigidBodyInertia<double>(0.5, Vector3<double>(0.05, 0, 0), inertia));
    const Vector3<double> axis = k % 3 == 0 ? Vector3<double>::UnitX() : (k % 3 == 1 ? Vector3<double>::UnitY() : Vector3<double>::UnitZ());
    b.addJoint("joint_" + std::to_string(k), JointType::Revolute, "link_" + std::to_string(k - 1), name,
               Transform<double>::fromTranslation(Vector3<double>(0.1, 0, 0)), axis);
  }
  return b.build();
}

TEST(HostileInput, AHundredThousandLinkChainIsBuiltExtractedSolvedAndReported) {
  constexpr int kLinks = 100000;
  const auto start = std::chrono::steady_clock::now();
  const Model<double> model = longChain(kLinks);
  ASSERT_EQ(model.dof(), kLinks);
  const Model<double> subtree = extractSubtree(model, "link_50000");
  EXPECT_EQ(subtree.dof(), kLinks - 50000);
  const Model<double> chain = extractChain(model, "link_0", "link_99999");
  EXPECT_EQ(chain.dof(), kLinks - 1);

  Problem p;
  p.q = Eigen::VectorXd::Constant(kLinks, 1e-3);
  p.qd = Eigen::VectorXd::Zero(kLinks);
  p.tau = Eigen::VectorXd::Zero(kLinks);
  AccelerationConstraint<double> tip;
  tip.link = model.linkIndex("link_" + std::to_string(kLinks));
  tip.frame = ReferenceFrame::BaseAligned;
  tip.directions = Matrix6X<double>::Identity(6, 6);
  tip.acceleration_energy = VectorX<double>::Zero(6);
  p.constraints = {tip};
  const auto solver = test::makeSolver(PolicyKind::LdltRankOne, model, 6);
  ASSERT_TRUE(test::isOk(solver->compute(p)));
  EXPECT_TRUE(solver->jointAccelerations().allFinite());
  EXPECT_TRUE(solver->constraintForces().allFinite());
  EXPECT_TRUE(solver->tauConstraint().allFinite());
  const SingularityReport<double> report = solver->report(p.constraints);
  EXPECT_EQ(report.rank_by_joint.size(), static_cast<std::size_t>(kLinks));
  EXPECT_EQ(report.rank_by_joint.front(), report.rank);
  EXPECT_EQ(report.rank_by_joint.back(), 1);  // the last joint moves the tip along one direction
  Workspace<double> ws(model);
  Eigen::VectorXd qdd(kLinks);
  EXPECT_TRUE(test::isOk(aba(model, ws, p.q, p.qd, p.tau, p.gravity, qdd)));
  EXPECT_TRUE(qdd.allFinite());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("100,000-link chain: built, extracted twice, solved, reported and ABA in %.2f s\n", seconds);
}

TEST_P(HostileInputTest, ExtremeButValidNumbersGiveFiniteResults) {
  for (double scale : {1e-6, 1e6}) {
    RandomModelOptions o;
    o.links = 8;
    o.min_mass = 1e-6 * scale;
    o.max_mass = 2e-6 * scale;
    const Model<double> model = randomModel<double>(o, 17);
    test::Random rng(3);
    Problem p = test::randomState(model, rng, 2);
    p.qd *= 1e3;  // 1000 rad/s
    p.constraints = {test::randomConstraintSet(rng, LinkIndex(model.linkCount() - 1), 3, ReferenceFrame::Base,
                                               AccelerationKind::Classical, true)};
    const test::SolverOutput out = test::solveWith(GetParam(), model, p);
    EXPECT_TRUE(out.qdd.allFinite() && out.nu.allFinite() && out.tau_constraint.allFinite() && out.unmet.allFinite())
        << "mass scale " << scale;
  }
}

/// base -> l1 -> l2, revolute about z; the second joint `offset` metres out along x. A base of mass
/// can take a free-flyer (on a massless one, with one joint, it would repeat that joint's motion).
Model<double> twoLinkArm(double offset, double base_mass = 0.0) {
  ModelBuilder<double> b;
  if (base_mass > 0.0)
    b.addLink("base", RigidBodyInertia<double>(base_mass, Vector3<double>::Zero(), Matrix3<double>::Identity() * 0.1));
  else
    b.addLink("base");
  for (const char* name : {"l1", "l2"})
    b.addLink(name, RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
  b.addJoint("j1", JointType::Revolute, "base", "l1", Transform<double>());
  b.addJoint("j2", JointType::Revolute, "l1", "l2", Transform<double>::fromTranslation(Vector3<double>(offset, 0, 0)));
  return b.build();
}

TEST(HostileInput, OverflowingResultsAreReportedByEveryAlgorithm) {
  const Model<double> arm = twoLinkArm(0.3);
  Workspace<double> ws(arm);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2), q = Eigen::VectorXd::Constant(2, 0.4);
  Eigen::VectorXd out(2);
  // rnea: q̈ or q̇ at the edge of the doubles (M q̈ and v × I v overflow).
  EXPECT_TRUE(test::failedWith(rnea(arm, ws, q, zero, Eigen::VectorXd::Constant(2, 1e308), test::standardGravity(), out),
                               InputError::NonFiniteResult));
  EXPECT_TRUE(test::failedWith(rnea(arm, ws, q, Eigen::VectorXd::Constant(2, 1e200), zero, test::standardGravity(), out),
                               InputError::NonFiniteResult));
  // An arm 1e300 m long: its mass matrix overflows. aba used to call that a non-physical inertia.
  const Model<double> far = twoLinkArm(1e300);
  Workspace<double> ws_far(far);
  Eigen::MatrixXd mass(2, 2);
  EXPECT_TRUE(test::failedWith(crba(far, ws_far, q, mass), InputError::NonFiniteResult));
  EXPECT_TRUE(test::failedWith(aba(far, ws_far, q, zero, zero, test::standardGravity(), out), InputError::NonFiniteResult));
  // The same calls at sane numbers still succeed.
  EXPECT_TRUE(test::isOk(rnea(arm, ws, q, zero, zero, test::standardGravity(), out)));
  EXPECT_TRUE(test::isOk(crba(arm, ws, q, mass)));
  // integrate and difference, on one-DoF joints and on a free-flyer.
  EXPECT_TRUE(test::failedWith(integrate(arm, q, Eigen::VectorXd::Constant(2, 1e308), 1e308, out), InputError::NonFiniteResult));
  const Model<double> flyer = withRootJoint(twoLinkArm(0.3, 5.0), RootJoint::FreeFlyer);
  const Eigen::VectorXd q0 = neutralConfiguration(flyer);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(flyer.nv()), q_out(flyer.nq());
  v[0] = 1e300;
  EXPECT_TRUE(test::failedWith(integrate(flyer, q0, v, 1e10, q_out), InputError::NonFiniteResult));
  Eigen::VectorXd qa = q0, qb = q0;
  qa[0] = -1e308;
  qb[0] = 1e308;
  EXPECT_TRUE(test::failedWith(difference(flyer, qa, qb, v), InputError::NonFiniteResult));
  EXPECT_TRUE(test::isOk(difference(flyer, q0, q0, v)));
}

TEST_P(HostileInputTest, AnOverflowingCouplingMatrixIsReportedNotTakenForASingularity) {
  // A direction of size 1e300 is finite, but L = Σ w wᵀ / D overflows: before, its row was classified
  // as lost and the call returned "singular" with ν = 0 for a task that is feasible.
  const Model<double> arm = twoLinkArm(0.3);
  const auto solver = test::makeSolver(GetParam(), arm, 1);
  AccelerationConstraint<double> set;
  set.link = arm.linkIndex("l2");
  set.frame = ReferenceFrame::Base;
  set.directions = Vector6<double>(1e300, 0, 0, 0, 0, 0);
  set.acceleration_energy = Eigen::VectorXd::Constant(1, 1.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2), q = Eigen::VectorXd::Constant(2, 0.4);
  EXPECT_TRUE(test::failedWith(solver->compute(q, zero, zero, test::standardGravity(), {}, {set}), InputError::NonFiniteResult));
  // At 1e155 w² and ‖A‖² both overflow, and the noise test (w² ≤ ε² ‖S‖² ‖A‖²) took w for noise.
  set.directions = Vector6<double>(1e155, 0, 0, 0, 0, 0);
  EXPECT_TRUE(test::failedWith(solver->compute(q, zero, zero, test::standardGravity(), {}, {set}), InputError::NonFiniteResult));
  set.directions = Vector6<double>(1, 0, 0, 0, 0, 0);
  EXPECT_TRUE(test::isOk(solver->compute(q, zero, zero, test::standardGravity(), {}, {set})));
}

/// One row on twoLinkArm's l2: its acceleration along the root's x axis is 0.
AccelerationConstraint<double> xRowAtTheTip(const Model<double>& arm) {
  AccelerationConstraint<double> set;
  set.link = arm.linkIndex("l2");
  set.directions = Vector6<double>(1, 0, 0, 0, 0, 0);
  set.acceleration_energy = Eigen::VectorXd::Zero(1);
  return set;
}

TEST(HostileInput, AccessorsRefuseWhatNoSolutionBacks) {
  const Model<double> arm = twoLinkArm(0.3);
  HybridDynamics<double, Svd<double>> solver(arm, 1);
  const AccelerationConstraint<double> set = xRowAtTheTip(arm);
  const AccelerationConstraints<double> task{set};
  // Before any compute: no factor to reconstruct, no set to read (constraintWrench read past the end).
  EXPECT_FALSE(solver.solved());
  EXPECT_THROW(solver.couplingMatrix(), std::logic_error);
  EXPECT_THROW(singularityReport(solver, task), std::logic_error);
  EXPECT_THROW(solver.constraintWrench(0), std::logic_error);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2), q = Eigen::VectorXd::Constant(2, 0.4);
  ASSERT_TRUE(test::isOk(solver.compute(q, zero, zero, test::standardGravity(), {}, task)));
  EXPECT_TRUE(solver.solved());
  EXPECT_EQ(solver.couplingMatrix().rows(), 1);
  EXPECT_EQ(singularityReport(solver, task).rank, 1);
  EXPECT_TRUE(solver.constraintWrench(0).toVector().allFinite());
  EXPECT_THROW(solver.constraintWrench(1), std::out_of_range);
  EXPECT_THROW(solver.constraintWrench(-1), std::out_of_range);
  // The report reads the solver's state with the rows it is given: other rows overflowed the heap.
  AccelerationConstraint<double> other = set;
  other.directions = Vector6<double>(0, 1, 0, 0, 0, 0);
  EXPECT_THROW(singularityReport(solver, {other}), std::invalid_argument);
  EXPECT_THROW(singularityReport(solver, {set, set}), std::invalid_argument);
  other = set;
  other.frame = ReferenceFrame::Link;
  EXPECT_THROW(singularityReport(solver, {other}), std::invalid_argument);
  EXPECT_TRUE(solver.isLastTask(task));
  // After a failed compute the report would describe the previous task, and the wrench be the previous one.
  EXPECT_FALSE(test::isOk(solver.compute(Eigen::VectorXd::Constant(2, NAN), zero, zero, test::standardGravity(), {}, task)));
  EXPECT_FALSE(solver.solved());
  EXPECT_THROW(solver.couplingMatrix(), std::logic_error);
  EXPECT_THROW(singularityReport(solver, task), std::logic_error);
  EXPECT_THROW(solver.constraintWrench(0), std::logic_error);
}

TEST(HostileInput, FramesAndKindsOutsideTheEnumsAreRefused) {
  // An integer cast to the enum: the frame fell back to Link, and a kind of 7 was solved as spatial
  // but measured as classical.
  const Model<double> arm = twoLinkArm(0.3);
  Workspace<double> ws(arm);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2), q = Eigen::VectorXd::Constant(2, 0.4);
  Eigen::VectorXd out = Eigen::VectorXd::Constant(2, 7.0);
  LinkWrench<double> wrench;
  wrench.link = arm.linkIndex("l2");
  wrench.frame = static_cast<ReferenceFrame>(7);
  EXPECT_TRUE(test::failedWith(aba(arm, ws, q, zero, zero, test::standardGravity(), {wrench}, out), InputError::UnknownFrame, 0));
  EXPECT_TRUE(test::failedWith(rnea(arm, ws, q, zero, zero, test::standardGravity(), {wrench}, out), InputError::UnknownFrame, 0));
  EXPECT_EQ(out, Eigen::VectorXd::Constant(2, 7.0));
  ASSERT_TRUE(test::isOk(forwardKinematics(arm, ws, q, zero)));
  Eigen::MatrixXd jacobian(6, 2);
  Motion<double> jdot_qd;
  EXPECT_TRUE(test::failedWith(linkJacobian(arm, ws, arm.linkIndex("l2"), static_cast<ReferenceFrame>(3), jacobian),
                               InputError::UnknownFrame));
  EXPECT_TRUE(test::failedWith(linkJacobianDotTimesQd(arm, ws, arm.linkIndex("l2"), static_cast<ReferenceFrame>(3), jdot_qd),
                               InputError::UnknownFrame));
  HybridDynamics<double, LdltRankOne<double>> solver(arm, 1);
  const AccelerationConstraint<double> set = xRowAtTheTip(arm);
  AccelerationConstraint<double> bad_kind = set, bad_frame = set;
  bad_kind.kind = static_cast<AccelerationKind>(7);
  bad_frame.frame = static_cast<ReferenceFrame>(-1);
  for (const auto& bad : {bad_kind, bad_frame}) {
    const Status s = solver.compute(q, zero, zero, test::standardGravity(), {}, {bad});
    EXPECT_TRUE(test::failedWith(s, InputError::UnknownFrame, 0)) << describe(s);
    EXPECT_EQ(describe(s), "unknown reference frame or acceleration kind (not one of the enum's values): entry 0");
  }
  EXPECT_TRUE(test::isOk(solver.compute(q, zero, zero, test::standardGravity(), {}, {set})));
}

TEST(HostileInput, KinematicsThatOverflowAreReported) {
  // Two slides and a joint about (1, −1, 0)/√2: at q = 1.7e308 the poses are finite, but the
  // revolute column p × ω of the Jacobian overflows; one more slide and the pose itself does.
  ModelBuilder<double> b;
  b.addLink("base");
  const char* names[] = {"l1", "l2", "l3"};
  for (const char* name : names)
    b.addLink(name, RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
  b.addJoint("x", JointType::Prismatic, "base", "l1", Transform<double>(), Vector3<double>::UnitX());
  b.addJoint("y", JointType::Prismatic, "l1", "l2", Transform<double>(), Vector3<double>::UnitY());
  b.addJoint("r", JointType::Revolute, "l2", "l3", Transform<double>(), Vector3<double>(1, -1, 0));
  const Model<double> m = b.build();
  Workspace<double> ws(m);
  const Eigen::VectorXd far = Eigen::Vector3d(1.7e308, 1.7e308, 0.0), zero = Eigen::VectorXd::Zero(3);
  ASSERT_TRUE(test::isOk(forwardKinematics(m, ws, far)));
  Eigen::MatrixXd jacobian(6, 3);
  EXPECT_TRUE(test::failedWith(linkJacobian(m, ws, m.linkIndex("l3"), ReferenceFrame::Base, jacobian), InputError::NonFiniteResult));
  ASSERT_TRUE(test::isOk(forwardKinematics(m, ws, Eigen::Vector3d(1.0, 1.0, 0.0))));
  EXPECT_TRUE(test::isOk(linkJacobian(m, ws, m.linkIndex("l3"), ReferenceFrame::Base, jacobian)));
  // Poses: two slides along x at 1e308 each (it was ok, with a pose of inf).
  ModelBuilder<double> twice;
  twice.addLink("base");
  for (const char* name : {"l1", "l2"})
    twice.addLink(name, RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
  twice.addJoint("x1", JointType::Prismatic, "base", "l1", Transform<double>(), Vector3<double>::UnitX());
  twice.addJoint("x2", JointType::Prismatic, "l1", "l2", Transform<double>(), Vector3<double>::UnitX());
  const Model<double> slides = twice.build();
  Workspace<double> ws_slides(slides);
  EXPECT_TRUE(test::failedWith(forwardKinematics(slides, ws_slides, Eigen::Vector2d(1e308, 1e308)), InputError::NonFiniteResult));
  EXPECT_TRUE(test::isOk(forwardKinematics(slides, ws_slides, Eigen::Vector2d(1e308, -1e308))));
  // Velocities and c: q̇ of 1e200 on all three joints make c = v × v_J overflow.
  EXPECT_TRUE(test::failedWith(forwardKinematics(m, ws, zero, Eigen::VectorXd::Constant(3, 1e200)), InputError::NonFiniteResult));
  // Accelerations: the two slides' q̈ of 1e308 add up.
  EXPECT_TRUE(test::failedWith(forwardKinematics(slides, ws_slides, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                                 Eigen::Vector2d(1e308, 1e308)),
                               InputError::NonFiniteResult));
  EXPECT_TRUE(test::isOk(forwardKinematics(m, ws, zero, zero, zero)));
}

TEST(HostileInput, ModelsThatCannotBeRightAreRefusedWhenBuilt) {
  using test::modelErrorOf;
  auto arm = [] {
    ModelBuilder<double> b;
    b.addLink("base");
    b.addLink("l1", RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
    b.addLink("l2", RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
    b.addJoint("j1", JointType::Revolute, "base", "l1", Transform<double>());
    return b;
  };
  // A joint type cast from an integer: crba read S = 0, aba a revolute z joint.
  ModelBuilder<double> cast = arm();
  cast.addJoint("odd", static_cast<JointType>(99), "l1", "l2", Transform<double>());
  EXPECT_NE(modelErrorOf([&] { cast.build(); }).find("joint 'odd': unknown joint type 99"), std::string::npos)
      << modelErrorOf([&] { cast.build(); });
  // A rotor inertia on a fixed joint: no body carries it (it was kept in the description only).
  ModelBuilder<double> fixed = arm();
  fixed.addJoint("weld", JointType::Fixed, "l1", "l2", Transform<double>());
  fixed.setRotorInertia("weld", 5.0);
  EXPECT_NE(modelErrorOf([&] { fixed.build(); }).find("joint 'weld': a fixed joint has no rotor inertia"), std::string::npos)
      << modelErrorOf([&] { fixed.build(); });
  // A second moving base on a model that has one: its mass matrix is singular at every q.
  ModelBuilder<double> good = arm();
  good.addJoint("j2", JointType::Revolute, "l1", "l2", Transform<double>::fromTranslation(Vector3<double>(0.3, 0, 0)));
  const Model<double> planar = withRootJoint(good.build(), RootJoint::Planar);
  for (RootJoint again : {RootJoint::Planar, RootJoint::FreeFlyer}) {
    Model<double> renamed = planar;  // the names of the first base would clash first: rename them
    std::vector<LinkDescription<double>> links = renamed.linkDescriptions();
    std::vector<JointDescription<double>> joints = renamed.jointDescriptions();
    ModelBuilder<double> rebuilt;
    for (auto l : links) rebuilt.addLink(l.name == "world" ? LinkDescription<double>{"ground", l.inertia} : l);
    for (auto j : joints) {
      if (j.name == "root_joint") j.name = "base_joint";
      if (j.parent == "world") j.parent = "ground";
      rebuilt.addJoint(j);
    }
    const Model<double> on_base = rebuilt.build();
    const std::string error = modelErrorOf([&] { withRootJoint(on_base, again); });
    EXPECT_NE(error.find("would repeat the degrees of freedom of joint 'base_joint'"), std::string::npos) << error;
  }
}

TEST(HostileInput, RootJointsThatRepeatAMotionOrAreNoneOfTheEnumAreRefused) {
  using test::modelErrorOf;
  // A free-flyer on a massless root with one joint: the base undoes that joint (M singular at every q).
  const std::string error = modelErrorOf([&] { withRootJoint(twoLinkArm(0.3), RootJoint::FreeFlyer); });
  EXPECT_NE(error.find("a floating root joint would repeat the motion of joint 'j1', the only movable joint of the "
                       "massless root link 'base'"),
            std::string::npos)
      << error;
  EXPECT_EQ(modelErrorOf([&] { withRootJoint(twoLinkArm(0.3, 5.0), RootJoint::FreeFlyer); }), "");
  // A value cast from an integer became a planar base.
  const std::string cast = modelErrorOf([&] { withRootJoint(twoLinkArm(0.3), static_cast<RootJoint>(7)); });
  EXPECT_NE(cast.find("unknown root joint 7"), std::string::npos) << cast;
}

TEST(HostileInput, APolicyResizedThroughTheSolverIsReportedNotReadPastItsEnd) {
  const Model<double> arm = twoLinkArm(0.3);
  HybridDynamics<double, Svd<double>> solver(arm, 1);
  const AccelerationConstraint<double> set = xRowAtTheTip(arm);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2), q = Eigen::VectorXd::Constant(2, 0.4);
  for (const int rows : {0, 3}) {  // (0 wrote past its end: AddressSanitizer)
    solver.policy().resize(rows);
    const Status s = solver.compute(q, zero, zero, test::standardGravity(), {}, {set});
    EXPECT_TRUE(test::failedWith(s, InputError::PolicySize)) << rows;
    EXPECT_EQ(s.expected, 1);
    EXPECT_EQ(s.actual, rows);
    EXPECT_FALSE(solver.solved());
  }
  solver.policy().resize(1);
  EXPECT_TRUE(test::isOk(solver.compute(q, zero, zero, test::standardGravity(), {}, {set})));
  // The index accessors of the diagnostics read past their arrays for an index out of range.
  EXPECT_EQ(solver.internalToUserColumn(0), 0);
  EXPECT_EQ(solver.setOfInternalColumn(0), 0);
  EXPECT_EQ(solver.subtreeColumnEnd(BodyIndex(1)), 1);
  for (const int c : {-1, 1, 5}) {
    EXPECT_THROW((void)solver.internalToUserColumn(c), std::out_of_range) << c;
    EXPECT_THROW((void)solver.setOfInternalColumn(c), std::out_of_range) << c;
  }
  for (const BodyIndex b : {BodyIndex(-1), BodyIndex(2), BodyIndex(7)}) {
    EXPECT_THROW((void)solver.subtreeBodyEnd(b), std::out_of_range) << b.value();
    EXPECT_THROW((void)solver.subtreeColumnBegin(b), std::out_of_range) << b.value();
    EXPECT_THROW((void)solver.subtreeColumnEnd(b), std::out_of_range) << b.value();
  }
  // Used directly, a policy refuses a row count it cannot hold (LdltRankOne<double, 6> wrote past its
  // fixed storage with NDEBUG), and takes zero rows (Eigen's SVD asserted on the empty identity).
  LdltRankOne<double, 6> fixed;
  EXPECT_THROW(fixed.resize(7), std::invalid_argument);
  EXPECT_NO_THROW(fixed.resize(6));
  EXPECT_NO_THROW(fixed.resize(0));
  Rrqr<double> dynamic;
  EXPECT_THROW(dynamic.resize(-1), std::invalid_argument);
  EXPECT_NO_THROW(dynamic.resize(60));
  EXPECT_NO_THROW(dynamic.resize(0));
}

TEST(HostileInput, ANonFiniteTimeStepAndBadRandomArgumentsAreNamed) {
  const Model<double> arm = twoLinkArm(0.3);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(2, 0.4), v = Eigen::VectorXd::Ones(2);
  Eigen::VectorXd out(2);
  for (const double dt : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const Status s = integrate(arm, q, v, dt, out);
    EXPECT_TRUE(test::failedWith(s, InputError::NonFiniteTimeStep)) << dt;  // it said "velocity (qd)"
    EXPECT_EQ(describe(s), "non-finite time step (dt)");
  }
  EXPECT_THROW(randomJointVector<double>(-1, 0), std::invalid_argument);
  EXPECT_THROW(randomJointVector<double>(3, 0, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(randomJointVector<double>(3, 0, -1.0), std::invalid_argument);
  EXPECT_EQ(randomJointVector<double>(3, 0, 2.0).size(), 3);
}

TEST(HostileInput, RandomConfigurationsWithinLimitsAtTheEdgeOfTheDoubles) {
  // hi − lo overflows for ±1e308: the range is halved first (it gave inf before).
  ModelBuilder<double> b;
  b.addLink("base");
  b.addLink("l1", RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
  JointDescription<double> j;
  j.name = "slide";
  j.type = JointType::Prismatic;
  j.parent = "base";
  j.child = "l1";
  j.axis = Vector3<double>::UnitX();
  j.limits.lower = -1e308;
  j.limits.upper = 1.5e308;
  b.addJoint(j);
  const Model<double> m = b.build();
  std::mt19937 engine(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, engine);
    ASSERT_TRUE(std::isfinite(q[0]));
    EXPECT_GE(q[0], -1e308);
    EXPECT_LE(q[0], 1.5e308);
  }
}

}  // namespace
}  // namespace vereshchagin
