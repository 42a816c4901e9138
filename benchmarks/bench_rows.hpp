#pragma once
// The timed rows, shared by both programs. Each row: set-up (solver or workspace construction, outputs
// sized) outside the loop, and one untimed call on every state of the pool whose Status must be ok (a
// call whose inputs are rejected computes nothing, so it must not be timed); the loop then cycles
// through the pool, discards the (already checked) Status and keeps the outputs alive with
// benchmark::DoNotOptimize. Counters: n (segments), m (constraint rows), rank (of the coupling
// matrix at the last state), t_per_seg (CPU time per call divided by n, in seconds), and for Svd
// sweeps (Jacobi sweeps per call over one pass of the pool, in order, after the timed loop).
// "SvdWarm" rows are Svd with setWarmStart(true).

#include <string>
#include <type_traits>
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
// At most six rows, fixed at compile time (the solver's tip-task fast path; rows named "<policy>6").
template <>
struct PolicyName<Svd<double, 6>> {
  static constexpr const char* value = "Svd6";
};
template <>
struct PolicyName<LdltRankOne<double, 6>> {
  static constexpr const char* value = "LdltRankOne6";
};
template <>
struct PolicyName<Rrqr<double, 6>> {
  static constexpr const char* value = "Rrqr6";
};

/// rank < 0: not reported (KDL does not say what it dropped).
inline void setCounters(benchmark::State& st, int n, int m, int rank) {
  st.counters["n"] = n;
  st.counters["m"] = m;
  if (rank >= 0) st.counters["rank"] = rank;
  st.counters["t_per_seg"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Runs `call(state)` once on every state of the robot's pool, before the timed loop: false (and the row
/// marked as an error, with the reason) when one of them does not return ok.
template <typename Call>
bool inputsAccepted(benchmark::State& st, const Robot* robot, Call&& call) {
  for (const State& s : robot->states) {
    const Status status = call(s);
    if (!status.ok()) {
      st.SkipWithError(("input rejected: " + describe(status)).c_str());
      return false;
    }
  }
  return true;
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
void hybridRow(benchmark::State& st, const Robot* robot, const AccelerationConstraints<double>* task, bool warm) {
  const int m = rowCount(*task);
  HybridDynamics<double, Policy> solver(robot->model, m);
  constexpr bool kSvd = std::is_same<Policy, Svd<double>>::value || std::is_same<Policy, Svd<double, 6>>::value;
  if constexpr (kSvd) solver.policy().setWarmStart(warm);
  const Eigen::Vector3d g = gravity();
  const auto solve = [&](const State& s) { return solver.compute(s.q, s.qd, s.tau, g, robot->no_wrenches, *task); };
  if (!inputsAccepted(st, robot, solve)) return;
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    const State& s = robot->states[cycle.next()];
    // The Status was checked on every state of the pool before the loop.
    (void)solver.compute(s.q, s.qd, s.tau, g, robot->no_wrenches, *task);
    benchmark::DoNotOptimize(solver.jointAccelerations().data());
    benchmark::ClobberMemory();
  }
  if (!solver.info().ok()) st.SkipWithError(("compute failed: " + describe(solver.info())).c_str());
  setCounters(st, robot->model.dof(), m, m > 0 ? solver.policy().rank() : 0);
  if constexpr (kSvd) {
    if (m > 0) {
      long sweeps = 0;
      for (const State& s : robot->states) {
        (void)solver.compute(s.q, s.qd, s.tau, g, robot->no_wrenches, *task);  // checked before the loop
        sweeps += solver.policy().sweeps();
      }
      st.counters["sweeps"] = static_cast<double>(sweeps) / static_cast<double>(robot->states.size());
    }
  }
}

/// warm: Svd only, with setWarmStart(true) (row name "SvdWarm").
template <typename Policy>
void registerHybrid(const std::string& robot_tag, const Robot* robot, const AccelerationConstraints<double>* task,
                    const std::string& suffix, int repetitions, bool warm = false) {
  const std::string name =
      std::string("HD/") + PolicyName<Policy>::value + (warm ? "Warm" : "") + "/" + robot_tag + suffix;
  auto* b = benchmark::RegisterBenchmark(name.c_str(), hybridRow<Policy>, robot, task, warm);
  if (repetitions > 0) b->Repetitions(repetitions);
}

inline void fkRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  if (!inputsAccepted(st, robot, [&](const State& s) { return forwardKinematics(robot->model, ws, s.q); })) return;
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    (void)forwardKinematics(robot->model, ws, robot->states[cycle.next()].q);  // Status checked before the loop
    benchmark::DoNotOptimize(ws.x_base.back());
    benchmark::ClobberMemory();
  }
  setCounters(st, robot->model.dof(), 0, -1);
}

inline void rneaRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  Eigen::VectorXd tau(robot->model.dof());
  const Eigen::Vector3d g = gravity();
  const auto call = [&](const State& s) { return rnea(robot->model, ws, s.q, s.qd, s.qdd, g, tau); };
  if (!inputsAccepted(st, robot, call)) return;
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    const State& s = robot->states[cycle.next()];
    (void)rnea(robot->model, ws, s.q, s.qd, s.qdd, g, tau);  // Status checked before the loop
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
  setCounters(st, robot->model.dof(), 0, -1);
}

inline void crbaRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  Eigen::MatrixXd mass(robot->model.dof(), robot->model.dof());
  if (!inputsAccepted(st, robot, [&](const State& s) { return crba(robot->model, ws, s.q, mass); })) return;
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    (void)crba(robot->model, ws, robot->states[cycle.next()].q, mass);  // Status checked before the loop
    benchmark::DoNotOptimize(mass.data());
    benchmark::ClobberMemory();
  }
  setCounters(st, robot->model.dof(), 0, -1);
}

inline void abaRow(benchmark::State& st, const Robot* robot) {
  Workspace<double> ws(robot->model);
  Eigen::VectorXd qdd(robot->model.dof());
  const Eigen::Vector3d g = gravity();
  const auto call = [&](const State& s) { return aba(robot->model, ws, s.q, s.qd, s.tau, g, qdd); };
  if (!inputsAccepted(st, robot, call)) return;
  Cycle cycle(robot->states.size());
  for (auto _ : st) {
    const State& s = robot->states[cycle.next()];
    (void)aba(robot->model, ws, s.q, s.qd, s.tau, g, qdd);  // Status checked before the loop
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
