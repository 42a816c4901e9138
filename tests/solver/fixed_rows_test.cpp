// Policies with a compile-time maximum of rows (Svd<double, 6>, LdltRankOne<double, 6>, Rrqr<double, 6>):
// storage on the stack for the policy and the solver's constraint block. Checked against the dense
// KKT oracle and against the same policy with dynamic sizes, at the maximum and below it, and
// compute() allocates nothing.

#include <algorithm>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "support/no_allocation.hpp"
#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

template <typename Policy>
class FixedRowsTest : public ::testing::Test {};
using FixedPolicies = ::testing::Types<Svd<double, 6>, LdltRankOne<double, 6>, Rrqr<double, 6>>;
struct FixedPolicyName {
  template <typename Policy>
  static std::string GetName(int) {
    if (std::is_same<Policy, Svd<double, 6>>::value) return "Svd6";
    if (std::is_same<Policy, LdltRankOne<double, 6>>::value) return "LdltRankOne6";
    return "Rrqr6";
  }
};
TYPED_TEST_SUITE(FixedRowsTest, FixedPolicies, FixedPolicyName);

/// The same policy with dynamic sizes.
template <typename Policy>
struct DynamicOf;
template <int N>
struct DynamicOf<Svd<double, N>> { using type = Svd<double>; };
template <int N>
struct DynamicOf<LdltRankOne<double, N>> { using type = LdltRankOne<double>; };
template <int N>
struct DynamicOf<Rrqr<double, N>> { using type = Rrqr<double>; };

AccelerationConstraint<double> rowsOn(LinkIndex link, int first_axis, int rows, ReferenceFrame frame) {
  AccelerationConstraint<double> set;
  set.link = link;
  set.frame = frame;
  set.directions = Matrix6X<double>::Identity(6, 6).middleCols(first_axis, rows);
  set.acceleration_energy = Eigen::VectorXd::LinSpaced(rows, -0.5, 0.5);
  return set;
}

/// Solves `p` with the fixed and the dynamic policy: both match the oracle, and each other to rounding;
/// the fixed one allocates nothing on its second call.
template <typename Policy>
void expectFixedMatchesOracleAndDynamic(const Model<double>& model, const test::Problem& p, int rows) {
  const test::Oracle oracle = test::kktOracle(model, p);
  ASSERT_EQ(oracle.rank, rows) << "the cases are feasible and of full rank";
  HybridDynamics<double, Policy> fixed(model, rows);
  HybridDynamics<double, typename DynamicOf<Policy>::type> dynamic(model, rows);
  ASSERT_TRUE(test::isOk(fixed.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
  ASSERT_TRUE(test::isOk(dynamic.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
  const double tol = test::conditionedTolerance(oracle.condition);
  EXPECT_LE(test::relativeError(fixed.jointAccelerations(), oracle.qdd), tol);
  EXPECT_LE(test::relativeError(fixed.constraintForces(), oracle.nu), tol);
  EXPECT_LE(test::relativeError(fixed.tauConstraint(), oracle.tau_constraint), tol);
  EXPECT_LE(test::relativeError(fixed.jointAccelerations(), dynamic.jointAccelerations()), 1e-12);
  EXPECT_LE(test::relativeError(fixed.constraintForces(), dynamic.constraintForces()), 1e-12);
  EXPECT_EQ(fixed.policy().rank(), dynamic.policy().rank());
  test::NoAllocationGuard guard;
  const Status again = fixed.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints);
  EXPECT_EQ(guard.stop(), 0u);
  EXPECT_TRUE(test::isOk(again));
}

// Six rows at the tip of the KUKA LWR: every joint sees all six columns.
TYPED_TEST(FixedRowsTest, SixTipRowsOnTheKukaMatchTheOracle) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const LinkIndex tip = model.linkIndex("link_7");
  test::Random rng(606);
  for (int trial = 0; trial < 20; ++trial) {
    test::Problem p = test::randomState(model, rng, 1);
    for (int j : {1, 3, 5}) p.q[j] = (trial % 2 ? 1.0 : -1.0) * rng.uniform(0.3, 1.4);  // bent: regular
    p.constraints = {rowsOn(tip, 0, 6, trial % 3 == 0 ? ReferenceFrame::Link : ReferenceFrame::BaseAligned)};
    expectFixedMatchesOracleAndDynamic<TypeParam>(model, p, 6);
  }
}

// Three rows at the tip and two or three on link_4, along random directions: the joints below link_4
// see all the columns, the others only the tip's, and there are fewer rows than the
// maximum in half the cases.
TYPED_TEST(FixedRowsTest, TwoSetsAndFewerRowsThanTheMaximum) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  test::Random rng(607);
  int solved = 0;
  for (int trial = 0; trial < 30; ++trial) {
    test::Problem p = test::randomState(model, rng, 0);
    for (int j : {1, 3, 5}) p.q[j] = (trial % 2 ? 1.0 : -1.0) * rng.uniform(0.3, 1.4);
    const int rows_on_link_4 = trial % 2 == 0 ? 3 : 2;
    AccelerationConstraint<double> tip = rowsOn(model.linkIndex("link_7"), 0, 3, ReferenceFrame::BaseAligned);
    AccelerationConstraint<double> elbow = rowsOn(model.linkIndex("link_4"), 0, rows_on_link_4, ReferenceFrame::Link);
    for (auto* set : {&tip, &elbow})
      for (int r = 0; r < set->directions.cols(); ++r) {
        for (int k = 0; k < 6; ++k) set->directions(k, r) = rng.uniform(-1.0, 1.0);
        set->directions.col(r).normalize();
      }
    p.constraints = {tip, elbow};
    const test::Oracle oracle = test::kktOracle(model, p);
    if (oracle.rank < 3 + rows_on_link_4 || oracle.condition > 1e8) continue;
    expectFixedMatchesOracleAndDynamic<TypeParam>(model, p, 3 + rows_on_link_4);
    ++solved;
  }
  EXPECT_GE(solved, 20) << "too few feasible draws: the test would check little";
}

// Random chains with a full six-row set at the tip (joints of every kind).
TYPED_TEST(FixedRowsTest, SixTipRowsOnRandomChains) {
  int solved = 0;
  for (const auto& robot : test::randomChains()) {
    const Model<double> model = randomModel<double>(robot.options, robot.seed);
    if (model.dof() < 6) continue;
    test::Random rng(robot.seed + 9);
    const LinkIndex tip(model.linkCount() - 1);
    for (int trial = 0; trial < 10; ++trial) {
      test::Problem p = test::randomState(model, rng, 1);
      p.constraints = {rowsOn(tip, 0, 6, test::frameOf(trial))};
      const test::Oracle oracle = test::kktOracle(model, p);
      if (oracle.rank < 6 || oracle.condition > 1e8) continue;  // only feasible, well-posed draws
      SCOPED_TRACE(robot.name);
      expectFixedMatchesOracleAndDynamic<TypeParam>(model, p, 6);
      ++solved;
    }
  }
  EXPECT_GE(solved, 10) << "too few feasible draws: the test would check little";
}

}  // namespace
}  // namespace vereshchagin
