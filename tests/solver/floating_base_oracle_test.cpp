// HybridDynamics on floating bases (free-flyer and planar root joints, spherical and planar joints
// inside the tree), every policy, against the dense KKT oracle of Gauss's principle
// (test::kktOracle: CRBA M, the RNEA bias, Jc = AᵀJ and the J̇q̇ terms, minimum-norm least squares)
// with the rule of tests/solver/oracle_test.cpp (relative to max(1, |value|),
// tol = 1e-10 · max(1, cond(L̃))):
//  - m = 0 is exactly ABA;
//  - feasible random tasks on several links (different branches, an intermediate link, a tool, two
//    full six-row sets), all frames, spatial and classical rows: q̈, ν, tauConstraint, every link
//    acceleration, L and unmet equal the oracle; the RNEA and wrench identities hold;
//  - singular and infeasible tasks: duplicated rows (consistent and not), the same angular row in two
//    frames, rows on the massless "world" link (always lost), a link and its tool constrained twice,
//    more rows than joints: the oracle's least-squares answer, and the rank the oracle, rank(AᵀJ)
//    and the solver agree on;
//  - a regression case found by the rank set (LinearRowsOnlyThePlanarBaseMoves): linear rows on a
//    link whose origin only the planar base moves (rank 2 of 3), with rows on two more links;
//  - rank agreement: the policy's rank equals the numerical rank of the stacked rows AᵀJ on 600
//    random small floating-base cases per policy (LdltRankOne, not rank revealing, may report a lost
//    direction as kept in at most 5 % of them, never the reverse); the report's rank and its
//    rank_by_joint (one entry per movable joint, the root joint's = rank(AᵀJ));
//  - compute() allocates nothing on floating-base models (m = 0, feasible and singular tasks, a
//    rejected call);
//  - bad input: q of length nv, τ of length nq, non-unit quaternions (row = qw's index in q).
// The worst errors are printed at exit (the summary of solver_test_support) and quoted in the report.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "support/matrix_compare.hpp"
#include "support/no_allocation.hpp"
#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::Oracle;
using test::PolicyKind;
using test::Problem;
using test::constraintJacobian;
using test::randomMultiDofTree;
using test::referenceRank;

// --- floating-base models and states --------------------------------------------------------------

struct FloatingCase {
  std::string name;
  Model<double> model;
};

const std::vector<FloatingCase>& floatingCases() {
  static const std::vector<FloatingCase> all = {
      {"free_tree8", withRootJoint(randomMultiDofTree(8, 311, 0.0, false), RootJoint::FreeFlyer)},
      {"free_tree14_rotors", withRootJoint(randomMultiDofTree(14, 312, 0.4, false), RootJoint::FreeFlyer)},
      {"free_tree10_spherical_planar", withRootJoint(randomMultiDofTree(10, 313, 0.3, true), RootJoint::FreeFlyer)},
      {"planar_tree9_spherical_planar", withRootJoint(randomMultiDofTree(9, 314, 0.2, true), RootJoint::Planar)},
  };
  return all;
}

/// A random instant: q on the manifold (unit quaternions), q̇ and τ uniform, `wrench_count` wrenches
/// on random links cycling through the three frames.
Problem floatingState(const Model<double>& model, test::Random& rng, int wrench_count) {
  const ReferenceFrame frames[] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};
  Problem p;
  p.q = randomConfiguration(model, rng.engine());
  p.qd = rng.matrix(model.nv(), 1, -1.5, 1.5);
  p.tau = rng.matrix(model.nv(), 1, -10.0, 10.0);
  for (int k = 0; k < wrench_count; ++k) {
    const LinkIndex link(std::min(model.linkCount() - 1, static_cast<int>(rng.uniform(0.0, 1.0) * model.linkCount())));
    p.wrenches.push_back(LinkWrench<double>{link, frames[k % 3], Force<double>(rng.vector3(-10.0, 10.0), rng.vector3(-3.0, 3.0))});
  }
  return p;
}

/// test::randomFeasibleTask for floating-base states: rows per set drawn as there, redrawn until L is
/// full rank with scaled condition ≤ max_condition.
bool floatingFeasibleTask(const Model<double>& model, test::Random& rng, const test::Scenario& scenario, int first_frame,
                          Problem& problem, Oracle& oracle, double max_condition = 1e8, int attempts = 40) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    problem = floatingState(model, rng, 4);
    int combination = first_frame + attempt;
    const int sets = static_cast<int>(scenario.links.size());
    for (LinkIndex link : scenario.links) {
      const int depth = test::linkDepth(model, link);
      if (depth == 0) continue;
      const int most = std::max(1, std::min(6, depth) / (sets > 1 ? sets - 1 : 1));
      const int rows = 1 + static_cast<int>(rng.uniform(0.0, 1.0) * most) % most;
      const bool orthonormal = rng.uniform(0.0, 1.0) < 0.5;
      problem.constraints.push_back(test::randomConstraintSet(rng, link, rows, test::frameOf(combination),
                                                              test::kindOf(combination), orthonormal));
      ++combination;
    }
    oracle = test::kktOracle(model, problem);
    const int m = constraintRowCount(problem.constraints);
    if (m > 0 && oracle.rank == m && oracle.condition <= max_condition) return true;
  }
  return false;
}

/// The test's scenarios (support's tree scenarios) plus two full six-row sets on two branches.
std::vector<test::Scenario> floatingScenarios(const Model<double>& model) {
  std::vector<test::Scenario> out = test::constraintScenarios(model, true);
  if (out.front().links.size() >= 2) out.push_back({"two branches, 6 + 6 rows", {out.front().links[0], out.front().links[1]}});
  return out;
}

AccelerationConstraint<double> constraintSet(LinkIndex link, ReferenceFrame frame, AccelerationKind kind,
                                             const MatrixXd& directions, test::Random& rng) {
  AccelerationConstraint<double> c;
  c.link = link;
  c.frame = frame;
  c.kind = kind;
  c.directions = directions;
  c.acceleration_energy = rng.matrix(directions.cols(), 1, -3.0, 3.0);
  return c;
}

/// The tip link the support scenarios constrain first, and the tool's link.
LinkIndex deepestBranchTip(const Model<double>& model) { return test::constraintScenarios(model, true).front().links.front(); }

class FloatingOracleTest : public ::testing::TestWithParam<PolicyKind> {
 protected:
  /// Solves, checks against the oracle and the expected rank (also rank(AᵀJ)), records the errors.
  test::SolverOutput solveAndCheck(const Model<double>& model, const Problem& p, int expected_rank,
                                   const std::string& category) {
    const Oracle o = test::kktOracle(model, p);
    EXPECT_EQ(o.rank, expected_rank) << "the oracle's rank";
    EXPECT_EQ(referenceRank(constraintJacobian(model, p.q, p.constraints)), expected_rank) << "rank(AᵀJ)";
    const test::SolverOutput out = test::solveWith(GetParam(), model, p);
    EXPECT_EQ(out.rank, expected_rank) << "the solver's rank";
    const int m = constraintRowCount(p.constraints);
    if (expected_rank < m) EXPECT_EQ(out.status, CouplingStatus::Singular);
    const double tol = test::conditionedTolerance(o.condition);
    const test::Errors e = test::checkAgainstOracle(model, p, o, out, tol);
    const std::string key = "floating " + test::policyName(GetParam()) + "/" + category;
    test::recordErrors(key, e, o.condition, false);
    EXPECT_TRUE(out.qdd.allFinite() && out.nu.allFinite() && out.tau_constraint.allFinite());
    return out;
  }
};
INSTANTIATE_TEST_SUITE_P(Policies, FloatingOracleTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

// --- m = 0 -------------------------------------------------------------------------------------------

TEST_P(FloatingOracleTest, NoConstraintsIsAba) {
  double worst = 0.0;
  for (const FloatingCase& c : floatingCases()) {
    SCOPED_TRACE(c.name);
    const Model<double>& model = c.model;
    test::Random rng(4000 + static_cast<std::uint32_t>(model.nv()));
    const auto solver = test::makeSolver(GetParam(), model, 0);
    Workspace<double> ws(model);
    VectorXd qdd(model.nv());
    for (int trial = 0; trial < 5; ++trial) {
      const Problem p = floatingState(model, rng, 5);
      ASSERT_TRUE(test::isOk(solver->compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, {})));
      ASSERT_TRUE(test::isOk(aba(model, ws, p.q, p.qd, p.tau, p.gravity, p.wrenches, qdd)));
      EXPECT_MATRIX_NEAR(solver->jointAccelerations(), qdd, 1e-12);
      worst = std::max(worst, test::relativeError(solver->jointAccelerations(), qdd));
      for (BodyIndex b(0); b < model.dof(); ++b)
        EXPECT_MATRIX_NEAR(solver->workspace().a[b].toVector(), ws.a[b].toVector(), 1e-12) << "body " << b;
      EXPECT_TRUE(solver->tauConstraint().isZero(0.0));
    }
  }
  test::recordError("floating " + test::policyName(GetParam()) + "/m=0 vs aba: qdd", worst);
}

// --- feasible random tasks ---------------------------------------------------------------------------

TEST_P(FloatingOracleTest, RandomFeasibleTasksMatchOracle) {
  int solved = 0;
  for (const FloatingCase& c : floatingCases()) {
    const Model<double>& model = c.model;
    test::Random rng(4100 + static_cast<std::uint32_t>(model.nv()));
    for (const test::Scenario& scenario : floatingScenarios(model)) {
      for (int draw = 0; draw < 4; ++draw) {
        SCOPED_TRACE(c.name + " / " + scenario.name + " / draw " + std::to_string(draw));
        Problem p;
        Oracle o;
        ASSERT_TRUE(floatingFeasibleTask(model, rng, scenario, draw, p, o)) << "no feasible draw";
        ASSERT_LE(test::relativeError(o.residual, VectorXd::Zero(o.residual.size())), 1e-9) << "the oracle misses a row";
        const double tol = test::conditionedTolerance(o.condition);
        const test::SolverOutput out = test::solveWith(GetParam(), model, p);
        EXPECT_EQ(out.rank, constraintRowCount(p.constraints));
        const test::Errors e = test::checkAgainstOracle(model, p, o, out, tol);
        EXPECT_MATRIX_NEAR(out.unmet, VectorXd::Zero(out.unmet.size()), tol);
        EXPECT_MATRIX_NEAR(test::rowResiduals(model, p, out.qdd), VectorXd::Zero(out.unmet.size()), tol);
        const std::string key = "floating " + test::policyName(GetParam()) + "/feasible";
        test::recordErrors(key, e, o.condition, true);
        ++solved;
      }
    }
  }
  EXPECT_GE(solved, 40);
}

// --- singular and infeasible tasks ---------------------------------------------------------------------

TEST_P(FloatingOracleTest, DuplicatedRows) {
  for (const FloatingCase& c : floatingCases()) {
    SCOPED_TRACE(c.name);
    const Model<double>& model = c.model;
    test::Random rng(4200 + static_cast<std::uint32_t>(model.nv()));
    const LinkIndex tip = deepestBranchTip(model);
    for (int trial = 0; trial < 3; ++trial) {
      SCOPED_TRACE("trial " + std::to_string(trial));
      Problem p = floatingState(model, rng, 3);
      AccelerationConstraint<double> set =
          test::randomConstraintSet(rng, tip, 3, test::frameOf(trial), test::kindOf(trial + 1), true);
      set.directions.conservativeResize(6, 4);
      set.directions.col(3) = set.directions.col(0);
      set.acceleration_energy.conservativeResize(4);
      set.acceleration_energy[3] = set.acceleration_energy[0];
      p.constraints = {set};
      {
        SCOPED_TRACE("consistent");
        const test::SolverOutput out = solveAndCheck(model, p, 3, "duplicated rows, consistent");
        EXPECT_MATRIX_NEAR(out.unmet, VectorXd::Zero(4), 1e-9);
        EXPECT_NEAR(out.nu[0], out.nu[3], 1e-9 * std::max(1.0, std::abs(out.nu[0])));  // minimum norm splits ν
      }
      {
        SCOPED_TRACE("inconsistent");
        p.constraints[0].acceleration_energy[3] += 2.0;
        const test::SolverOutput out = solveAndCheck(model, p, 3, "duplicated rows, infeasible");
        EXPECT_NEAR(out.unmet[0], 1.0, 1e-9);  // met half way between the two b
        EXPECT_NEAR(out.unmet[3], -1.0, 1e-9);
        EXPECT_MATRIX_NEAR(out.unmet.segment(1, 2), VectorXd::Zero(2), 1e-9);
      }
    }
  }
}

TEST_P(FloatingOracleTest, SameAngularRowInTwoFrames) {
  for (const FloatingCase& c : floatingCases()) {
    SCOPED_TRACE(c.name);
    const Model<double>& model = c.model;
    test::Random rng(4300 + static_cast<std::uint32_t>(model.nv()));
    const LinkIndex tip = deepestBranchTip(model);
    Problem p = floatingState(model, rng, 3);
    Workspace<double> ws(model);
    ASSERT_TRUE(test::isOk(forwardKinematics(model, ws, p.q)));
    const Eigen::Matrix3d r_base_link = linkPose(model, ws, tip).rotation();
    AccelerationConstraint<double> in_link =
        test::randomConstraintSet(rng, tip, 2, ReferenceFrame::Link, AccelerationKind::Spatial, true);
    in_link.directions.col(0) << 0, 0, 0, Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    AccelerationConstraint<double> in_base =
        test::randomConstraintSet(rng, tip, 1, ReferenceFrame::Base, AccelerationKind::Classical, false);
    in_base.directions.col(0) << 0, 0, 0, r_base_link * in_link.directions.col(0).tail<3>();
    in_base.acceleration_energy[0] = in_link.acceleration_energy[0];
    p.constraints = {in_link, in_base};
    const test::SolverOutput out = solveAndCheck(model, p, 2, "same row in two frames");
    EXPECT_MATRIX_NEAR(out.unmet, VectorXd::Zero(3), 1e-9);
  }
}

// The root link "world" is rigid with the world: its rows are lost (unmet = −b, ν = 0).
TEST_P(FloatingOracleTest, RowsOnTheWorldLinkAreLost) {
  for (const FloatingCase& c : floatingCases()) {
    SCOPED_TRACE(c.name);
    const Model<double>& model = c.model;
    ASSERT_EQ(model.linkName(model.rootLink()), "world");
    test::Random rng(4400 + static_cast<std::uint32_t>(model.nv()));
    Problem p = floatingState(model, rng, 3);
    p.constraints = {test::randomConstraintSet(rng, model.rootLink(), 2, ReferenceFrame::Link, AccelerationKind::Spatial, false),
                     test::randomConstraintSet(rng, deepestBranchTip(model), 3, ReferenceFrame::BaseAligned,
                                               AccelerationKind::Classical, true)};
    const test::SolverOutput out = solveAndCheck(model, p, 3, "rows on the world link");
    EXPECT_NEAR(out.unmet[0], -p.constraints[0].acceleration_energy[0], 1e-12);
    EXPECT_NEAR(out.unmet[1], -p.constraints[0].acceleration_energy[1], 1e-12);
    EXPECT_MATRIX_NEAR(out.nu.head(2), VectorXd::Zero(2), 1e-12);
    EXPECT_MATRIX_NEAR(out.unmet.tail(3), VectorXd::Zero(3), 1e-9);
  }
}

// A tool and the link it is fixed to are one rigid body: 6 + 6 rows have rank 6 (the free-flyer alone
// moves any link in all six directions), and with independent b they are infeasible.
TEST_P(FloatingOracleTest, ALinkAndItsToolConstrainedTwice) {
  for (int which : {0, 1, 2}) {
    const FloatingCase& c = floatingCases()[static_cast<std::size_t>(which)];
    SCOPED_TRACE(c.name);
    const Model<double>& model = c.model;
    test::Random rng(4500 + static_cast<std::uint32_t>(model.nv()));
    const LinkIndex tool = model.linkIndex("tool_1");
    const LinkIndex holder = model.parentLink(tool);
    for (int trial = 0; trial < 3; ++trial) {
      Problem p = floatingState(model, rng, 2);
      p.constraints = {test::randomConstraintSet(rng, tool, 6, test::frameOf(trial), test::kindOf(trial), true),
                       test::randomConstraintSet(rng, holder, 6, test::frameOf(trial + 1), test::kindOf(trial + 3), false)};
      solveAndCheck(model, p, 6, "link and tool, 6 + 6 rows");
    }
  }
}

// More rows than joints: a free-flyer carrying a chain of three revolute or prismatic joints (nv = 9),
// six rows on link_1 and six on link_3: rank 6 (link_1's six directions) + 2 (joints 2 and 3 move
// link_3 relative to link_1) = 8 of 12.
TEST_P(FloatingOracleTest, MoreRowsThanJoints) {
  const Model<double> model = withRootJoint(randomMultiDofTree(3, 315, 0.3, false, false, 0.0), RootJoint::FreeFlyer);
  ASSERT_EQ(model.nv(), 9);
  test::Random rng(4600);
  for (int trial = 0; trial < 6; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p = floatingState(model, rng, 2);
    p.constraints = {test::randomConstraintSet(rng, model.linkIndex("link_3"), 6, test::frameOf(trial), test::kindOf(trial),
                                               trial % 2 == 0),
                     test::randomConstraintSet(rng, model.linkIndex("link_1"), 6, test::frameOf(trial + 1),
                                               test::kindOf(trial + 2), true)};
    solveAndCheck(model, p, 8, "more rows than joints (12 on 9)");
  }
}


struct RankCase {
  const Model<double>* model;
  VectorXd q, qd, tau;
  AccelerationConstraints<double> sets;
};

/// Small floating-base models: 1 to 4 links on a free-flyer or a planar base, some with a spherical
/// (and planar) joint, chains and trees.
const std::vector<Model<double>>& smallFloatingModels() {
  static const std::vector<Model<double>> all = [] {
    std::vector<Model<double>> models;
    for (int i = 0; i < 12; ++i) {
      const int links = 1 + i % 4;
      const RootJoint root = i % 3 == 2 ? RootJoint::Planar : RootJoint::FreeFlyer;
      models.push_back(withRootJoint(randomMultiDofTree(links, 900u + static_cast<std::uint32_t>(i), 0.2, i % 2 == 1, i % 4 == 3),
                                     root));
    }
    return models;
  }();
  return all;
}

LinkIndex randomMovingLink(const Model<double>& model, test::Random& rng) {
  for (;;) {
    const LinkIndex l(1 + static_cast<int>(rng.uniform(0.0, 1.0) * (model.linkCount() - 1)) % (model.linkCount() - 1));
    if (model.bodyOfLink(l) != kRootBody) return l;
  }
}

/// Case `index`: generic rows on one or two links (0), an exactly dependent row (1), three full sets
/// (2: more rows than joints), rows on the world link with others (3), a tool and its link (4),
/// linear rows only on several links (5); frames and kinds cycle.
RankCase makeRankCase(int index) {
  const auto& models = smallFloatingModels();
  const Model<double>& model = models[static_cast<std::size_t>(index) % models.size()];
  test::Random rng(5000u + static_cast<std::uint32_t>(index));
  RankCase c{&model, randomConfiguration(model, rng.engine()), rng.matrix(model.nv(), 1), rng.matrix(model.nv(), 1), {}};
  const int kind = (index / static_cast<int>(models.size())) % 6;
  const ReferenceFrame frame = test::frameOf(index);
  const AccelerationKind acc = test::kindOf(index + 1);
  auto add = [&](LinkIndex link, const MatrixXd& directions) {
    c.sets.push_back(constraintSet(link, frame, acc, directions, rng));
  };
  switch (kind) {
    case 0:
      add(randomMovingLink(model, rng), rng.matrix(6, 1 + index % 8));
      if (index % 2) add(randomMovingLink(model, rng), rng.matrix(6, 1 + index % 4));
      break;
    case 1: {
      MatrixXd a = rng.matrix(6, 4);
      a.col(3) = 0.5 * a.col(0) - 2.0 * a.col(1);
      add(randomMovingLink(model, rng), a);
      break;
    }
    case 2:
      for (int k = 0; k < 3; ++k) add(randomMovingLink(model, rng), rng.matrix(6, 6));
      break;
    case 3:
      add(model.rootLink(), rng.matrix(6, 2));
      add(randomMovingLink(model, rng), rng.matrix(6, 1 + index % 6));
      break;
    case 4: {
      const LinkIndex tool = model.linkIndex("tool_1");
      add(tool, rng.matrix(6, 6));
      add(model.parentLink(tool), rng.matrix(6, 1 + index % 6));
      break;
    }
    default:
      for (int k = 0; k < 3; ++k) {
        MatrixXd a = MatrixXd::Zero(6, 3);
        a.topRows(3) = rng.matrix(3, 3);
        add(randomMovingLink(model, rng), a);
      }
      break;
  }
  return c;
}

// Case 143 of the rank set below: a planar base carrying a tree (spherical joint_2, planar joint_4),
// three random linear rows in base-aligned axes on each of link_1, link_2 and link_3: rank 6 of 9,
// infeasible. The first set's rows have rank 2 and see only the base's three bodies: the rank-one
// stream meets an exactly singular leading block. The oracle, rank(AᵀJ), Svd and Rrqr say 6.
// LdltRankOne (found by this test): rank 5, q̈ 0.78 away from the oracle (relative), |unmet| 3.79
// against the least-squares 3.23 — its rankUpdate lets a rounding-level remainder (2.9e-14, above
// its cut count·ε·|w| = 3.3e-15) of the base's first body absorb the rest of that body's term into
// an empty pivot column, dropping a kept direction (a false "lost", which ldlt_rank_one.hpp and
// docs/singularity.md say never happens).
TEST_P(FloatingOracleTest, LinearRowsOnlyThePlanarBaseMoves) {
  const RankCase c = makeRankCase(143);
  const Model<double>& model = *c.model;
  ASSERT_EQ(model.joint(model.jointIndex("root_joint")).type, JointType::Planar);
  // link_1's origin lies on joint_1's axis: its linear rows see only the planar base (x, y, θ), and
  // have rank 2 (a planar base cannot move it along z).
  ASSERT_EQ(model.linkName(c.sets[0].link), "link_1");
  const MatrixXd jc = constraintJacobian(model, c.q, c.sets);
  EXPECT_LT(jc.topRows(3).rightCols(model.nv() - 3).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(referenceRank(jc.topRows(3)), 2);
  Problem p;
  p.q = c.q;
  p.qd = c.qd;
  p.tau = c.tau;
  p.constraints = c.sets;
  solveAndCheck(model, p, 6, "linear rows only the planar base moves");
}

template <typename Policy>
void rankAgreement(PolicyKind kind, int count) {
  int cases = 0, grey = 0, agree = 0, higher = 0, lower = 0, deficient = 0, by_joint_mismatch = 0;
  for (int i = 0; i < count; ++i) {
    const RankCase c = makeRankCase(i);
    const Model<double>& model = *c.model;
    const int truth = referenceRank(constraintJacobian(model, c.q, c.sets));
    ++cases;
    if (truth < 0) {
      ++grey;
      continue;
    }
    const int m = constraintRowCount(c.sets);
    deficient += truth < m ? 1 : 0;
    HybridDynamics<double, Policy> solver(model, m);
    EXPECT_TRUE(test::isOk(solver.compute(c.q, c.qd, c.tau, test::standardGravity(), {}, c.sets))) << "case " << i;
    const int rank = solver.policy().rank();
    agree += rank == truth ? 1 : 0;
    higher += rank > truth ? 1 : 0;
    lower += rank < truth ? 1 : 0;
    // Every policy: never a kept direction reported lost; Svd and Rrqr: exactly the rank.
    if (rank < truth || (rank > truth && kind != PolicyKind::LdltRankOne))
      ADD_FAILURE() << test::policyName(kind) << " case " << i << ": rank " << rank << ", rank(AᵀJ) " << truth << " of " << m;
    const SingularityReport<double> report = singularityReport(solver, c.sets);
    EXPECT_EQ(report.rank, rank) << "case " << i;
    ASSERT_EQ(static_cast<int>(report.rank_by_joint.size()), model.movableJointCount()) << "case " << i;
    // The root joint's subtree holds every row: its rank is the task's.
    if (report.rank_by_joint.front() != truth) {
      ++by_joint_mismatch;
      ADD_FAILURE() << "case " << i << ": rank_by_joint[root_joint] = " << report.rank_by_joint.front()
                    << ", rank(AᵀJ) = " << truth;
    }
    for (int r : report.rank_by_joint) EXPECT_LE(r, report.rank_by_joint.front()) << "case " << i;
  }
  std::printf("[ rank ] floating %-12s %d cases, %d grey, %d rank deficient, %d agree, %d too high, %d too low, "
              "%d rank_by_joint[root] mismatches\n",
              test::policyName(kind).c_str(), cases, grey, deficient, agree, higher, lower, by_joint_mismatch);
  EXPECT_GE(cases - grey, 500);
  EXPECT_GE(deficient, 150) << "too few singular cases to say anything";
  EXPECT_EQ(lower, 0);
  if (kind == PolicyKind::LdltRankOne) EXPECT_LE(higher, (cases - grey) / 20);
}

constexpr int kRankCases = 600;

TEST(FloatingRankAgreement, Svd) { rankAgreement<Svd<double>>(PolicyKind::Svd, kRankCases); }
TEST(FloatingRankAgreement, Rrqr) { rankAgreement<Rrqr<double>>(PolicyKind::Rrqr, kRankCases); }
TEST(FloatingRankAgreement, LdltRankOne) { rankAgreement<LdltRankOne<double>>(PolicyKind::LdltRankOne, kRankCases); }

// --- no allocation -------------------------------------------------------------------------------------

/// Warm-up, then compute() under the guard: the allocations of the second call.
std::size_t allocationsOfCompute(test::AnySolver& solver, const Problem& p) {
  EXPECT_TRUE(test::isOk(solver.compute(p)));
  test::NoAllocationGuard guard;
  const Status status = solver.compute(p);
  const std::size_t allocations = guard.stop();
  EXPECT_TRUE(test::isOk(status));
  return allocations;
}

TEST_P(FloatingOracleTest, ComputeAllocatesNothing) {
  for (int which : {1, 2, 3}) {
    const FloatingCase& c = floatingCases()[static_cast<std::size_t>(which)];
    SCOPED_TRACE(c.name);
    const Model<double>& model = c.model;
    test::Random rng(4700 + static_cast<std::uint32_t>(which));
    {
      const Problem p = floatingState(model, rng, 6);
      const auto solver = test::makeSolver(GetParam(), model, 0);
      EXPECT_EQ(allocationsOfCompute(*solver, p), 0u) << "m = 0";
    }
    for (const test::Scenario& scenario : floatingScenarios(model)) {
      SCOPED_TRACE(scenario.name);
      Problem p;
      Oracle o;
      ASSERT_TRUE(floatingFeasibleTask(model, rng, scenario, 0, p, o));
      const auto solver = test::makeSolver(GetParam(), model, constraintRowCount(p.constraints));
      EXPECT_EQ(allocationsOfCompute(*solver, p), 0u);
      // Another instant of the same size: q moved along the manifold, other b.
      Problem other = p;
      other.q = integrate(model, p.q, p.qd, 0.1);
      for (auto& set : other.constraints) set.acceleration_energy.array() += 1.0;
      test::NoAllocationGuard guard;
      const Status status = solver->compute(other);
      EXPECT_EQ(guard.stop(), 0u);
      EXPECT_TRUE(test::isOk(status));
      // A rejected call (non-unit quaternion) allocates nothing either.
      Problem bad = p;
      const int at = model.joint(model.jointIndex("root_joint")).type == JointType::Floating ? 3 : -1;
      if (at >= 0) {
        bad.q.segment<4>(at) *= 1.01;
        test::NoAllocationGuard bad_guard;
        const Status rejected = solver->compute(bad);
        EXPECT_EQ(bad_guard.stop(), 0u);
        EXPECT_TRUE(test::failedWith(rejected, InputError::NonUnitQuaternion, -2, at));
      }
    }
    // A singular task (duplicated row: the projected solve).
    Problem d = floatingState(model, rng, 3);
    AccelerationConstraint<double> dup =
        test::randomConstraintSet(rng, deepestBranchTip(model), 3, ReferenceFrame::Link, AccelerationKind::Classical, true);
    dup.directions.col(2) = dup.directions.col(0);
    d.constraints = {dup, test::randomConstraintSet(rng, model.rootLink(), 1, ReferenceFrame::Base, AccelerationKind::Spatial, false)};
    const auto solver = test::makeSolver(GetParam(), model, 4);
    EXPECT_EQ(allocationsOfCompute(*solver, d), 0u) << "singular";
    EXPECT_EQ(solver->rank(), 2);
    EXPECT_EQ(solver->status(), CouplingStatus::Singular);
  }
}

// --- bad input -----------------------------------------------------------------------------------------

TEST_P(FloatingOracleTest, BadConfigurationIsRejected) {
  const Model<double>& model = floatingCases()[2].model;  // free-flyer, spherical joint_2
  const int nq = model.nq(), nv = model.nv();
  ASSERT_EQ(nq, nv + 2);
  test::Random rng(4800);
  Problem p = floatingState(model, rng, 2);
  p.constraints = {test::randomConstraintSet(rng, deepestBranchTip(model), 3, ReferenceFrame::Link,
                                             AccelerationKind::Spatial, true)};
  const auto solver = test::makeSolver(GetParam(), model, 3);
  ASSERT_TRUE(test::isOk(solver->compute(p)));
  const VectorXd qdd_unit = solver->jointAccelerations();
  // q sized like q̇, τ sized like q.
  Status s = solver->compute(p.q.head(nv), p.qd, p.tau, p.gravity, p.wrenches, p.constraints);
  EXPECT_TRUE(test::failedWith(s, InputError::ConfigurationSize));
  EXPECT_EQ(s.expected, nq);
  EXPECT_EQ(s.actual, nv);
  const VectorXd tau_long = VectorXd::Zero(nq);
  s = solver->compute(p.q, p.qd, tau_long, p.gravity, p.wrenches, p.constraints);
  EXPECT_TRUE(test::failedWith(s, InputError::TorqueSize));
  EXPECT_EQ(s.expected, nv);
  s = solver->compute(p.q, tau_long, p.tau, p.gravity, p.wrenches, p.constraints);
  EXPECT_TRUE(test::failedWith(s, InputError::VelocitySize));
  // Non-unit quaternions: the free-flyer's (qw at 3) and the spherical joint's.
  const int ball = model.configurationIndexOfJoint(model.jointIndex("joint_2"));
  for (int at : {3, ball}) {
    Problem bad = p;
    bad.q.segment<4>(at) *= 1.0 + 1e-5;
    EXPECT_TRUE(test::failedWith(solver->compute(bad), InputError::NonUnitQuaternion, -2, at)) << "at " << at;
    EXPECT_EQ(solver->info().error, InputError::NonUnitQuaternion);
  }
  // Within kQuaternionNormTolerance it is normalised: the result of the unit quaternion.
  Problem near = p;
  near.q.segment<4>(3) *= 1.0 - 0.5 * kQuaternionNormTolerance;
  near.q.segment<4>(ball) *= 1.0 + 0.5 * kQuaternionNormTolerance;
  ASSERT_TRUE(test::isOk(solver->compute(near)));
  EXPECT_MATRIX_NEAR(solver->jointAccelerations(), qdd_unit, 1e-11);
}

}  // namespace
}  // namespace vereshchagin
