// Trees and constraints on any link, beyond the random-task oracle tests of oracle_test.cpp, every policy:
//  a. a tree that is a chain gives the chain's results:
//     - a chain with massless sensor frames on fixed joints hanging off intermediate links (a tree of
//       links, a chain of bodies) against the same chain without them: the same bodies and the same
//       arithmetic, so q̈, ν and tauConstraint are bit-identical; rows on a sensor frame against the
//       same rows moved to its parent link (directions through X*): relative ≤ 1e-12 (different
//       arithmetic: the rows' directions are transformed);
//     - a chain as one branch of a tree, hanging from the fixed root so that it is dynamically
//       decoupled from the rest, extracted again with extractChain: the extracted chain equals the
//       chain exactly; the tree gives the chain's q̈, ν and tauConstraint on its joints bit-identically
//       when only the chain is constrained, and to relative ≤ 1e-12 when the other branch is
//       constrained too (the policy then factors a larger, block-diagonal L);
//     - the CLI's two forms of one task on the KUKA LWR, the chain root → link_7 (extractChain) and the
//       tree below the root (extractSubtree, which keeps the massless tool0): bit-identical;
//  b. constraints on an intermediate link of a chain (the LWR's link_4), feasible in every frame and
//     kind and singular (q = 0, six rows: rank 3, linear y, linear z and angular x lost), against the
//     dense KKT oracle, with physical checks: every feasible row met, the link's acceleration in the
//     constraint frame gives b, the joints beyond the link carry no constraint torque;
//  c. several constraint sets on one link (bit-identical to the one set they split), and sets given in
//     an order different from body order (ν stays in the user's order: bit-identical to the same sets
//     in body order, permuted), against the oracle;
//  e. zero allocation in compute() for singular tasks on a tree with sets on branch tips and an
//     intermediate link (feasible ones are in no_allocation_test.cpp).
// Worst errors seen (Eigen 3.4, g++ 12 -O2, all policies; printed at exit): rows on sensor frames vs on
// the parent link 3.4e-15; the chain's part of a tree whose other branch is constrained too 9.6e-15
// (Svd: 0); intermediate link against the oracle 1.3e-11 (Svd, LdltRankOne) and 5.6e-10 (Rrqr) at
// cond(L̃) up to 3.4e6 (random poses), 7.7e-15 at the singular q = 0; several sets / user order 1.7e-14.
// Every "bit-identical" comparison is exact equality (EXPECT_EQ), and holds for all three policies.

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/matrix_compare.hpp"
#include "support/no_allocation.hpp"

namespace vereshchagin {
namespace {

using test::Oracle;
using test::PolicyKind;
using test::Problem;

class TreeTest : public ::testing::TestWithParam<PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, TreeTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

Transform<double> randomPose(test::Random& rng) { return Transform<double>(rng.rotation(), rng.vector3(-0.3, 0.3)); }

/// The problem with every link index of `from` replaced by the link of the same name in `to`.
Problem onModel(const Problem& p, const Model<double>& from, const Model<double>& to) {
  Problem out = p;
  for (auto& w : out.wrenches) w.link = to.linkIndex(from.linkName(w.link));
  for (auto& c : out.constraints) c.link = to.linkIndex(from.linkName(c.link));
  return out;
}

/// Expects bit-identical outputs (the same arithmetic on the same numbers).
void expectIdentical(const test::SolverOutput& actual, const test::SolverOutput& expected) {
  EXPECT_EQ(actual.qdd, expected.qdd);
  EXPECT_EQ(actual.nu, expected.nu);
  EXPECT_EQ(actual.tau_constraint, expected.tau_constraint);
  EXPECT_EQ(actual.unmet, expected.unmet);
  EXPECT_EQ(actual.rank, expected.rank);
}

AccelerationConstraint<double> rows(LinkIndex link, ReferenceFrame frame, AccelerationKind kind, const Matrix6X<double>& directions,
                                    const VectorX<double>& b) {
  AccelerationConstraint<double> set;
  set.link = link;
  set.frame = frame;
  set.kind = kind;
  set.directions = directions;
  set.acceleration_energy = b;
  return set;
}

// --- a. a tree that is a chain ----------------------------------------------------------------------

TEST_P(TreeTest, ChainWithFixedSensorFramesIsTheChain) {
  double worst_moved = 0.0;
  for (const auto& robot : {test::randomChains()[1], test::randomChains()[2]}) {
    SCOPED_TRACE(robot.name);
    const Model<double> chain = randomModel<double>(robot.options, robot.seed);
    test::Random rng(robot.seed + 4000);
    ModelBuilder<double> builder;
    for (const auto& l : chain.linkDescriptions()) builder.addLink(l);
    for (const auto& j : chain.jointDescriptions()) builder.addJoint(j);
    // A massless sensor frame on every other link, intermediate ones included, and one on a sensor.
    std::vector<std::string> sensors;
    std::vector<Transform<double>> sensor_poses;
    for (LinkIndex l(1); l < chain.linkCount(); l = LinkIndex(l + 2)) {
      const std::string name = "sensor_" + std::to_string(l);
      sensor_poses.push_back(randomPose(rng));
      builder.addLink(name);
      builder.addJoint(name + "_joint", JointType::Fixed, chain.linkName(l), name, sensor_poses.back());
      sensors.push_back(name);
    }
    builder.addLink("sensor_on_sensor");
    builder.addJoint("sensor_on_sensor_joint", JointType::Fixed, sensors[0], "sensor_on_sensor", randomPose(rng));
    const Model<double> tree = builder.build();
    // A tree of links (intermediate links have two children) over the chain's bodies.
    ASSERT_EQ(tree.dof(), chain.dof());
    ASSERT_EQ(tree.linkCount(), chain.linkCount() + static_cast<int>(sensors.size()) + 1);
    EXPECT_GT(tree.tipLinks().size(), chain.tipLinks().size());
    for (BodyIndex b(0); b < chain.dof(); ++b) {
      EXPECT_EQ(tree.parent(b), chain.parent(b));
      EXPECT_EQ(tree.joint(tree.jointOfBody(b)).name, chain.joint(chain.jointOfBody(b)).name);
    }

    for (const auto& scenario : test::constraintScenarios(chain, false)) {
      SCOPED_TRACE(scenario.name);
      Problem p;
      Oracle o;
      ASSERT_TRUE(test::randomFeasibleTask(chain, rng, scenario, 2, p, o));
      const test::SolverOutput on_chain = test::solveWith(GetParam(), chain, p);
      const test::SolverOutput on_tree = test::solveWith(GetParam(), tree, onModel(p, chain, tree));
      expectIdentical(on_tree, on_chain);
      test::checkAgainstOracle(chain, p, o, on_chain, test::conditionedTolerance(o.condition));
    }

    // Rows on sensor frames (own frame, spatial) = the same rows on the parent link, directions
    // d_parent = X*_parent,sensor d_sensor.
    for (int trial = 0; trial < 3; ++trial) {
      Problem on_sensors = test::randomState(tree, rng, 0);
      Problem on_parents = on_sensors;
      // The middle sensor and the last one (deepest), as many rows as their depth allows (up to 2).
      for (int k : {static_cast<int>(sensors.size()) / 2, static_cast<int>(sensors.size()) - 1}) {
        const LinkIndex link = tree.linkIndex(sensors[k]);
        const int count = std::min(2, test::linkDepth(tree, link));
        AccelerationConstraint<double> set =
            test::randomConstraintSet(rng, link, count, ReferenceFrame::Link, AccelerationKind::Spatial, true);
        on_sensors.constraints.push_back(set);
        for (int j = 0; j < set.directions.cols(); ++j)
          set.directions.col(j) = (sensor_poses[k] * Force<double>::fromVector(set.directions.col(j))).toVector();
        set.link = chain.linkIndex(tree.linkName(tree.parentLink(link)));
        on_parents.constraints.push_back(set);
      }
      const int m = constraintRowCount(on_sensors.constraints);
      ASSERT_GE(m, 3);
      const Oracle o = test::kktOracle(chain, on_parents);
      ASSERT_EQ(o.rank, m);
      const test::SolverOutput a = test::solveWith(GetParam(), tree, on_sensors);
      const test::SolverOutput b = test::solveWith(GetParam(), chain, on_parents);
      EXPECT_MATRIX_NEAR(a.qdd, b.qdd, 1e-12);
      EXPECT_MATRIX_NEAR(a.nu, b.nu, 1e-12);
      EXPECT_MATRIX_NEAR(a.tau_constraint, b.tau_constraint, 1e-12);
      EXPECT_MATRIX_NEAR(a.unmet, Eigen::VectorXd::Zero(m), test::conditionedTolerance(o.condition));
      test::checkAgainstOracle(chain, on_parents, o, b, test::conditionedTolerance(o.condition));
      worst_moved = std::max({worst_moved, test::relativeError(a.qdd, b.qdd), test::relativeError(a.nu, b.nu),
                              test::relativeError(a.tau_constraint, b.tau_constraint)});
    }
  }
  test::recordError(test::policyName(GetParam()) + "/tree: rows on sensor frames vs on parents", worst_moved);
}

/// The chain with the links of `other` (except its root) hung from the chain's root, renamed "other_*".
Model<double> chainPlusBranch(const Model<double>& chain, const Model<double>& other) {
  ModelBuilder<double> builder;
  for (const auto& l : chain.linkDescriptions()) builder.addLink(l);
  for (const auto& j : chain.jointDescriptions()) builder.addJoint(j);
  for (int l = 1; l < other.linkCount(); ++l) {
    LinkDescription<double> d = other.linkDescriptions()[l];
    d.name = "other_" + d.name;
    builder.addLink(d);
  }
  for (JointDescription<double> j : other.jointDescriptions()) {
    j.name = "other_" + j.name;
    j.parent = j.parent == other.rootLinkName() ? chain.rootLinkName() : "other_" + j.parent;
    j.child = "other_" + j.child;
    builder.addJoint(j);
  }
  return builder.build();
}

TEST_P(TreeTest, ChainAsABranchOfATreeIsTheChain) {
  double worst_coupled = 0.0;
  const auto robot = test::randomChains()[2];  // chain12_rotors
  const Model<double> chain = randomModel<double>(robot.options, robot.seed);
  const auto other_robot = test::randomTrees()[0];
  const Model<double> other = randomModel<double>(other_robot.options, other_robot.seed);
  const Model<double> tree = chainPlusBranch(chain, other);
  const int n = chain.dof();
  ASSERT_EQ(tree.dof(), n + other.dof());
  for (BodyIndex b(0); b < n; ++b)  // the chain's joints come first
    ASSERT_EQ(tree.joint(tree.jointOfBody(b)).name, chain.joint(chain.jointOfBody(b)).name);

  // The branch extracted again: the same model.
  const Model<double> extracted = extractChain(tree, tree.rootLinkName(), "tool_1");
  ASSERT_EQ(extracted.dof(), n);
  ASSERT_EQ(extracted.linkCount(), chain.linkCount());
  for (LinkIndex l(0); l < chain.linkCount(); ++l) EXPECT_EQ(extracted.linkName(l), chain.linkName(l));

  test::Random rng(4100);
  for (const auto& scenario : test::constraintScenarios(chain, false)) {
    SCOPED_TRACE(scenario.name);
    Problem p;
    Oracle o;
    ASSERT_TRUE(test::randomFeasibleTask(chain, rng, scenario, 1, p, o));
    const test::SolverOutput on_chain = test::solveWith(GetParam(), chain, p);
    expectIdentical(test::solveWith(GetParam(), extracted, onModel(p, chain, extracted)), on_chain);

    // In the tree, with the other branch moving and pushed but not constrained.
    const Problem other_state = test::randomState(tree, rng, 0);
    Problem t = onModel(p, chain, tree);
    for (Eigen::VectorXd* v : {&t.q, &t.qd, &t.tau}) v->conservativeResize(tree.dof());
    t.q.tail(other.dof()) = other_state.q.tail(other.dof());
    t.qd.tail(other.dof()) = other_state.qd.tail(other.dof());
    t.tau.tail(other.dof()) = other_state.tau.tail(other.dof());
    t.wrenches.push_back({tree.linkIndex("other_" + other.linkName(LinkIndex(other.linkCount() - 1))), ReferenceFrame::Base,
                          Force<double>(Vector3<double>(1, -2, 3), Vector3<double>(0.5, 0, -0.2))});
    const test::SolverOutput on_tree = test::solveWith(GetParam(), tree, t);
    EXPECT_EQ(Eigen::VectorXd(on_tree.qdd.head(n)), on_chain.qdd);
    EXPECT_EQ(Eigen::VectorXd(on_tree.tau_constraint.head(n)), on_chain.tau_constraint);
    EXPECT_EQ(on_tree.nu, on_chain.nu);
    EXPECT_EQ(on_tree.unmet, on_chain.unmet);
    EXPECT_TRUE(on_tree.tau_constraint.tail(other.dof()).isZero(1e-12));

    // The other branch constrained as well: the chain's part unchanged up to rounding.
    Problem both = t;
    const LinkIndex other_tip = tree.linkIndex("other_" + other.linkName(LinkIndex(other.linkCount() - 1)));
    both.constraints.insert(both.constraints.begin(),
                            test::randomConstraintSet(rng, other_tip, 1, ReferenceFrame::BaseAligned,
                                                      AccelerationKind::Classical, true));
    const Oracle ob = test::kktOracle(tree, both);
    ASSERT_EQ(ob.rank, constraintRowCount(both.constraints));
    const test::SolverOutput coupled = test::solveWith(GetParam(), tree, both);
    test::checkAgainstOracle(tree, both, ob, coupled, test::conditionedTolerance(ob.condition));
    const int m = constraintRowCount(p.constraints);
    EXPECT_MATRIX_NEAR(coupled.qdd.head(n), on_chain.qdd, 1e-12);
    EXPECT_MATRIX_NEAR(coupled.nu.tail(m), on_chain.nu, 1e-12);
    EXPECT_MATRIX_NEAR(coupled.tau_constraint.head(n), on_chain.tau_constraint, 1e-12);
    worst_coupled = std::max({worst_coupled, test::relativeError(coupled.qdd.head(n), on_chain.qdd),
                              test::relativeError(coupled.nu.tail(m), on_chain.nu),
                              test::relativeError(coupled.tau_constraint.head(n), on_chain.tau_constraint)});
  }
  test::recordError(test::policyName(GetParam()) + "/tree: chain branch, other branch constrained", worst_coupled);
}

// The command line's "tip" form (extractChain root -> link_7) and tip-less form (extractSubtree: the
// whole tree, tool0 included) of one task on the LWR.
TEST_P(TreeTest, KukaTipAndTipLessFormsAgree) {
  const Model<double> full = test::kukaLwrFromUrdfOrBuilt();
  const std::string root = full.rootLinkName();
  const Model<double> chain = extractChain(full, root, "link_7");
  const Model<double> subtree = extractSubtree(full, root);
  ASSERT_EQ(chain.dof(), 7);
  ASSERT_EQ(subtree.linkCount(), chain.linkCount() + 1);  // tool0
  test::Random rng(4200);
  for (int trial = 0; trial < 3; ++trial) {
    Problem p = test::randomState(chain, rng, 3);
    p.constraints = {test::randomConstraintSet(rng, chain.linkIndex("link_7"), 3, test::frameOf(trial),
                                               test::kindOf(trial + 3), true),
                     test::randomConstraintSet(rng, chain.linkIndex("link_4"), 2, test::frameOf(trial + 1),
                                               test::kindOf(trial), false)};
    const test::SolverOutput a = test::solveWith(GetParam(), chain, p);
    expectIdentical(test::solveWith(GetParam(), subtree, onModel(p, chain, subtree)), a);
    expectIdentical(test::solveWith(GetParam(), full, onModel(p, chain, full)), a);
    const Oracle o = test::kktOracle(chain, p);
    test::checkAgainstOracle(chain, p, o, a, test::conditionedTolerance(o.condition));
  }
}

// --- b. constraints on an intermediate link of a chain ----------------------------------------------

TEST_P(TreeTest, IntermediateLinkOfAChainFeasible) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const LinkIndex elbow = model.linkIndex("link_4");
  ASSERT_EQ(test::linkDepth(model, elbow), 4);
  test::Random rng(4300);
  double worst = 0.0, worst_condition = 1.0;
  for (int combination = 0; combination < 6; ++combination) {
    const ReferenceFrame frame = test::frameOf(combination);
    const AccelerationKind kind = test::kindOf(combination);
    SCOPED_TRACE(std::string(referenceFrameName(frame)) + (kind == AccelerationKind::Spatial ? " spatial" : " classical"));
    Problem p = test::randomState(model, rng, 3);
    // Four random orthonormal rows for the four joints above link_4. (Not three linear rows: link_4's
    // origin lies on joint 3's axis, so only joints 1 and 2 move it.)
    p.constraints = {test::randomConstraintSet(rng, elbow, 4, frame, kind, true, 2.0)};
    const Matrix6X<double> a = p.constraints[0].directions;
    const Oracle o = test::kktOracle(model, p);
    ASSERT_EQ(o.rank, 4);
    const double tol = test::conditionedTolerance(o.condition);
    const auto solver = test::makeSolver(GetParam(), model, 4);
    ASSERT_TRUE(test::isOk(solver->compute(p)));
    const test::SolverOutput out = test::outputOf(*solver, 1);
    const test::Errors e = test::checkAgainstOracle(model, p, o, out, tol);
    worst = std::max({worst, e.qdd, e.nu, e.tau_constraint});
    worst_condition = std::max(worst_condition, o.condition);
    EXPECT_EQ(out.rank, 4);
    EXPECT_MATRIX_NEAR(out.unmet, Eigen::VectorXd::Zero(4), tol);
    // The link's acceleration in the constraint's frame and kind gives b.
    const Vector6<double> acc = solver->linkAcceleration(elbow, frame, kind).toVector();
    EXPECT_MATRIX_NEAR(a.transpose() * acc, p.constraints[0].acceleration_energy, tol);
    // A wrench on link_4 loads joints 1-4 only.
    EXPECT_TRUE(out.tau_constraint.tail(3).isZero(1e-12)) << out.tau_constraint.transpose();
    EXPECT_GT(out.tau_constraint.head(4).cwiseAbs().maxCoeff(), 1e-3);
  }
  test::recordError(test::policyName(GetParam()) + "/intermediate link (LWR link_4): qdd, nu, tau_c", worst, worst_condition);
}

TEST_P(TreeTest, IntermediateLinkOfAChainSingular) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const LinkIndex elbow = model.linkIndex("link_4");
  test::Random rng(4400);
  double worst = 0.0;
  // At q = 0 link_4's origin sits on the axes of joints 1 and 3: joints 1-4 can move it along x and turn
  // it about y and z only (root axes).
  for (bool moving : {false, true}) {
    SCOPED_TRACE(moving ? "q̇, τ, b ≠ 0 (infeasible)" : "at rest, b = 0 (consistent)");
    Problem p;
    p.q = Eigen::VectorXd::Zero(7);
    p.qd = moving ? Eigen::VectorXd(rng.matrix(7, 1)) : Eigen::VectorXd::Zero(7);
    p.tau = moving ? Eigen::VectorXd(rng.matrix(7, 1, -5.0, 5.0)) : Eigen::VectorXd::Zero(7);
    const VectorX<double> b = moving ? VectorX<double>(rng.matrix(6, 1)) : VectorX<double>::Zero(6);
    p.constraints = {rows(elbow, ReferenceFrame::BaseAligned, AccelerationKind::Classical, Matrix6X<double>::Identity(6, 6), b)};
    const Oracle o = test::kktOracle(model, p);
    ASSERT_EQ(o.rank, 3);
    const auto solver = test::makeSolver(GetParam(), model, 6);
    ASSERT_TRUE(test::isOk(solver->compute(p)));
    EXPECT_EQ(solver->rank(), 3);
    EXPECT_EQ(solver->status(), CouplingStatus::Singular);
    const test::SolverOutput out = test::outputOf(*solver, 1);
    const test::Errors e = test::checkAgainstOracle(model, p, o, out, test::conditionedTolerance(o.condition));
    worst = std::max({worst, e.qdd, e.nu, e.tau_constraint});
    // The lost subspace (user order) is {linear y, linear z, angular x}.
    const Eigen::MatrixXd lost_internal = solver->lostCombinations();
    ASSERT_EQ(lost_internal.cols(), 3);
    Eigen::MatrixXd lost(6, 3);
    for (int c = 0; c < 6; ++c) lost.row(solver->internalToUserColumn(c)) = lost_internal.row(c);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 6);
    expected(1, 1) = expected(2, 2) = expected(3, 3) = 1.0;
    EXPECT_MATRIX_NEAR(lost * lost.transpose(), expected, 1e-9);
    // The achievable rows (linear x, angular y, z) are met; at rest the lost ones are met too.
    for (int row : {0, 4, 5}) EXPECT_NEAR(out.unmet[row], 0.0, 1e-10) << "row " << row;
    if (moving) {
      EXPECT_GT(out.unmet.cwiseAbs().maxCoeff(), 1e-3);
    } else {
      EXPECT_MATRIX_NEAR(out.unmet, Eigen::VectorXd::Zero(6), 1e-12);
    }
    EXPECT_TRUE(out.tau_constraint.tail(3).isZero(1e-12)) << out.tau_constraint.transpose();
  }
  test::recordError(test::policyName(GetParam()) + "/intermediate link singular (LWR q=0): qdd, nu, tau_c", worst);
}

// --- c. several sets on one link, sets out of body order --------------------------------------------

TEST_P(TreeTest, SeveralSetsOnOneLinkAndUserOrder) {
  const auto robot = test::randomTrees()[1];  // tree16_rotors
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  const std::vector<test::Scenario> scenarios = test::constraintScenarios(model, true);
  const std::vector<LinkIndex>& tips = scenarios[0].links;  // tips on different branches, deepest first
  const std::vector<LinkIndex>& with_middle = scenarios[1].links;
  ASSERT_GE(tips.size(), 2u);
  const LinkIndex tip = tips[0], other_tip = tips[1], middle = with_middle.back();
  ASSERT_LT(model.bodyOfLink(middle), model.bodyOfLink(tip));
  test::Random rng(4500);
  double worst = 0.0, worst_condition = 1.0;
  int solved = 0;
  for (int draw = 0; draw < 6 && solved < 4; ++draw) {
    SCOPED_TRACE("draw " + std::to_string(draw));
    Problem whole = test::randomState(model, rng, 3);
    const AccelerationConstraint<double> four =
        test::randomConstraintSet(rng, tip, 4, test::frameOf(draw), test::kindOf(draw), draw % 2 == 0);
    // The four rows as one set, and split into two sets on the same link.
    whole.constraints = {four};
    Problem split = whole;
    AccelerationConstraint<double> first = four, second = four;
    first.directions = four.directions.leftCols(1);
    first.acceleration_energy = four.acceleration_energy.head(1);
    second.directions = four.directions.rightCols(3);
    second.acceleration_energy = four.acceleration_energy.tail(3);
    split.constraints = {first, second};
    const Oracle o = test::kktOracle(model, whole);
    if (o.rank != 4 || o.condition > 1e6) continue;  // a draw the branch cannot fully realise
    ++solved;
    const test::SolverOutput one = test::solveWith(GetParam(), model, whole);
    const test::SolverOutput two = test::solveWith(GetParam(), model, split);
    expectIdentical(two, one);  // the same columns in the same internal order
    const test::Errors e = test::checkAgainstOracle(model, split, o, two, test::conditionedTolerance(o.condition));
    worst = std::max({worst, e.qdd, e.nu, e.tau_constraint});
    worst_condition = std::max(worst_condition, o.condition);
    ASSERT_EQ(two.wrenches.size(), 2u);
    EXPECT_MATRIX_NEAR((two.wrenches[0] + two.wrenches[1]).toVector(), one.wrenches[0].toVector(), 1e-12);

    // User order against body order: [tip, middle, other tip, tip again] and the same sets sorted by
    // body; ν follows the order given.
    const AccelerationConstraint<double> at_middle =
        test::randomConstraintSet(rng, middle, 1, test::frameOf(draw + 1), test::kindOf(draw + 1), true);
    const AccelerationConstraint<double> at_other =
        test::randomConstraintSet(rng, other_tip, 2, test::frameOf(draw + 2), test::kindOf(draw + 2), true);
    Problem user = whole;
    user.constraints = {first, at_middle, at_other, second};
    std::vector<int> order(4);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return model.bodyOfLink(user.constraints[a].link) < model.bodyOfLink(user.constraints[b].link);
    });
    ASSERT_NE(order, std::vector<int>({0, 1, 2, 3}));
    Problem sorted = user;
    for (int k = 0; k < 4; ++k) sorted.constraints[k] = user.constraints[order[k]];
    const Oracle ou = test::kktOracle(model, user);
    if (ou.rank != constraintRowCount(user.constraints)) continue;
    const test::SolverOutput u = test::solveWith(GetParam(), model, user);
    const test::SolverOutput s = test::solveWith(GetParam(), model, sorted);
    const test::Errors eu = test::checkAgainstOracle(model, user, ou, u, test::conditionedTolerance(ou.condition));
    worst = std::max({worst, eu.qdd, eu.nu, eu.tau_constraint});
    worst_condition = std::max(worst_condition, ou.condition);
    EXPECT_EQ(u.qdd, s.qdd);
    EXPECT_EQ(u.tau_constraint, s.tau_constraint);
    // Row offsets of each set in both orders: ν and unmet of a set are the same numbers.
    std::vector<int> user_offset(5, 0), sorted_offset(5, 0);
    for (int k = 0; k < 4; ++k) {
      user_offset[k + 1] = user_offset[k] + static_cast<int>(user.constraints[k].directions.cols());
      sorted_offset[k + 1] = sorted_offset[k] + static_cast<int>(sorted.constraints[k].directions.cols());
    }
    for (int k = 0; k < 4; ++k) {
      const int set = order[k];
      const int count = static_cast<int>(sorted.constraints[k].directions.cols());
      EXPECT_EQ(Eigen::VectorXd(s.nu.segment(sorted_offset[k], count)), Eigen::VectorXd(u.nu.segment(user_offset[set], count)))
          << "set " << set;
      EXPECT_EQ(Eigen::VectorXd(s.unmet.segment(sorted_offset[k], count)),
                Eigen::VectorXd(u.unmet.segment(user_offset[set], count)))
          << "set " << set;
      EXPECT_EQ(s.wrenches[k].toVector(), u.wrenches[set].toVector()) << "set " << set;
    }
  }
  EXPECT_GE(solved, 3);
  test::recordError(test::policyName(GetParam()) + "/several sets on one link, user order: qdd, nu, tau_c", worst,
                    worst_condition);
}

// --- e. no allocation: singular tasks on a tree -------------------------------------------------------

TEST_P(TreeTest, SingularTasksOnATreeAllocateNothing) {
  const auto robot = test::randomTrees()[2];  // tree30
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  test::Random rng(4600);
  for (const auto& scenario : test::constraintScenarios(model, true)) {
    SCOPED_TRACE(scenario.name);
    Problem p;
    Oracle o;
    ASSERT_TRUE(test::randomFeasibleTask(model, rng, scenario, 0, p, o));
    // Make it singular: the first set's first row again, as a set of its own on the same link, given last.
    AccelerationConstraint<double> again = p.constraints[0];
    again.directions = again.directions.leftCols(1).eval();
    again.acceleration_energy = again.acceleration_energy.head(1).eval();
    again.acceleration_energy[0] += 1.0;  // and inconsistent with it
    p.constraints.push_back(again);
    const int m = constraintRowCount(p.constraints);
    const auto solver = test::makeSolver(GetParam(), model, m);
    ASSERT_TRUE(test::isOk(solver->compute(p)));  // warm-up
    std::size_t allocations = 0;
    Status status = Status::failure(InputError::ConstraintRowCount);
    {
      test::NoAllocationGuard guard;
      status = solver->compute(p);
      allocations = guard.stop();
    }
    EXPECT_TRUE(test::isOk(status));
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(solver->rank(), m - 1);
    EXPECT_EQ(solver->status(), CouplingStatus::Singular);
    // The duplicated row is met half-way from both sides (least squares): unmet ±0.5.
    EXPECT_NEAR(solver->unmet()[0], 0.5, 1e-8);
    EXPECT_NEAR(solver->unmet()[m - 1], -0.5, 1e-8);
  }
}

}  // namespace
}  // namespace vereshchagin
