// Generated chains (bench_support.hpp: mixed revolute/continuous/prismatic, random axes), n segments:
//   HD/<Policy>/chain/n:<n>/m:<m>     every policy x n in {7, ..., 500} x m in {0, 1, 3, 6} at the tip
//   HD/<Policy>/spread/n:<n>/m:<m>    m = 60 on n = 60 and m = 500 on n = 500: 6-row sets on every 6th
//                                     link (plus 2 rows at the tip for 500), revolute-only chains
//   FK|RNEA|CRBA|ABA/chain/n:<n>      the classical algorithms
//   KDL_HD/chain/n:<n>/m:<m>, KDL_FD_RNE/chain/n:<n>, KDL_ID_RNE/chain/n:<n>   when KDL is found
// Defaults (overridable on the command line): --benchmark_min_time=0.1 --benchmark_repetitions=5
// --benchmark_enable_random_interleaving=true --benchmark_display_aggregates_only=true.

#include <algorithm>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>

#include "bench_rows.hpp"

using namespace vbench;

int main(int argc, char** argv) {
  const int sizes[] = {7, 14, 28, 56, 112, 250, 500};
  const int tip_rows[] = {0, 1, 3, 6};
  std::deque<Robot> robots;  // stable addresses: the rows keep pointers
  std::deque<AccelerationConstraints<double>> tasks;
#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
  std::deque<std::unique_ptr<KdlRobot>> kdl_robots;
#endif

  auto addChain = [&](int n, bool revolute_only) -> const Robot* {
    robots.push_back({revolute_only ? "revolute_chain" : "chain", randomChain(n, revolute_only),
                      randomStates(n, static_cast<std::uint32_t>(7000 + n)), {}});
    return &robots.back();
  };

  for (int n : sizes) {
    const Robot* robot = addChain(n, false);
    const std::string tag = "chain/n:" + std::to_string(n);
    registerClassical(tag, robot, 0);
#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
    kdl_robots.push_back(makeKdlRobot(*robot));
    KdlRobot* kdl = kdl_robots.back().get();
    checkKdl(*robot, *kdl);
    std::fprintf(stderr, "KDL check %s: %s\n", tag.c_str(), kdl->report.c_str());
    benchmark::AddCustomContext("kdl_check " + tag, kdl->report);
    if (kdl->valid) registerKdlClassical(tag, robot, kdl, 0);
#endif
    for (int m : tip_rows) {
      tasks.push_back(tipConstraints(robot->model, m));
      const AccelerationConstraints<double>* task = &tasks.back();
      const std::string suffix = "/m:" + std::to_string(m);
      registerHybrid<Svd<double>>(tag, robot, task, suffix, 0);
      registerHybrid<LdltRankOne<double>>(tag, robot, task, suffix, 0);
      registerHybrid<Rrqr<double>>(tag, robot, task, suffix, 0);
#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
      if (kdl->valid) registerKdlHybrid(tag, robot, kdl, task, suffix, 0);
#endif
    }
  }

  // Many constraints over intermediate links (KDL's solver has no equivalent: tip only).
  const std::pair<int, int> spread[] = {{60, 60}, {500, 500}};
  for (const auto& [n, m] : spread) {
    const Robot* robot = addChain(n, true);
    tasks.push_back(spreadConstraints(robot->model, m));
    const AccelerationConstraints<double>* task = &tasks.back();
    // The smallest rank the solver sees over the state pool (recorded; the rows report the last one).
    HybridDynamics<double, Svd<double>> check(robot->model, m);
    int min_rank = m;
    CouplingStatus worst = CouplingStatus::FullRank;
    for (const State& s : robot->states) {
      const Status status = check.compute(s.q, s.qd, s.tau, gravity(), robot->no_wrenches, *task);
      if (!status.ok()) {
        std::fprintf(stderr, "task spread/n:%d: compute failed: %s\n", n, describe(status).c_str());
        return 1;
      }
      min_rank = std::min(min_rank, check.policy().rank());
      worst = std::max(worst, check.policy().info());
    }
    const std::string tag = "spread/n:" + std::to_string(n);
    const std::string note = std::to_string(task->size()) + " sets, " + std::to_string(m) + " rows, min rank " +
                             std::to_string(min_rank) + " over " + std::to_string(robot->states.size()) +
                             " states, worst status " + couplingStatusName(worst);
    std::fprintf(stderr, "task %s: %s\n", tag.c_str(), note.c_str());
    benchmark::AddCustomContext("task " + tag, note);
    const std::string suffix = "/m:" + std::to_string(m);
    registerHybrid<Svd<double>>(tag, robot, task, suffix, 0);
    registerHybrid<LdltRankOne<double>>(tag, robot, task, suffix, 0);
    registerHybrid<Rrqr<double>>(tag, robot, task, suffix, 0);
  }

  return runWithDefaults(argc, argv,
                         {"--benchmark_min_time=0.1", "--benchmark_repetitions=5",
                          "--benchmark_enable_random_interleaving=true", "--benchmark_display_aggregates_only=true"});
}
