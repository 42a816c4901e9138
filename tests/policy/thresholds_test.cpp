// The policies' two relative thresholds (coupling_common.hpp), every policy: on a task whose
// unit-scaled L has λ̃_min/λ̃_max ≈ 1e-9 (two nearly parallel rows at the LWR's flange),
//  - the default lost = 1e-11 keeps all m rows, and near_singular = 1e-6 flags NearSingular;
//  - lost = 1e-8 drops one row (rank m − 1, Singular), and the kept rows are still met;
//  - near_singular = 1e-10 reports FullRank;
// and each policy's own estimate of λ̃_min/λ̃_max (Svd: eigenvalues, LdltRankOne: scaled pivots,
// Rrqr: |r_kk|) lies between the two lost thresholds.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

using test::PolicyKind;
using test::Problem;

/// Rows e_vx, cos δ e_vx + sin δ e_vy, e_wz at link_7 (LinkBaseAligned, spatial) of the valid-inertia LWR.
Problem nearlyParallelRows(const Model<double>& model, double delta) {
  Problem p;
  p.q = (Eigen::VectorXd(7) << 0.3, 0.7, -0.4, -1.2, 0.5, 0.9, 0.2).finished();
  p.qd = (Eigen::VectorXd(7) << 0.2, -0.1, 0.3, 0.1, -0.2, 0.4, 0.1).finished();
  p.tau = (Eigen::VectorXd(7) << 1.0, -2.0, 0.5, 1.0, 0.0, 0.3, -0.1).finished();
  AccelerationConstraint<double> set;
  set.link = model.linkIndex("link_7");
  set.frame = ReferenceFrame::BaseAligned;
  set.kind = AccelerationKind::Spatial;
  set.directions = Matrix6X<double>::Zero(6, 3);
  set.directions(0, 0) = 1.0;
  set.directions(0, 1) = std::cos(delta);
  set.directions(1, 1) = std::sin(delta);
  set.directions(5, 2) = 1.0;
  set.acceleration_energy = (VectorX<double>(3) << 0.1, 0.1, -0.2).finished();
  p.constraints = {set};
  return p;
}

/// λ̃_min/λ̃_max from the Svd policy (exact to full relative accuracy).
double scaledRatio(const Model<double>& model, const Problem& p) {
  const auto solver = test::makeSolver(PolicyKind::Svd, model, 3);
  EXPECT_TRUE(test::isOk(solver->compute(p)));
  return solver->smallestOverLargestEstimate();
}

/// A δ that gives λ̃_min/λ̃_max = 1e-9 (the ratio grows like δ² for small δ).
Problem taskWithRatio1e9(const Model<double>& model, double* ratio) {
  double delta = 1e-3;
  for (int k = 0; k < 3; ++k) delta *= std::sqrt(1e-9 / scaledRatio(model, nearlyParallelRows(model, delta)));
  const Problem p = nearlyParallelRows(model, delta);
  *ratio = scaledRatio(model, p);
  return p;
}

class ThresholdsTest : public ::testing::TestWithParam<PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, ThresholdsTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

TEST_P(ThresholdsTest, LostAndNearSingularThresholdsDecideRankAndStatus) {
  const Model<double> model = test::kukaLwr(false, false);
  double ratio = 0.0;
  const Problem p = taskWithRatio1e9(model, &ratio);
  ASSERT_NEAR(std::log10(ratio), -9.0, 0.05) << "λ̃_min/λ̃_max = " << ratio;

  const auto solver_ptr = test::makeSolver(GetParam(), model, 3);
  test::AnySolver& solver = *solver_ptr;
  auto run = [&](double lost, double near_singular) {
    CouplingThresholds<double> t;
    t.lost = lost;
    t.near_singular = near_singular;
    solver.setThresholds(t);
    EXPECT_TRUE(test::isOk(solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
  };

  // Defaults.
  EXPECT_EQ(solver.thresholds().lost, 1e-11);
  EXPECT_EQ(solver.thresholds().near_singular, 1e-6);
  ASSERT_TRUE(test::isOk(solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
  EXPECT_EQ(solver.rank(), 3);
  EXPECT_EQ(solver.status(), CouplingStatus::NearSingular);
  const double own = solver.smallestOverLargestEstimate();
  EXPECT_GT(own, 1e-11) << "the policy's estimate of λ̃_min/λ̃_max";
  EXPECT_LT(own, 1e-8) << "the policy's estimate of λ̃_min/λ̃_max";
  test::recordError(test::policyName(GetParam()) + "/thresholds: own estimate of lambda_min/lambda_max", own);
  // All rows enforced: met to the accuracy this conditioning allows.
  EXPECT_MATRIX_NEAR(solver.unmet(), Eigen::VectorXd::Zero(3), 1e-5);

  run(1e-11, 1e-6);
  EXPECT_EQ(solver.rank(), 3);
  EXPECT_EQ(solver.status(), CouplingStatus::NearSingular);

  run(1e-8, 1e-6);
  EXPECT_EQ(solver.rank(), 2);
  EXPECT_EQ(solver.status(), CouplingStatus::Singular);
  EXPECT_EQ(solver.lostCombinations().cols(), 1);
  // The lost combination is (row 0 − row 1)/√2 to O(δ); the angular row and the mean of the two
  // linear rows are still met, and nothing blows up.
  const Eigen::VectorXd lost = solver.lostCombinations().col(0);
  EXPECT_NEAR(std::abs(lost[0] - lost[1]) / std::sqrt(2.0), 1.0, 1e-3);
  EXPECT_NEAR(solver.unmet()[2], 0.0, 1e-9);
  EXPECT_NEAR(solver.unmet()[0] + solver.unmet()[1], 0.0, 1e-6);
  EXPECT_LT(solver.constraintForces().cwiseAbs().maxCoeff(), 1e3);

  run(1e-11, 1e-10);
  EXPECT_EQ(solver.rank(), 3);
  EXPECT_EQ(solver.status(), CouplingStatus::FullRank);
}

// A well-conditioned task is FullRank with the defaults, and a near_singular threshold above its
// smallest ratio flags it.
TEST_P(ThresholdsTest, WellConditionedTaskIsFullRank) {
  const Model<double> model = test::kukaLwr(false, false);
  const Problem p = nearlyParallelRows(model, 1.2);
  const double ratio = scaledRatio(model, p);
  ASSERT_GT(ratio, 1e-3);
  const auto solver_ptr = test::makeSolver(GetParam(), model, 3);
  test::AnySolver& solver = *solver_ptr;
  ASSERT_TRUE(test::isOk(solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
  EXPECT_EQ(solver.rank(), 3);
  EXPECT_EQ(solver.status(), CouplingStatus::FullRank);
  CouplingThresholds<double> t;
  t.near_singular = 0.999;
  solver.setThresholds(t);
  ASSERT_TRUE(test::isOk(solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
  EXPECT_EQ(solver.status(), CouplingStatus::NearSingular);
}

TEST(Thresholds, OutOfRangeOrNanThresholdsAreRefused) {
  // With lost = NaN every comparison failed: every task came out of rank 0, singular, with ν = 0.
  LdltRankOne<double> policy;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [lost, near_singular] : std::vector<std::pair<double, double>>{
           {nan, 1e-6}, {1e-11, nan}, {-1e-3, 1e-6}, {1.0, 1.0}, {1e-6, 1e-9}, {1e-11, 1.5}}) {
    CouplingThresholds<double> t;
    t.lost = lost;
    t.near_singular = near_singular;
    EXPECT_THROW(policy.setThresholds(t), std::invalid_argument) << lost << ", " << near_singular;
  }
  EXPECT_EQ(policy.thresholds().lost, 1e-11);  // a refused set changes nothing
  CouplingThresholds<double> edge;
  edge.lost = 0.0;
  edge.near_singular = 0.0;
  EXPECT_NO_THROW(policy.setThresholds(edge));
  EXPECT_EQ(policy.thresholds().lost, 0.0);
}

}  // namespace
}  // namespace vereshchagin
