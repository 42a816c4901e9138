// A plain driver for profilers (valgrind --tool=callgrind, perf): the KUKA LWR row of
// vereshchagin_bench_kuka, the same -O3 code plus -g, without Google Benchmark's machinery.
//
//   vereshchagin_profile_kuka <svd|svdwarm|ldlt|rrqr|aba> <m: 0..6> <regular|stretched|trajectory> <calls>
//
// svdwarm: Svd with setWarmStart(true). trajectory: the 1 kHz trajectory pool, in order (bench_support.hpp).
// The solver is constructed, its Status checked on every state of the pool, and warmed up first; then
// `calls` solves run inside solveMany(), which is never inlined, so that
// `callgrind --toggle-collect='*solveMany*'` measures exactly the solves.
// benchmarks/profile_kuka.sh runs it under callgrind for the Svd and LdltRankOne policies.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>

#include "bench_support.hpp"
#include "vereshchagin/io/urdf.hpp"

using namespace vbench;

namespace {

template <typename Policy>
__attribute__((noinline)) double solveMany(HybridDynamics<double, Policy>& solver, const std::vector<State>& states,
                                           const AccelerationConstraints<double>& task, const LinkWrenches<double>& none,
                                           long calls) {
  double sum = 0.0;
  for (long c = 0; c < calls; ++c) {
    const State& s = states[static_cast<std::size_t>(c) % states.size()];
    (void)solver.compute(s.q, s.qd, s.tau, gravity(), none, task);  // Status checked once per state in run()
    sum += solver.jointAccelerations()[6];
  }
  return sum;
}

__attribute__((noinline)) double abaMany(const Model<double>& model, Workspace<double>& ws,
                                         const std::vector<State>& states, Eigen::VectorXd& qdd, long calls) {
  double sum = 0.0;
  for (long c = 0; c < calls; ++c) {
    const State& s = states[static_cast<std::size_t>(c) % states.size()];
    (void)aba(model, ws, s.q, s.qd, s.tau, gravity(), qdd);  // Status checked once per state in main()
    sum += qdd[6];
  }
  return sum;
}

template <typename Policy>
constexpr bool isSvd() {
  return std::is_same<Policy, Svd<double>>::value || std::is_same<Policy, Svd<double, 6>>::value;
}

template <typename Policy>
int run(const Model<double>& model, const std::vector<State>& states, int m, long calls, bool warm = false) {
  const AccelerationConstraints<double> task = tipConstraints(model, m);
  HybridDynamics<double, Policy> solver(model, m);
  if constexpr (isSvd<Policy>()) solver.policy().setWarmStart(warm);
  const LinkWrenches<double> none;
  for (const State& s : states) {
    const Status status = solver.compute(s.q, s.qd, s.tau, gravity(), none, task);
    if (!status.ok()) {
      std::fprintf(stderr, "compute failed: %s\n", describe(status).c_str());
      return 1;
    }
  }
  solveMany(solver, states, task, none, 100);  // warm-up (collected too: 100 calls, negligible)
  const double sum = solveMany(solver, states, task, none, calls);
  std::printf("%ld calls, m = %d, rank %d, checksum %.6g", calls, m, m > 0 ? solver.policy().rank() : 0, sum);
  if constexpr (isSvd<Policy>()) {
    if (m > 0) {  // Jacobi sweeps per call over one pass of the pool, in order (outside the collected region)
      long sweeps = 0;
      for (const State& s : states) {
        (void)solver.compute(s.q, s.qd, s.tau, gravity(), none, task);
        sweeps += solver.policy().sweeps();
      }
      std::printf(", %.2f Jacobi sweeps per call", static_cast<double>(sweeps) / static_cast<double>(states.size()));
    }
  }
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s <svd|svdwarm|ldlt|rrqr|svd6|svdwarm6|ldlt6|rrqr6|aba> <m: 0..6> <regular|stretched|trajectory> <calls>\n",
                 argv[0]);
    return 2;
  }
  const std::string policy = argv[1];
  const int m = std::atoi(argv[2]);
  const std::string pool = argv[3];
  const long calls = std::atol(argv[4]);
  if (m < 0 || m > 6 || calls <= 0 || (pool != "regular" && pool != "stretched" && pool != "trajectory")) return 2;
  const Model<double> model = loadUrdfFile(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/kuka_lwr.urdf");
  const std::vector<State> states = pool == "trajectory" ? kukaTrajectory() : kukaStates(pool == "stretched");
  if (policy == "svd") return run<Svd<double>>(model, states, m, calls);
  if (policy == "svdwarm") return run<Svd<double>>(model, states, m, calls, true);
  if (policy == "ldlt") return run<LdltRankOne<double>>(model, states, m, calls);
  if (policy == "rrqr") return run<Rrqr<double>>(model, states, m, calls);
  // At most six rows fixed at compile time (HybridDynamics<double, Policy<double, 6>>).
  if (policy == "svd6") return run<Svd<double, 6>>(model, states, m, calls);
  if (policy == "svdwarm6") return run<Svd<double, 6>>(model, states, m, calls, true);
  if (policy == "ldlt6") return run<LdltRankOne<double, 6>>(model, states, m, calls);
  if (policy == "rrqr6") return run<Rrqr<double, 6>>(model, states, m, calls);
  if (policy == "aba") {
    Workspace<double> ws(model);
    Eigen::VectorXd qdd(7);
    for (const State& s : states) {
      const Status status = aba(model, ws, s.q, s.qd, s.tau, gravity(), qdd);
      if (!status.ok()) {
        std::fprintf(stderr, "aba failed: %s\n", describe(status).c_str());
        return 1;
      }
    }
    abaMany(model, ws, states, qdd, 100);
    std::printf("%ld calls of aba, checksum %.6g\n", calls, abaMany(model, ws, states, qdd, calls));
    return 0;
  }
  std::fprintf(stderr, "unknown policy '%s'\n", policy.c_str());
  return 2;
}
