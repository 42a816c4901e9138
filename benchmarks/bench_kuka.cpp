// The KUKA LWR (robots/kuka_lwr.urdf: 7 revolute joints, tool0 merged into link_7), tip task on link_7:
//   HD/<Policy>/kuka_<pool>/m:<m>   Policy in {Svd, SvdWarm, LdltRankOne, Rrqr}, m in {0, 3, 6}
//   KDL_HD/kuka_<pool>/m:<m>
//   FK|RNEA|CRBA|ABA/kuka_regular, KDL_FD_RNE/kuka_regular, KDL_ID_RNE/kuka_regular
// "regular": a pool of 16 random poses with the bending joints a2, a4, a6 at 0.3–1.4 rad (random sign),
// the others in [−1, 1]; "stretched": q = 0 (the arm straight up, rank J = 3) with the same q̇ and τ;
// "trajectory": 2000 samples of a smooth closed 1 kHz trajectory from a bent pose through the regular
// region into q = 0 and back (bench_support.hpp, kukaTrajectory), in order, as a controller calls it.
// SvdWarm is Svd with setWarmStart(true).
// Defaults (overridable): --benchmark_min_time=0.1 --benchmark_repetitions=9
// --benchmark_enable_random_interleaving=true --benchmark_display_aggregates_only=true: report medians.

#include <cstdio>
#include <deque>
#include <memory>
#include <string>

#include "bench_rows.hpp"
#include "vereshchagin/io/urdf.hpp"

using namespace vbench;


int main(int argc, char** argv) {
  const Model<double> lwr = loadUrdfFile(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/kuka_lwr.urdf");
  std::deque<Robot> robots;
  robots.push_back({"kuka_regular", lwr, kukaStates(false), {}});
  robots.push_back({"kuka_stretched", lwr, kukaStates(true), {}});
  robots.push_back({"kuka_trajectory", lwr, kukaTrajectory(), {}});
  std::deque<AccelerationConstraints<double>> tasks;
  const LinkIndex tip = lwr.linkIndex("link_7");
  const int reps = 0;  // the default --benchmark_repetitions applies to every row here
#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
  std::deque<std::unique_ptr<KdlRobot>> kdl_robots;
#endif

  for (const Robot& robot : robots) {
#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
    kdl_robots.push_back(makeKdlRobot(robot));
    KdlRobot* kdl = kdl_robots.back().get();
    checkKdl(robot, *kdl);
    std::fprintf(stderr, "KDL check %s: %s\n", robot.name.c_str(), kdl->report.c_str());
    benchmark::AddCustomContext("kdl_check " + robot.name, kdl->report);
#endif
    if (robot.name == "kuka_regular") {
      registerClassical(robot.name, &robot, reps);
#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
      if (kdl->valid) registerKdlClassical(robot.name, &robot, kdl, reps);
#endif
    }
    for (int m : {0, 3, 6}) {
      tasks.push_back(m == 0 ? AccelerationConstraints<double>() : AccelerationConstraints<double>{alignedSet(tip, m)});
      const AccelerationConstraints<double>* task = &tasks.back();
      const std::string suffix = "/m:" + std::to_string(m);
      registerHybrid<Svd<double>>(robot.name, &robot, task, suffix, reps);
      if (m > 0) registerHybrid<Svd<double>>(robot.name, &robot, task, suffix, reps, true);
      registerHybrid<LdltRankOne<double>>(robot.name, &robot, task, suffix, reps);
      registerHybrid<Rrqr<double>>(robot.name, &robot, task, suffix, reps);
      if (m == 6) {
        registerHybrid<Svd<double, 6>>(robot.name, &robot, task, suffix, reps);
        registerHybrid<Svd<double, 6>>(robot.name, &robot, task, suffix, reps, true);
        registerHybrid<LdltRankOne<double, 6>>(robot.name, &robot, task, suffix, reps);
        registerHybrid<Rrqr<double, 6>>(robot.name, &robot, task, suffix, reps);
      }
#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
      if (kdl->valid) registerKdlHybrid(robot.name, &robot, kdl, task, suffix, reps);
#endif
    }
  }

  return runWithDefaults(argc, argv,
                         {"--benchmark_min_time=0.1", "--benchmark_repetitions=9",
                          "--benchmark_enable_random_interleaving=true", "--benchmark_display_aggregates_only=true"});
}
