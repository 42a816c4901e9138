// HybridDynamics against the dense KKT oracle on random chains and trees (revolute, prismatic and
// fixed joints, rotor inertias, external wrenches in all frames), for every policy:
//  - m = 0 is exactly ABA;
//  - feasible random tasks on the tip, on a tool rigidly attached to it, on intermediate links and on
//    several links at once (trees: on different branches), all three frames, spatial and classical
//    rows: Aᵀa = b, and q̈, ν, tauConstraint, every link acceleration, L and unmet equal the oracle;
//  - the coupling matrix is the rank-one stream Σ w wᵀ / D the policy was fed;
//  - the three policies agree with each other;
//  - the solver leaves the true body accelerations in its workspace, as forward kinematics of q̈ does.
//
// Tolerances: results of a task are compared relative to max(1, |value|) with
// tol = 1e-10 · max(1, cond(L̃)) (L̃ the unit-scaled L; tasks are drawn with cond(L̃) ≤ 1e8). Worst
// errors seen (Eigen 3.4, g++ 12 -O2; printed by the program at exit), with cond(L̃) up to 1e6:
//   chains  q̈/ν/tauConstraint: Svd 9e-13, LdltRankOne 9e-13, Rrqr 3.6e-11; unmet ≤ 3.8e-11
//   trees   q̈/ν/tauConstraint: Svd 1e-11, LdltRankOne 1e-11, Rrqr 2.3e-11; unmet ≤ 5.1e-10
//   L 2.2e-14; policies against each other 1.4e-12; m = 0 against aba: 0 (bit-identical).

#include <string>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

using test::Oracle;
using test::PolicyKind;
using test::Problem;

class OracleTest : public ::testing::TestWithParam<PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, OracleTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

TEST_P(OracleTest, NoConstraintsIsAba) {
  std::vector<test::RobotCase> robots = test::randomChains();
  for (const auto& t : test::randomTrees()) robots.push_back(t);
  double worst_qdd = 0.0, worst_acc = 0.0;
  for (const auto& robot : robots) {
    SCOPED_TRACE(robot.name);
    const Model<double> model = randomModel<double>(robot.options, robot.seed);
    test::Random rng(robot.seed + 1000);
    const auto solver_ptr = test::makeSolver(GetParam(), model, 0);
    test::AnySolver& solver = *solver_ptr;
    Workspace<double> ws(model);
    Eigen::VectorXd qdd(model.dof());
    for (int trial = 0; trial < 5; ++trial) {
      const Problem p = test::randomState(model, rng, 5);
      ASSERT_TRUE(test::isOk(solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, {})));
      EXPECT_TRUE(test::isOk(aba(model, ws, p.q, p.qd, p.tau, p.gravity, p.wrenches, qdd)));
      EXPECT_MATRIX_NEAR(solver.jointAccelerations(), qdd, 1e-12);
      worst_qdd = std::max(worst_qdd, test::relativeError(solver.jointAccelerations(), qdd));
      for (LinkIndex l(0); l < model.linkCount(); ++l) {
        const BodyIndex b = model.bodyOfLink(l);
        const Motion<double> expected =
            b == kRootBody ? Motion<double>() : Transform<double>(model.linkPlacement(l)).applyInverse(ws.a[b]);
        const Motion<double> actual = solver.linkAcceleration(l, ReferenceFrame::Link, AccelerationKind::Spatial);
        EXPECT_MATRIX_NEAR(actual.toVector(), expected.toVector(), 1e-12) << model.linkName(l);
        worst_acc = std::max(worst_acc, test::relativeError(actual.toVector(), expected.toVector()));
      }
      EXPECT_TRUE(solver.tauConstraint().isZero(0.0));
      EXPECT_EQ(solver.constraintForces().size(), 0);
    }
  }
  test::recordError(test::policyName(GetParam()) + "/m=0 vs aba: qdd", worst_qdd);
  test::recordError(test::policyName(GetParam()) + "/m=0 vs aba: link accelerations", worst_acc);
}

/// Runs every scenario of every robot with `draws` random tasks each and compares with the oracle.
void runRandomTasks(PolicyKind policy, const std::vector<test::RobotCase>& robots, bool tree,
                    const std::string& category, int draws) {
  int solved = 0;
  for (const auto& robot : robots) {
    const Model<double> model = randomModel<double>(robot.options, robot.seed);
    test::Random rng(robot.seed + 2000);
    for (const auto& scenario : test::constraintScenarios(model, tree)) {
      for (int draw = 0; draw < draws; ++draw) {
        SCOPED_TRACE(robot.name + " / " + scenario.name + " / draw " + std::to_string(draw));
        Problem p;
        Oracle o;
        ASSERT_TRUE(test::randomFeasibleTask(model, rng, scenario, draw, p, o)) << "no feasible draw";
        // The oracle meets every row: the task is feasible.
        ASSERT_LE(test::relativeError(o.residual, Eigen::VectorXd::Zero(o.residual.size())), 1e-9);
        const double tol = test::conditionedTolerance(o.condition);
        const test::SolverOutput out = test::solveWith(policy, model, p);
        EXPECT_EQ(out.rank, constraintRowCount(p.constraints));
        const test::Errors e = test::checkAgainstOracle(model, p, o, out, tol);
        // Feasible: Aᵀ a = b, by the solver's own unmet() and recomputed from forward kinematics.
        EXPECT_MATRIX_NEAR(out.unmet, Eigen::VectorXd::Zero(out.unmet.size()), tol);
        EXPECT_MATRIX_NEAR(test::rowResiduals(model, p, out.qdd), Eigen::VectorXd::Zero(out.unmet.size()), tol);
        const std::string key = test::policyName(policy) + "/" + category;
        test::recordErrors(key, e, o.condition, true);
        ++solved;
      }
    }
  }
  EXPECT_GT(solved, 0);
}

TEST_P(OracleTest, RandomChainsMatchOracle) { runRandomTasks(GetParam(), test::randomChains(), false, "chains", 6); }

TEST_P(OracleTest, RandomTreesMatchOracle) { runRandomTasks(GetParam(), test::randomTrees(), true, "trees", 6); }

// workspace().a holds the true body accelerations of the solve: forward kinematics of (q, q̇, q̈).
TEST_P(OracleTest, WorkspaceHoldsTheBodyAccelerations) {
  for (bool tree : {false, true}) {
    const auto robot = tree ? test::randomTrees()[1] : test::randomChains()[2];
    const Model<double> model = randomModel<double>(robot.options, robot.seed);
    test::Random rng(robot.seed + 2500);
    Problem p;
    Oracle o;
    ASSERT_TRUE(test::randomFeasibleTask(model, rng, test::constraintScenarios(model, tree)[1], 0, p, o));
    const auto solver = test::makeSolver(GetParam(), model, constraintRowCount(p.constraints));
    ASSERT_TRUE(test::isOk(solver->compute(p)));
    Workspace<double> ws(model);
    ASSERT_TRUE(test::isOk(forwardKinematics(model, ws, p.q, p.qd, solver->jointAccelerations())));
    for (BodyIndex b(0); b < model.dof(); ++b)
      EXPECT_MATRIX_NEAR(solver->workspace().a[b].toVector(), ws.a[b].toVector(), 1e-11) << "body " << b;
  }
}

// couplingMatrix() (the policy's reconstruct, user order) is the stream Σ_i w_i w_iᵀ / D_i it was fed
// (internal order), and equals AᵀJ M⁻¹ JᵀA with J in each set's frame.
TEST_P(OracleTest, CouplingMatrixIsTheRankOneStream) {
  const auto robot = test::randomTrees()[1];
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  test::Random rng(77);
  const auto scenarios = test::constraintScenarios(model, true);
  Problem p;
  Oracle o;
  ASSERT_TRUE(test::randomFeasibleTask(model, rng, scenarios[1], 0, p, o));
  const int m = constraintRowCount(p.constraints);
  const auto solver = test::makeSolver(GetParam(), model, m);
  ASSERT_TRUE(test::isOk(solver->compute(p)));
  const Eigen::MatrixXd& w = solver->couplingTerms();
  const Eigen::VectorXd& d = solver->jointArticulatedInertias();
  const Eigen::MatrixXd internal = w * d.cwiseInverse().asDiagonal() * w.transpose();
  Eigen::MatrixXd user(m, m);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) user(solver->internalToUserColumn(a), solver->internalToUserColumn(b)) = internal(a, b);
  EXPECT_MATRIX_NEAR(solver->couplingMatrix(), user, 1e-12);
  EXPECT_MATRIX_NEAR(solver->couplingMatrix(), o.coupling, 1e-10);
  // D_i = 1 / (M[i:, i:]⁻¹)_00 for a chain; for a tree use the subtree: D_i is the articulated inertia of
  // joint i, which ABA also computes.
  Workspace<double> ws(model);
  Eigen::VectorXd qdd(model.dof());
  EXPECT_TRUE(test::isOk(aba(model, ws, p.q, p.qd, p.tau, p.gravity, p.wrenches, qdd)));
  EXPECT_MATRIX_NEAR(d, ws.d, 1e-12);
}

// Every feasible task: the three policies give the same q̈ and tauConstraint (and ν: L is full rank).
TEST(PoliciesAgree, OnFeasibleRandomTasks) {
  double worst = 0.0, worst_cond = 1.0;
  for (bool tree : {false, true}) {
    for (const auto& robot : tree ? test::randomTrees() : test::randomChains()) {
      const Model<double> model = randomModel<double>(robot.options, robot.seed);
      test::Random rng(robot.seed + 3000);
      for (const auto& scenario : test::constraintScenarios(model, tree)) {
        SCOPED_TRACE(robot.name + " / " + scenario.name);
        Problem p;
        Oracle o;
        ASSERT_TRUE(test::randomFeasibleTask(model, rng, scenario, 1, p, o));
        const double tol = test::conditionedTolerance(o.condition);
        const test::SolverOutput out[3] = {test::solveWith(PolicyKind::Svd, model, p),
                                           test::solveWith(PolicyKind::LdltRankOne, model, p),
                                           test::solveWith(PolicyKind::Rrqr, model, p)};
        for (int k = 1; k < 3; ++k) {
          SCOPED_TRACE(test::policyName(test::allPolicies()[k]) + " vs Svd");
          EXPECT_MATRIX_NEAR(out[k].qdd, out[0].qdd, tol);
          EXPECT_MATRIX_NEAR(out[k].tau_constraint, out[0].tau_constraint, tol);
          EXPECT_MATRIX_NEAR(out[k].nu, out[0].nu, tol);
          worst = std::max({worst, test::relativeError(out[k].qdd, out[0].qdd),
                            test::relativeError(out[k].tau_constraint, out[0].tau_constraint)});
          worst_cond = std::max(worst_cond, o.condition);
        }
      }
    }
  }
  test::recordError("policies agree (qdd, tau_constraint)", worst, worst_cond);
}

}  // namespace
}  // namespace vereshchagin
