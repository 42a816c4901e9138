// One const Model shared by several threads, each with its own solver (every policy) and its own
// Workspace for the free algorithms: every thread gets exactly the single-threaded results. The
// URDF loader, whose parser reports through process-global state, is also called from two threads at
// once. Run in every build, and under ThreadSanitizer in CI (the `tsan` preset builds this program).

#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#ifdef VERESHCHAGIN_HAVE_URDF
#include "vereshchagin/io/urdf.hpp"
#endif

namespace vereshchagin {
namespace {

using test::PolicyKind;
using test::Problem;

struct Outcome {
  Eigen::VectorXd qdd, nu, tau_constraint, aba_qdd, rnea_tau;
  int rank = -1;
};

std::vector<Problem> problems(const Model<double>& model, std::uint32_t seed, int count) {
  test::Random rng(seed);
  std::vector<Problem> out;
  for (int k = 0; k < count; ++k) {
    Problem p = test::randomState(model, rng, 2);
    const LinkIndex tip(model.linkCount() - 1);
    p.constraints = {test::randomConstraintSet(rng, tip, 1 + k % 6, test::frameOf(k), test::kindOf(k), k % 2 == 0)};
    out.push_back(p);
  }
  return out;
}

/// What one thread computes: the solver (one per thread) and ABA/RNEA on its own workspace.
std::vector<Outcome> work(const Model<double>& model, PolicyKind policy, const std::vector<Problem>& tasks) {
  std::vector<Outcome> out;
  Workspace<double> ws(model);
  for (const Problem& p : tasks) {
    const auto solver = test::makeSolver(policy, model, constraintRowCount(p.constraints));
    Outcome o;
    if (solver->compute(p).ok()) {
      o.qdd = solver->jointAccelerations();
      o.nu = solver->constraintForces();
      o.tau_constraint = solver->tauConstraint();
      o.rank = solver->rank();
    }
    o.aba_qdd.resize(model.dof());
    o.rnea_tau.resize(model.dof());
    if (!aba(model, ws, p.q, p.qd, p.tau, p.gravity, p.wrenches, o.aba_qdd).ok()) o.aba_qdd.setConstant(-1.0);
    if (!rnea(model, ws, p.q, p.qd, o.aba_qdd, p.gravity, p.wrenches, o.rnea_tau).ok()) o.rnea_tau.setConstant(-1.0);
    out.push_back(o);
  }
  return out;
}

TEST(Threads, OneSharedModelManySolversGiveTheSingleThreadedResults) {
  const auto robot = test::randomTrees()[1];
  const Model<double> tree = randomModel<double>(robot.options, robot.seed);
  const Model<double> kuka = test::kukaLwrFromUrdfOrBuilt();
  for (const Model<double>* model : {&kuka, &tree}) {
    constexpr int kThreads = 4;
    std::vector<std::vector<Problem>> tasks;
    std::vector<std::vector<Outcome>> expected, actual(kThreads);
    for (int t = 0; t < kThreads; ++t) {
      tasks.push_back(problems(*model, 100 + static_cast<std::uint32_t>(t), 40));
      expected.push_back(work(*model, test::allPolicies()[t % 3], tasks[t]));
    }
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] { actual[t] = work(*model, test::allPolicies()[t % 3], tasks[t]); });
    for (auto& thread : threads) thread.join();
    for (int t = 0; t < kThreads; ++t) {
      ASSERT_EQ(actual[t].size(), expected[t].size());
      for (std::size_t k = 0; k < expected[t].size(); ++k) {
        SCOPED_TRACE("thread " + std::to_string(t) + ", task " + std::to_string(k));
        EXPECT_GE(actual[t][k].rank, 0);
        EXPECT_EQ(actual[t][k].qdd, expected[t][k].qdd);
        EXPECT_EQ(actual[t][k].nu, expected[t][k].nu);
        EXPECT_EQ(actual[t][k].tau_constraint, expected[t][k].tau_constraint);
        EXPECT_EQ(actual[t][k].aba_qdd, expected[t][k].aba_qdd);
        EXPECT_EQ(actual[t][k].rnea_tau, expected[t][k].rnea_tau);
      }
    }
  }
}

#ifdef VERESHCHAGIN_HAVE_URDF
TEST(Threads, TheUrdfLoaderCanBeCalledFromSeveralThreads) {
  const std::string path = std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/torso_two_arms.urdf";
  std::vector<int> dofs(2, -1);
  std::vector<std::string> errors(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) {
        dofs[t] = loadUrdfFile(path).dof();
        try {
          loadUrdfString("<robot name=\"broken\">");
        } catch (const UrdfError& e) {
          errors[t] = e.what();
        }
      }
    });
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(dofs[t], 9);
    EXPECT_NE(errors[t].find("<string>"), std::string::npos) << errors[t];
  }
}
#endif

}  // namespace
}  // namespace vereshchagin
