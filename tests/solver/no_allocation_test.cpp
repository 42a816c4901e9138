// compute() is real-time safe, for every policy: after one warm-up call it allocates nothing (no
// operator new and no malloc — Eigen's heap — both counted by support/no_allocation.cpp) for m = 0, for feasible tasks on chains and trees, and for exactly singular tasks
// (the projected solve); it is noexcept, and bad input is rejected without allocating, with a Status
// that names the input (and the constraint set and row).

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/no_allocation.hpp"

namespace vereshchagin {
namespace {

using test::PolicyKind;
using test::Problem;


class NoAllocationTest : public ::testing::TestWithParam<PolicyKind> {
 protected:
  /// Warm-up, then compute() under the guard: returns the number of operator-new calls.
  static std::size_t allocationsOfCompute(test::AnySolver& solver, const Problem& p) {
    EXPECT_TRUE(test::isOk(solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
    test::NoAllocationGuard guard;
    const Status status = solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints);
    const std::size_t allocations = guard.stop();
    EXPECT_TRUE(test::isOk(status));
    return allocations;
  }
};
INSTANTIATE_TEST_SUITE_P(Policies, NoAllocationTest, ::testing::ValuesIn(test::allPolicies()),
                         test::PolicyParamName());

// (compute() is also statically asserted noexcept where the solver is instantiated,
// solver_instantiations.cpp.)
TEST_P(NoAllocationTest, ComputeIsNoexcept) {
  const auto robot = test::randomChains()[0];
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  const auto solver = test::makeSolver(GetParam(), model, 0);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.dof());
  const ConstVectorRef<double> ref(v);
  const Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  const LinkWrenches<double> wrenches;
  const AccelerationConstraints<double> constraints;
  static_assert(noexcept(solver->compute(ref, ref, ref, gravity, wrenches, constraints)), "compute must be noexcept");
  EXPECT_TRUE(test::isOk(solver->compute(ref, ref, ref, gravity, wrenches, constraints)));
}

TEST_P(NoAllocationTest, NoConstraints) {
  const auto robot = test::randomTrees()[2];  // tree30
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  test::Random rng(1);
  const Problem p = test::randomState(model, rng, 6);
  const auto solver_ptr = test::makeSolver(GetParam(), model, 0);
  test::AnySolver& solver = *solver_ptr;
  EXPECT_EQ(allocationsOfCompute(solver, p), 0u);
}

TEST_P(NoAllocationTest, FeasibleTasksOnChainsAndTrees) {
  for (bool tree : {false, true}) {
    const auto robot = tree ? test::randomTrees()[2] : test::randomChains()[3];
    const Model<double> model = randomModel<double>(robot.options, robot.seed);
    test::Random rng(2);
    for (const auto& scenario : test::constraintScenarios(model, tree)) {
      SCOPED_TRACE(robot.name + " / " + scenario.name);
      Problem p;
      test::Oracle o;
      ASSERT_TRUE(test::randomFeasibleTask(model, rng, scenario, 0, p, o));
      const auto solver_ptr = test::makeSolver(GetParam(), model, constraintRowCount(p.constraints));
      test::AnySolver& solver = *solver_ptr;
      EXPECT_EQ(allocationsOfCompute(solver, p), 0u);
      EXPECT_EQ(solver.rank(), constraintRowCount(p.constraints));
      // A second task of the same size reuses everything.
      Problem other = p;
      other.q.array() += 0.1;
      for (auto& set : other.constraints) set.acceleration_energy.array() += 1.0;
      test::NoAllocationGuard guard;
      const Status status = solver.compute(other.q, other.qd, other.tau, other.gravity, other.wrenches, other.constraints);
      EXPECT_EQ(guard.stop(), 0u);
      EXPECT_TRUE(test::isOk(status));
    }
  }
}

TEST_P(NoAllocationTest, ExactlySingularTasksUseTheProjectedSolve) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  Problem p;
  p.q = Eigen::VectorXd::Zero(7);
  p.qd = Eigen::VectorXd::LinSpaced(7, -0.6, 0.6);
  p.tau = Eigen::VectorXd::LinSpaced(7, 2.0, -1.0);
  AccelerationConstraint<double> set;
  set.link = model.linkIndex("link_7");
  set.frame = ReferenceFrame::BaseAligned;
  set.directions = Matrix6X<double>::Identity(6, 6);
  set.acceleration_energy = VectorX<double>::Zero(6);
  AccelerationConstraint<double> on_root = set;  // rows on a link fixed to the root: always lost
  on_root.link = model.rootLink();
  on_root.frame = ReferenceFrame::Base;
  on_root.directions = Matrix6X<double>::Identity(6, 2);
  on_root.acceleration_energy = VectorX<double>::Ones(2);
  p.constraints = {set, on_root};
  const auto solver_ptr = test::makeSolver(GetParam(), model, 8);
  test::AnySolver& solver = *solver_ptr;
  EXPECT_EQ(allocationsOfCompute(solver, p), 0u);
  EXPECT_EQ(solver.rank(), 3);
  EXPECT_EQ(solver.status(), CouplingStatus::Singular);
  EXPECT_TRUE(solver.jointAccelerations().allFinite());
  // Duplicated rows on a random chain (rank m − 1, generic numbers).
  const auto robot = test::randomChains()[2];
  const Model<double> chain = randomModel<double>(robot.options, robot.seed);
  test::Random rng(3);
  Problem d = test::randomState(chain, rng, 3);
  AccelerationConstraint<double> dup =
      test::randomConstraintSet(rng, chain.linkIndex("tool_1"), 3, ReferenceFrame::Link, AccelerationKind::Classical, true);
  dup.directions.col(2) = dup.directions.col(0);
  d.constraints = {dup};
  const auto chain_solver_ptr = test::makeSolver(GetParam(), chain, 3);
  test::AnySolver& chain_solver = *chain_solver_ptr;
  EXPECT_EQ(allocationsOfCompute(chain_solver, d), 0u);
  EXPECT_EQ(chain_solver.rank(), 2);
  EXPECT_EQ(chain_solver.status(), CouplingStatus::Singular);
}

// The optional damped least squares (CouplingThresholds::damped) on the same feasible and singular tasks.
TEST_P(NoAllocationTest, DampedSolveAllocatesNothing) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  CouplingThresholds<double> damped;
  damped.damped = true;
  for (bool singular : {false, true}) {
    SCOPED_TRACE(singular ? "singular" : "feasible");
    Problem p;
    p.q = singular ? Eigen::VectorXd(Eigen::VectorXd::Zero(7)) : Eigen::VectorXd(Eigen::VectorXd::LinSpaced(7, 0.3, 1.2));
    p.qd = Eigen::VectorXd::LinSpaced(7, -0.6, 0.6);
    p.tau = Eigen::VectorXd::LinSpaced(7, 2.0, -1.0);
    AccelerationConstraint<double> set;
    set.link = model.linkIndex("link_7");
    set.frame = ReferenceFrame::BaseAligned;
    set.directions = Matrix6X<double>::Identity(6, 6);
    set.acceleration_energy = VectorX<double>::Zero(6);
    p.constraints = {set};
    const auto solver_ptr = test::makeSolver(GetParam(), model, 6);
    test::AnySolver& solver = *solver_ptr;
    solver.setThresholds(damped);
    EXPECT_EQ(allocationsOfCompute(solver, p), 0u);
    EXPECT_EQ(solver.rank(), singular ? 3 : 6);
    EXPECT_TRUE(solver.constraintForces().allFinite());
  }
}

TEST_P(NoAllocationTest, BadInputIsRejectedWithoutAllocating) {
  const auto robot = test::randomChains()[1];
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  const int n = model.dof();
  test::Random rng(4);
  Problem good = test::randomState(model, rng, 2);
  good.constraints = {test::randomConstraintSet(rng, model.linkIndex("tool_1"), 2, ReferenceFrame::Base,
                                                AccelerationKind::Spatial, true)};
  const auto solver_ptr = test::makeSolver(GetParam(), model, 2);
  test::AnySolver& solver = *solver_ptr;
  ASSERT_TRUE(test::isOk(solver.compute(good.q, good.qd, good.tau, good.gravity, good.wrenches, good.constraints)));
  const Eigen::VectorXd qdd_before = solver.jointAccelerations();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Every bad variant is built before the guard, with the error it must be reported as (item = the
  // wrench or set, row = the entry; −2: not checked).
  struct Bad {
    Problem problem;
    InputError error;
    int item, row;
  };
  std::vector<Bad> bad;
  auto variant = [&](InputError error, int item, int row, auto&& edit) {
    Problem p = good;
    edit(p);
    bad.push_back({p, error, item, row});
  };
  variant(InputError::ConfigurationSize, -1, -1, [&](Problem& p) { p.q = Eigen::VectorXd::Zero(n - 1); });
  variant(InputError::VelocitySize, -1, -1, [&](Problem& p) { p.qd = Eigen::VectorXd::Zero(n + 1); });
  variant(InputError::TorqueSize, -1, -1, [&](Problem& p) { p.tau = Eigen::VectorXd(); });
  variant(InputError::NonFiniteConfiguration, -1, 0, [&](Problem& p) { p.q[0] = nan; });
  variant(InputError::NonFiniteVelocity, -1, n - 1, [&](Problem& p) { p.qd[n - 1] = std::numeric_limits<double>::infinity(); });
  variant(InputError::NonFiniteTorque, -1, 1, [&](Problem& p) { p.tau[1] = nan; });
  variant(InputError::NonFiniteGravity, -1, -1, [&](Problem& p) { p.gravity.z() = nan; });
  variant(InputError::LinkOutOfRange, 0, -1, [&](Problem& p) { p.wrenches[0].link = LinkIndex(model.linkCount()); });
  variant(InputError::NonFiniteWrench, 1, -1, [&](Problem& p) { p.wrenches[1].wrench.linear().x() = nan; });
  variant(InputError::LinkOutOfRange, 0, -1, [&](Problem& p) { p.constraints[0].link = LinkIndex(model.linkCount()); });
  variant(InputError::LinkOutOfRange, 0, -1, [&](Problem& p) { p.constraints[0].link = LinkIndex(-1); });
  variant(InputError::NonFiniteConstraint, 0, 1, [&](Problem& p) { p.constraints[0].directions(3, 1) = nan; });
  variant(InputError::NonFiniteConstraint, 0, 0, [&](Problem& p) { p.constraints[0].acceleration_energy[0] = nan; });
  variant(InputError::ConstraintShape, 0, -1, [&](Problem& p) { p.constraints[0].acceleration_energy = VectorX<double>::Zero(3); });
  variant(InputError::ConstraintRowCount, -1, -1, [&](Problem& p) {  // 3 rows for a solver sized for 2
    p.constraints[0].directions = Matrix6X<double>::Identity(6, 3);
    p.constraints[0].acceleration_energy = VectorX<double>::Zero(3);
  });
  variant(InputError::ConstraintRowCount, -1, -1, [&](Problem& p) { p.constraints.clear(); });  // 0 rows for 2
  variant(InputError::ConstraintShape, 0, -1, [&](Problem& p) {  // an empty set
    p.constraints[0].directions.resize(6, 0);
    p.constraints[0].acceleration_energy.resize(0);
  });
  for (std::size_t k = 0; k < bad.size(); ++k) {
    SCOPED_TRACE("bad input " + std::to_string(k) + ": " + inputErrorName(bad[k].error));
    const Problem& p = bad[k].problem;
    test::NoAllocationGuard guard;
    const Status status = solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints);
    const std::size_t allocations = guard.stop();
    EXPECT_TRUE(test::failedWith(status, bad[k].error, bad[k].item, bad[k].row));
    EXPECT_TRUE(test::failedWith(solver.info(), bad[k].error, bad[k].item, bad[k].row));
    EXPECT_EQ(allocations, 0u);
  }
  // Nothing was computed: the last good results are untouched, and the solver still works.
  EXPECT_EQ(solver.jointAccelerations(), qdd_before);
  EXPECT_TRUE(test::isOk(solver.compute(good.q, good.qd, good.tau, good.gravity, good.wrenches, good.constraints)));
}

}  // namespace
}  // namespace vereshchagin

namespace vereshchagin {
namespace {

// A copy of a solver is as real-time safe as the original, from its first compute on: the solver's
// bookkeeping is sized, not merely reserved (a copied std::vector keeps the size, not the capacity).
// Found by the Python module, which gives each batch thread a solver of its own.
TEST(NoAllocationOfCopies, ACopiedSolverAllocatesNothingOnItsFirstCompute) {
  const auto robot = test::randomTrees()[2];
  const Model<double> model = randomModel<double>(robot.options, robot.seed);
  test::Random rng(5);
  for (const auto& scenario : test::constraintScenarios(model, /*tree=*/true)) {
    SCOPED_TRACE(scenario.name);
    Problem p;
    test::Oracle o;
    ASSERT_TRUE(test::randomFeasibleTask(model, rng, scenario, 0, p, o));
    const HybridDynamics<double, LdltRankOne<double>> original(model, constraintRowCount(p.constraints));
    HybridDynamics<double, LdltRankOne<double>> copy = original;
    test::NoAllocationGuard guard;
    const Status status = copy.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints);
    EXPECT_EQ(guard.stop(), 0u) << p.constraints.size() << " sets";
    EXPECT_TRUE(test::isOk(status));
  }
}

}  // namespace
}  // namespace vereshchagin
