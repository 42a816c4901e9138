#pragma once
// The timed rows, shared by both programs. Each row: set-up (solver or workspace construction, outputs
// sized) outside the loop; the loop cycles through the robot's state pool and keeps the outputs alive
// with benchmark::DoNotOptimize. Counters: n (segments), m (constraint rows), rank (of the coupling
// matrix at the last state), t_per_seg (CPU time per call divided by n, in seconds).

#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_support.hpp"

namespace vbench {

template <typename Policy>
struct PolicyName;
template <>
struct PolicyName<Svd<double>> {
  static constexpr const char* value = "Svd";
};
template <>
struct PolicyName<LdltRankOne<double>> {
  static constexpr const char* value = "LdltRankOne";
};
template <>
struct PolicyName<Rrqr<double>> {
  static constexpr const char* value = "Rrqr";
};

/// rank < 0: not reported (KDL does not say what it dropped).
inline void setCounters(benchmark::State& st, int n, int m, int rank) {
  st.counters["n"] = n;
  st.counters["m"] = m;
  if (rank >= 0) st.counters["rank"] = rank;
  st.counters["t_per_seg"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Cycles 0, 1, ..., kStates − 1, 0, ... without a division.
struct Cycle {
  std::size_t k = 0, count;
  explicit Cycle(std::size_t c) : count(c) {}
  std::size_t next() {
    const std::size_t now = k;
    k = k + 1 == count ? 0 : k + 1;
    return now;
  }
};

template <typename Policy>
void hybridRow(benchmark::State& st, const Robot* robot, const AccelerationConstraints<double>* task) {
  const int m = rowCount(*task);
  HybridDynamics<double, Policy> solver(robot->model, m);
  const Eigen::Vector3d g = gravity();
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    const State& s = robot->states[cycle.next()];
    SolveStatus status = solver.compute(s.q, s.qd, s.tau, g, robot->no_wrenches, *task);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(solver.jointAccelerations().data());
    benchmark::ClobberMemory();
  }
  if (solver.info() != SolveStatus::Success) st.SkipWithError("compute returned InvalidInput");
  setCounters(st, robot->model.dof(), m, m > 0 ? solver.policy().rank() : 0);
}

template <typename Policy>
void registerHybrid(const std::string& robot_tag, const Robot* robot, const AccelerationConstraints<double>* task,
                    const std::string& suffix, int repetitions) {
  const std::string name = std::string("HD/") + PolicyName<Policy>::value + "/" + robot_tag + suffix;
  auto* b = benchmark::RegisterBenchmark(name.c_str(), hybridRow<Policy>, robot, task);
  if (repetitions > 0) b->Repetitions(repetitions);
}

inline void fkRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    forwardKinematics(robot->model, ws, robot->states[cycle.next()].q);
    benchmark::DoNotOptimize(ws.x_base.back());
    benchmark::ClobberMemory();
  }
  setCounters(st, robot->model.dof(), 0, -1);
}

inline void rneaRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  Eigen::VectorXd tau(robot->model.dof());
  const Eigen::Vector3d g = gravity();
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    const State& s = robot->states[cycle.next()];
    rnea(robot->model, ws, s.q, s.qd, s.qdd, g, tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
  setCounters(st, robot->model.dof(), 0, -1);
}

inline void crbaRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  Eigen::MatrixXd mass(robot->model.dof(), robot->model.dof());
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    crba(robot->model, ws, robot->states[cycle.next()].q, mass);
    benchmark::DoNotOptimize(mass.data());
    benchmark::ClobberMemory();
  }
  setCounters(st, robot->model.dof(), 0, -1);
}

inline void abaRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  Eigen::VectorXd qdd(robot->model.dof());
  const Eigen::Vector3d g = gravity();
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    const State& s = robot->states[cycle.next()];
    aba(robot->model, ws, s.q, s.qd, s.tau, g, qdd);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
  setCounters(st, robot->model.dof(), 0, -1);
}

inline void registerClassical(const std::string& robot_tag, const Robot* robot, int repetitions) {
  const std::pair<const char*, void (*)(benchmark::State&, const Robot*)> rows[] = {
      {"FK", fkRow}, {"RNEA", rneaRow}, {"CRBA", crbaRow}, {"ABA", abaRow}};
  for (const auto& row : rows) {
    auto* b = benchmark::RegisterBenchmark((std::string(row.first) + "/" + robot_tag).c_str(), row.second, robot);
    if (repetitions > 0) b->Repetitions(repetitions);
  }
}

#ifdef VERESHCHAGIN_BENCH_HAVE_KDL

inline void kdlHybridRow(benchmark::State& st, const Robot* robot, const KdlRobot* kdl,
                         const AccelerationConstraints<double>* task) {
  const int m = rowCount(*task);
  const int n = robot->model.dof();
  const KDL::Vector g = kdlVector(gravity());
  KDL::ChainHdSolver_Vereshchagin solver(kdl->chain, KDL::Twist(-g, KDL::Vector::Zero()), static_cast<unsigned>(m));
  KDL::Jacobian alfa;
  KDL::JntArray beta;
  kdlTipTask(*task, m, alfa, beta);
  KDL::JntArray qdd(static_cast<unsigned>(n)), constraint_tau(static_cast<unsigned>(n));
  Cycle cycle(kdl->q.size());
  int error = 0;
  for (auto _ : st) {
    const std::size_t k = cycle.next();
    error |= solver.CartToJnt(kdl->q[k], kdl->qd[k], qdd, alfa, beta, kdl->no_wrenches, kdl->tau[k], constraint_tau);
    benchmark::DoNotOptimize(qdd.data.data());
    benchmark::ClobberMemory();
  }
  if (error != 0) st.SkipWithError("ChainHdSolver_Vereshchagin::CartToJnt failed");
  setCounters(st, n, m, -1);
}

inline void kdlFdRow(benchmark::State& st, const Robot* robot, const KdlRobot* kdl) {
  const int n = robot->model.dof();
  KDL::ChainFdSolver_RNE solver(kdl->chain, kdlVector(gravity()));
  KDL::JntArray qdd(static_cast<unsigned>(n));
  Cycle cycle(kdl->q.size());
  int error = 0;
  for (auto _ : st) {
    const std::size_t k = cycle.next();
    error |= solver.CartToJnt(kdl->q[k], kdl->qd[k], kdl->tau[k], kdl->no_wrenches, qdd);
    benchmark::DoNotOptimize(qdd.data.data());
    benchmark::ClobberMemory();
  }
  if (error != 0) st.SkipWithError("ChainFdSolver_RNE::CartToJnt failed");
  setCounters(st, n, 0, -1);
}

inline void kdlIdRow(benchmark::State& st, const Robot* robot, const KdlRobot* kdl) {
  const int n = robot->model.dof();
  KDL::ChainIdSolver_RNE solver(kdl->chain, kdlVector(gravity()));
  KDL::JntArray tau(static_cast<unsigned>(n));
  Cycle cycle(kdl->q.size());
  int error = 0;
  for (auto _ : st) {
    const std::size_t k = cycle.next();
    error |= solver.CartToJnt(kdl->q[k], kdl->qd[k], kdl->qdd[k], kdl->no_wrenches, tau);
    benchmark::DoNotOptimize(tau.data.data());
    benchmark::ClobberMemory();
  }
  if (error != 0) st.SkipWithError("ChainIdSolver_RNE::CartToJnt failed");
  setCounters(st, n, 0, -1);
}

inline void registerKdlClassical(const std::string& robot_tag, const Robot* robot, const KdlRobot* kdl, int repetitions) {
  auto* fd = benchmark::RegisterBenchmark(("KDL_FD_RNE/" + robot_tag).c_str(), kdlFdRow, robot, kdl);
  auto* id = benchmark::RegisterBenchmark(("KDL_ID_RNE/" + robot_tag).c_str(), kdlIdRow, robot, kdl);
  if (repetitions > 0) {
    fd->Repetitions(repetitions);
    id->Repetitions(repetitions);
  }
}

inline void registerKdlHybrid(const std::string& robot_tag, const Robot* robot, const KdlRobot* kdl,
                              const AccelerationConstraints<double>* task, const std::string& suffix, int repetitions) {
  auto* b = benchmark::RegisterBenchmark(("KDL_HD/" + robot_tag + suffix).c_str(), kdlHybridRow, robot, kdl, task);
  if (repetitions > 0) b->Repetitions(repetitions);
}

#endif  // VERESHCHAGIN_BENCH_HAVE_KDL

/// Runs Google Benchmark with `defaults` placed before the user's own flags (later flags win, so
/// anything on the command line overrides them).
inline int runWithDefaults(int argc, char** argv, const std::vector<std::string>& defaults) {
  std::vector<std::string> storage(defaults);
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (auto& s : storage) args.push_back(&s[0]);
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  int count = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace vbench
