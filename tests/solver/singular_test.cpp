// Exactly singular and infeasible tasks, every policy: the minimum-norm least-squares answer of the
// KKT oracle is the reference for q̈, ν and tauConstraint (what the robot can do it does, lost rows
// are dropped, ν has no component in null(L)).
//  - KUKA LWR at q = 0 (stretched) with six identity constraints at link_7: rank 3, the lost rows are
//    linear y, linear z and angular x (in root axes), consistent (q̇ = τ = 0) and infeasible (q̇, τ ≠ 0);
//  - duplicated directions (in one set, and the same physical row written in two frames);
//  - more constraint rows than joints; constraints on a link fixed to the root; all-zero columns.
// Worst errors against the oracle seen, all policies: q̈, ν, tauConstraint ≤ 5.9e-14 (KUKA q = 0:
// 5.7e-14), unmet ≤ 3.7e-13.

#include <string>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

using test::Oracle;
using test::PolicyKind;
using test::Problem;

class SingularTest : public ::testing::TestWithParam<PolicyKind> {
 protected:
  /// Solves, checks against the oracle and the expected rank, records the errors; returns the output.
  test::SolverOutput solveAndCheck(const Model<double>& model, const Problem& p, int expected_rank,
                                   const std::string& category, double base_tol = 1e-10) {
    const Oracle o = test::kktOracle(model, p);
    EXPECT_EQ(o.rank, expected_rank) << "the oracle's rank";
    const test::SolverOutput out = test::solveWith(GetParam(), model, p);
    EXPECT_EQ(out.rank, expected_rank);
    const int m = constraintRowCount(p.constraints);
    EXPECT_EQ(out.status, expected_rank < m ? CouplingStatus::Singular : CouplingStatus::FullRank);
    const double tol = test::conditionedTolerance(o.condition, base_tol);
    const test::Errors e = test::checkAgainstOracle(model, p, o, out, tol);
    const std::string key = test::policyName(GetParam()) + "/" + category;
    test::recordErrors(key, e, o.condition, false);
    EXPECT_TRUE(out.qdd.allFinite() && out.nu.allFinite() && out.tau_constraint.allFinite());
    return out;
  }
};
INSTANTIATE_TEST_SUITE_P(Policies, SingularTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

AccelerationConstraint<double> identityConstraints(LinkIndex link, ReferenceFrame frame, AccelerationKind kind) {
  AccelerationConstraint<double> set;
  set.link = link;
  set.frame = frame;
  set.kind = kind;
  set.directions = Matrix6X<double>::Identity(6, 6);
  set.acceleration_energy = VectorX<double>::Zero(6);
  return set;
}

TEST_P(SingularTest, KukaStretchedWithSixIdentityConstraintsHasRankThree) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  ASSERT_EQ(model.dof(), 7);
  const LinkIndex tip = model.linkIndex("link_7");
  test::Random rng(5);
  for (ReferenceFrame frame : {ReferenceFrame::BaseAligned, ReferenceFrame::Link}) {
    for (AccelerationKind kind : {AccelerationKind::Spatial, AccelerationKind::Classical}) {
      for (bool moving : {false, true}) {
        SCOPED_TRACE(std::string(referenceFrameName(frame)) + (kind == AccelerationKind::Spatial ? " spatial" : " classical") +
                     (moving ? " q̇, τ ≠ 0 (infeasible)" : " at rest"));
        Problem p;
        p.q = Eigen::VectorXd::Zero(7);
        p.qd = moving ? Eigen::VectorXd(rng.matrix(7, 1, -1.0, 1.0)) : Eigen::VectorXd::Zero(7);
        p.tau = moving ? Eigen::VectorXd(rng.matrix(7, 1, -5.0, 5.0)) : Eigen::VectorXd::Zero(7);
        p.constraints.push_back(identityConstraints(tip, frame, kind));
        const test::SolverOutput out = solveAndCheck(model, p, 3, "KUKA q=0 six rows");
        if (!moving) {
          // Nothing moves and nothing is needed: all exactly representable as zero.
          EXPECT_MATRIX_NEAR(out.qdd, Eigen::VectorXd::Zero(7), 1e-12);
          EXPECT_MATRIX_NEAR(out.nu, Eigen::VectorXd::Zero(6), 1e-12);
        } else {
          // The rows no q̈ can change are unmet; the achievable ones (linear x, angular y, z) are met.
          EXPECT_NEAR(out.unmet[0], 0.0, 1e-10);
          EXPECT_NEAR(out.unmet[4], 0.0, 1e-10);
          EXPECT_NEAR(out.unmet[5], 0.0, 1e-10);
          EXPECT_GT(out.unmet.segment(1, 3).norm(), 1e-3);
        }
        // The lost combinations are e_vy, e_vz, e_wx (root axes = link_7 axes at q = 0).
        const auto solver = test::makeSolver(GetParam(), model, 6);
        ASSERT_TRUE(test::isOk(solver->compute(p)));
        const Eigen::MatrixXd lost = solver->lostCombinations();
        ASSERT_EQ(lost.cols(), 3);
        Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 3);
        expected(1, 0) = expected(2, 1) = expected(3, 2) = 1.0;
        // Same subspace: the projector onto it.
        EXPECT_MATRIX_NEAR(lost * lost.transpose(), expected * expected.transpose(), 1e-7);
      }
    }
  }
}

TEST_P(SingularTest, DuplicatedDirections) {
  const auto robot = test::randomChains()[1];  // chain8
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  const LinkIndex tip = model.linkIndex("tool_1");
  test::Random rng(31);
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p = test::randomState(model, rng, 3);
    AccelerationConstraint<double> set =
        test::randomConstraintSet(rng, tip, 3, test::frameOf(trial), test::kindOf(trial), true);
    // Row 3 = row 0 again.
    set.directions.conservativeResize(6, 4);
    set.directions.col(3) = set.directions.col(0);
    set.acceleration_energy.conservativeResize(4);
    set.acceleration_energy[3] = set.acceleration_energy[0];
    p.constraints = {set};
    {
      SCOPED_TRACE("consistent b");
      const test::SolverOutput out = solveAndCheck(model, p, 3, "duplicated rows, consistent");
      EXPECT_MATRIX_NEAR(out.unmet, Eigen::VectorXd::Zero(4), 1e-9);
      EXPECT_NEAR(out.nu[0], out.nu[3], 1e-9 * std::max(1.0, std::abs(out.nu[0])));  // minimum norm splits ν
    }
    {
      SCOPED_TRACE("inconsistent b");
      p.constraints[0].acceleration_energy[3] += 2.0;
      const test::SolverOutput out = solveAndCheck(model, p, 3, "duplicated rows, infeasible");
      // Least squares in the rows as written: the row is met half way between the two b.
      EXPECT_NEAR(out.unmet[0], 1.0, 1e-9);
      EXPECT_NEAR(out.unmet[3], -1.0, 1e-9);
      EXPECT_MATRIX_NEAR(out.unmet.segment(1, 2), Eigen::VectorXd::Zero(2), 1e-9);
    }
  }
  // The same angular row written twice, in the link frame and in base axes (spatial = classical for
  // angular rows), on different sets.
  Problem p = test::randomState(model, rng, 3);
  Workspace<double> ws(model);
  EXPECT_TRUE(test::isOk(forwardKinematics(model, ws, p.q)));
  const Eigen::Matrix3d r_base_link = linkPose(model, ws, tip).rotation();
  AccelerationConstraint<double> in_link = test::randomConstraintSet(rng, tip, 2, ReferenceFrame::Link,
                                                                     AccelerationKind::Spatial, true);
  in_link.directions.col(0) << 0, 0, 0, Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  AccelerationConstraint<double> in_base = test::randomConstraintSet(rng, tip, 1, ReferenceFrame::Base,
                                                                     AccelerationKind::Classical, false);
  in_base.directions.col(0) << 0, 0, 0, r_base_link * in_link.directions.col(0).tail<3>();
  in_base.acceleration_energy[0] = in_link.acceleration_energy[0];
  p.constraints = {in_link, in_base};
  const test::SolverOutput out = solveAndCheck(model, p, 2, "duplicated rows across frames");
  EXPECT_MATRIX_NEAR(out.unmet, Eigen::VectorXd::Zero(3), 1e-9);
}

TEST_P(SingularTest, MoreConstraintRowsThanJoints) {
  RandomModelOptions o;
  o.links = 3;
  o.fixed_fraction = 0.0;
  o.prismatic_fraction = 0.3;
  o.rotor_inertia_fraction = 0.5;
  o.tool_frames = 1;
  const Model<double> model = randomModel<double>(o, 41);
  ASSERT_EQ(model.dof(), 3);
  test::Random rng(42);
  for (int trial = 0; trial < 6; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p = test::randomState(model, rng, 2);
    p.constraints = {test::randomConstraintSet(rng, model.linkIndex("tool_1"), 6, test::frameOf(trial),
                                               test::kindOf(trial), trial % 2 == 0)};
    solveAndCheck(model, p, 3, "more rows than joints (6 on 3)");
  }
  // Two full sets on two links of a 5-joint chain: 12 rows, rank 5.
  RandomModelOptions o5 = o;
  o5.links = 5;
  const Model<double> chain5 = randomModel<double>(o5, 43);
  ASSERT_EQ(chain5.dof(), 5);
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE("12 rows, trial " + std::to_string(trial));
    Problem p = test::randomState(chain5, rng, 2);
    p.constraints = {test::randomConstraintSet(rng, chain5.linkIndex("link_5"), 6, test::frameOf(trial),
                                               test::kindOf(trial), true),
                     test::randomConstraintSet(rng, chain5.linkIndex("link_3"), 6, test::frameOf(trial + 1),
                                               test::kindOf(trial + 3), false)};
    solveAndCheck(chain5, p, 5, "more rows than joints (12 on 5)");
  }
}

TEST_P(SingularTest, ConstraintsOnALinkFixedToTheRootAreLost) {
  const auto robot = test::randomChains()[1];
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  test::Random rng(51);
  Problem p = test::randomState(model, rng, 3);
  p.constraints = {test::randomConstraintSet(rng, model.rootLink(), 2, ReferenceFrame::Link, AccelerationKind::Spatial, false),
                   test::randomConstraintSet(rng, model.linkIndex("tool_1"), 3, ReferenceFrame::BaseAligned,
                                             AccelerationKind::Classical, true)};
  const test::SolverOutput out = solveAndCheck(model, p, 3, "rows on the root link");
  // The root does not accelerate: those rows miss by −b, and get no force.
  EXPECT_NEAR(out.unmet[0], -p.constraints[0].acceleration_energy[0], 1e-12);
  EXPECT_NEAR(out.unmet[1], -p.constraints[0].acceleration_energy[1], 1e-12);
  EXPECT_MATRIX_NEAR(out.nu.head(2), Eigen::VectorXd::Zero(2), 1e-12);
  EXPECT_MATRIX_NEAR(out.unmet.tail(3), Eigen::VectorXd::Zero(3), 1e-9);
}

TEST_P(SingularTest, AllZeroColumnsAreLegalButLost) {
  const auto robot = test::randomChains()[2];
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  test::Random rng(61);
  Problem p = test::randomState(model, rng, 3);
  AccelerationConstraint<double> set =
      test::randomConstraintSet(rng, model.linkIndex("tool_1"), 4, ReferenceFrame::Base, AccelerationKind::Spatial, true);
  set.directions.col(1).setZero();
  set.acceleration_energy[1] = 0.0;  // a zero row with b = 0 is met trivially
  p.constraints = {set};
  const test::SolverOutput out = solveAndCheck(model, p, 3, "a zero column");
  EXPECT_NEAR(out.nu[1], 0.0, 1e-12);  // Rrqr: 5.7e-16 (its lost direction is e_1 to rounding)
  EXPECT_MATRIX_NEAR(out.unmet, Eigen::VectorXd::Zero(4), 1e-9);

  // Only zero columns: exactly ABA.
  Problem free = p;
  free.constraints[0].directions.setZero();
  free.constraints[0].acceleration_energy.setZero();
  const test::SolverOutput none = solveAndCheck(model, free, 0, "only zero columns");
  Workspace<double> ws(model);
  Eigen::VectorXd qdd(model.dof());
  EXPECT_TRUE(test::isOk(aba(model, ws, p.q, p.qd, p.tau, p.gravity, p.wrenches, qdd)));
  EXPECT_MATRIX_NEAR(none.qdd, qdd, 1e-12);
  EXPECT_MATRIX_NEAR(none.nu, Eigen::VectorXd::Zero(4), 0.0);
}

}  // namespace
}  // namespace vereshchagin
