// A solver that is reused for another task of the same size gives exactly what a fresh one gives:
// bit for bit, in every output, in what the policy saw (the coupling terms, L, the lost combinations)
// and in the whole singularity report. Sequences: the KUKA LWR with six rows on link_7, then on
// link_4, then back; the two-armed torso with three rows on the left tool, the right tool, the chest;
// and random chains and trees with random sets (frames, kinds, links, singular and duplicated rows)
// of one size. Before the fix the m × n matrix of coupling terms kept stale entries between tasks,
// so couplingTerms() and rank_by_joint differed (e.g. [5 4 3 3 0 0 0] against [4 3 2 1 0 0 0]).
// Also: a negative or too large row count is refused at construction with ModelError.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

using test::PolicyKind;
using test::Problem;

class ReuseTest : public ::testing::TestWithParam<PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, ReuseTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

void expectSameReport(const SingularityReport<double>& a, const SingularityReport<double>& b) {
  EXPECT_EQ(a.constraints, b.constraints);
  EXPECT_EQ(a.rank, b.rank);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.singular_values, b.singular_values);
  EXPECT_EQ(a.singular_values_from_policy, b.singular_values_from_policy);
  EXPECT_EQ(a.condition_number, b.condition_number);
  EXPECT_EQ(a.lost_combinations, b.lost_combinations);
  EXPECT_EQ(a.unmet, b.unmet);
  EXPECT_EQ(a.rank_by_joint, b.rank_by_joint);
  EXPECT_EQ(a.inverse_effective_masses, b.inverse_effective_masses);
  ASSERT_EQ(a.lost_directions.size(), b.lost_directions.size());
  for (std::size_t k = 0; k < a.lost_directions.size(); ++k) {
    EXPECT_EQ(a.lost_directions[k].direction, b.lost_directions[k].direction);
    EXPECT_EQ(a.lost_directions[k].constraint, b.lost_directions[k].constraint);
    EXPECT_EQ(a.lost_directions[k].wrench.toVector(), b.lost_directions[k].wrench.toVector());
  }
  ASSERT_EQ(a.lost_by_set.size(), b.lost_by_set.size());
  for (std::size_t k = 0; k < a.lost_by_set.size(); ++k) {
    EXPECT_EQ(a.lost_by_set[k].constraint, b.lost_by_set[k].constraint);
    EXPECT_EQ(a.lost_by_set[k].rows, b.lost_by_set[k].rows);
    EXPECT_EQ(a.lost_by_set[k].wrenches, b.lost_by_set[k].wrenches);
    EXPECT_EQ(a.lost_by_set[k].words, b.lost_by_set[k].words);
  }
}

/// Solves the problems one after the other with one solver and compares each with a fresh solver.
void expectReuseIsFresh(PolicyKind policy, const Model<double>& model, const std::vector<Problem>& problems) {
  const int m = constraintRowCount(problems.front().constraints);
  const auto reused = test::makeSolver(policy, model, m);
  for (std::size_t k = 0; k < problems.size(); ++k) {
    SCOPED_TRACE("task " + std::to_string(k));
    const Problem& p = problems[k];
    ASSERT_EQ(constraintRowCount(p.constraints), m);
    const auto fresh = test::makeSolver(policy, model, m);
    ASSERT_TRUE(test::isOk(reused->compute(p)));
    ASSERT_TRUE(test::isOk(fresh->compute(p)));
    const int sets = static_cast<int>(p.constraints.size());
    const test::SolverOutput a = test::outputOf(*reused, sets), b = test::outputOf(*fresh, sets);
    EXPECT_EQ(a.qdd, b.qdd);
    EXPECT_EQ(a.nu, b.nu);
    EXPECT_EQ(a.tau_constraint, b.tau_constraint);
    EXPECT_EQ(a.unmet, b.unmet);
    EXPECT_EQ(a.articulated_inertias, b.articulated_inertias);
    EXPECT_EQ(a.coupling, b.coupling);
    EXPECT_EQ(a.rank, b.rank);
    EXPECT_EQ(a.status, b.status);
    for (int s = 0; s < sets; ++s) EXPECT_EQ(a.wrenches[s].toVector(), b.wrenches[s].toVector());
    ASSERT_EQ(a.accelerations.size(), b.accelerations.size());
    for (std::size_t l = 0; l < a.accelerations.size(); ++l)
      EXPECT_EQ(a.accelerations[l].toVector(), b.accelerations[l].toVector()) << "acceleration " << l;
    EXPECT_EQ(reused->couplingTerms(), fresh->couplingTerms());
    EXPECT_EQ(reused->lostCombinations(), fresh->lostCombinations());
    expectSameReport(reused->report(p.constraints), fresh->report(p.constraints));
  }
}

AccelerationConstraint<double> holdStill(LinkIndex link, int first_row, int rows) {
  AccelerationConstraint<double> set;
  set.link = link;
  set.frame = ReferenceFrame::BaseAligned;
  set.directions = Matrix6X<double>::Identity(6, 6).middleCols(first_row, rows);
  set.acceleration_energy = VectorX<double>::Zero(rows);
  return set;
}

TEST_P(ReuseTest, KukaSixRowsMovedFromLinkToLink) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  std::vector<Problem> problems;
  for (const char* link : {"link_7", "link_4", "link_7", "link_5"}) {
    Problem p;
    p.q = Eigen::VectorXd::LinSpaced(7, 0.3, 1.1);
    p.qd = Eigen::VectorXd::Constant(7, 0.2);
    p.tau = Eigen::VectorXd::Zero(7);
    p.constraints = {holdStill(model.linkIndex(link), 0, 6)};
    problems.push_back(p);
  }
  problems.push_back(problems.front());
  problems.back().q.setZero();  // and stretched: singular
  expectReuseIsFresh(GetParam(), model, problems);
}

TEST_P(ReuseTest, TorsoSetsMovedBetweenBranches) {
  const Model<double> model = test::torsoFromUrdfOrRandomTree();
  std::vector<Problem> problems;
  test::Random rng(91);
  const Problem state = test::randomState(model, rng, 2);
  for (const std::string& link : test::torsoConstraintLinks(model)) {
    Problem p = state;
    p.constraints = {holdStill(model.linkIndex(link), 0, 3)};
    problems.push_back(p);
  }
  expectReuseIsFresh(GetParam(), model, problems);
}

TEST_P(ReuseTest, RandomTasksOfOneSizeOnChainsAndTrees) {
  for (bool tree : {false, true}) {
    for (const auto& robot : tree ? test::randomTrees() : test::randomChains()) {
      SCOPED_TRACE(robot.name);
      const Model<double> model = randomModel<double>(robot.options, robot.seed);
      test::Random rng(robot.seed + 9100);
      std::vector<Problem> problems;
      for (int k = 0; k < 6; ++k) {
        Problem p = test::randomState(model, rng, 2);
        // Two sets of 3 + 2 rows on random links, any frame and kind; every third task repeats a
        // row (exactly singular), and some land on links fixed to the root (all lost).
        for (int rows : {3, 2}) {
          const LinkIndex link(static_cast<int>(rng.uniform(0.0, 1.0) * model.linkCount()) % model.linkCount());
          AccelerationConstraint<double> set =
              test::randomConstraintSet(rng, link, rows, test::frameOf(k + rows), test::kindOf(k), k % 2 == 0);
          if (k % 3 == 2) set.directions.col(rows - 1) = set.directions.col(0);
          p.constraints.push_back(set);
        }
        problems.push_back(p);
      }
      expectReuseIsFresh(GetParam(), model, problems);
    }
  }
}

TEST_P(ReuseTest, BadRowCountsAreRefusedAtConstruction) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  for (int rows : {-1, -6, -1000000}) {
    try {
      (void)test::makeSolver(GetParam(), model, rows);
      ADD_FAILURE() << "no ModelError for " << rows << " rows";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("negative constraint count"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((HybridDynamics<double, LdltRankOne<double, 6>>(model, 7)), ModelError);
  EXPECT_NO_THROW((HybridDynamics<double, LdltRankOne<double, 6>>(model, 6)));
}

}  // namespace
}  // namespace vereshchagin
