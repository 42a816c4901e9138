// The soak: N random solves (random chains and trees, random tasks — feasible, singular, duplicated
// rows, more rows than joints, rows on links fixed to the root, infeasible right-hand sides), every
// policy in turn, each followed by the singularity report. Every output must be finite: q̈, ν, the
// constraint torques, unmet, the constraint wrenches, every link's acceleration, and the report's
// spectra and bases. Prints what it saw; exits 1 at the first non-finite number (naming the case) or
// rejected task.
//
//   vereshchagin_soak [solves = 10000] [seed = 1]
//
// ctest runs it with 10,000 solves (solver.soak_10000); run it by hand with 10⁶ (about 40 s on one core).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

struct Tally {
  long solves = 0, full_rank = 0, near_singular = 0, singular = 0, rows = 0;
  double largest_qdd = 0.0, largest_nu = 0.0;
};

bool allFinite(const test::AnySolver& solver, const AccelerationConstraints<double>& constraints,
               const SingularityReport<double>& r, std::string& what) {
  auto check = [&what](bool finite, const char* name) {
    if (!finite && what.empty()) what = name;
    return finite;
  };
  bool ok = check(solver.jointAccelerations().allFinite(), "qdd");
  ok = check(solver.constraintForces().allFinite(), "nu") && ok;
  ok = check(solver.tauConstraint().allFinite(), "tau_constraint") && ok;
  ok = check(solver.unmet().allFinite(), "unmet") && ok;
  for (int k = 0; k < static_cast<int>(constraints.size()); ++k)
    ok = check(solver.constraintWrench(k).toVector().allFinite(), "constraint wrench") && ok;
  const Model<double>& model = solver.model();
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    ok = check(solver.linkAcceleration(l, ReferenceFrame::Base, AccelerationKind::Classical).toVector().allFinite(),
               "link acceleration") &&
         ok;
  ok = check(r.singular_values.allFinite() && r.inverse_effective_masses.allFinite() &&
                  std::isfinite(r.condition_number) && r.lost_combinations.allFinite() && r.unmet.allFinite(),
              "report") &&
       ok;
  for (const auto& d : r.lost_directions) ok = check(d.wrench.toVector().allFinite(), "lost direction") && ok;
  return ok;
}

/// One random task on the model: 1–3 sets, 1–6 rows each, anywhere (the root's links included).
AccelerationConstraints<double> randomTask(const Model<double>& model, test::Random& rng, long k) {
  AccelerationConstraints<double> task;
  const int sets = 1 + static_cast<int>(rng.uniform(0.0, 3.0));
  for (int s = 0; s < sets; ++s) {
    const LinkIndex link(static_cast<int>(rng.uniform(0.0, 1.0) * model.linkCount()) % model.linkCount());
    const int rows = 1 + static_cast<int>(rng.uniform(0.0, k % 3 == 0 ? 6.0 : 2.0));  // mostly few rows
    AccelerationConstraint<double> set = test::randomConstraintSet(
        rng, link, rows, test::frameOf(static_cast<int>(k) + s), test::kindOf(static_cast<int>(k / 3) + s), k % 2 == 0,
        k % 5 == 0 ? 1e3 : 3.0);
    if (rows > 1 && k % 4 == 1) set.directions.col(rows - 1) = set.directions.col(0);  // a duplicated row
    task.push_back(set);
  }
  return task;
}

int run(long solves, std::uint32_t seed) {
  test::Random rng(seed);
  Tally tally;
  const auto start = std::chrono::steady_clock::now();
  const test::PolicyKind policies[] = {test::PolicyKind::Svd, test::PolicyKind::LdltRankOne, test::PolicyKind::Rrqr};
  for (long k = 0; k < solves;) {
    // A new robot every 50 solves: 2–20 links, chain or tree, prismatic, fixed, rotors and tools.
    RandomModelOptions o;
    o.links = 2 + static_cast<int>(rng.uniform(0.0, 19.0));
    o.tree = rng.uniform(0.0, 1.0) < 0.5;
    o.prismatic_fraction = 0.2;
    o.fixed_fraction = 0.15;
    o.rotor_inertia_fraction = 0.3;
    o.tool_frames = static_cast<int>(rng.uniform(0.0, 3.0));
    const std::uint32_t model_seed = seed * 100003u + static_cast<std::uint32_t>(k);
    const Model<double> model = randomModel<double>(o, model_seed);
    for (int j = 0; j < 50 && k < solves; ++j, ++k) {
      test::Problem p = test::randomState(model, rng, static_cast<int>(rng.uniform(0.0, 3.0)));
      if (k % 7 == 0) p.q.setZero();  // aligned axes: often singular
      p.constraints = randomTask(model, rng, k);
      const test::PolicyKind policy = policies[k % 3];
      const auto solver = test::makeSolver(policy, model, constraintRowCount(p.constraints));
      const Status status = solver->compute(p);
      if (!status.ok()) {
        std::printf("solve %ld (model seed %u, %s): rejected: %s\n", k, model_seed, test::policyName(policy).c_str(),
                    describe(status).c_str());
        return 1;
      }
      const SingularityReport<double> report = solver->report(p.constraints);
      std::string what;
      if (!allFinite(*solver, p.constraints, report, what)) {
        std::printf("solve %ld (model seed %u, %s, %d rows): %s is not finite\n", k, model_seed,
                    test::policyName(policy).c_str(), report.constraints, what.c_str());
        return 1;
      }
      ++tally.solves;
      tally.rows += report.constraints;
      if (report.status == CouplingStatus::FullRank) ++tally.full_rank;
      if (report.status == CouplingStatus::NearSingular) ++tally.near_singular;
      if (report.status == CouplingStatus::Singular) ++tally.singular;
      if (model.dof() > 0)
        tally.largest_qdd = std::max(tally.largest_qdd, solver->jointAccelerations().cwiseAbs().maxCoeff());
      if (report.constraints > 0)
        tally.largest_nu = std::max(tally.largest_nu, solver->constraintForces().cwiseAbs().maxCoeff());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak: %ld solves (%ld rows), all outputs finite: %ld full rank, %ld near singular, %ld singular; "
              "largest |qdd| %.3g, largest |nu| %.3g; %.1f s\n",
              tally.solves, tally.rows, tally.full_rank, tally.near_singular, tally.singular, tally.largest_qdd,
              tally.largest_nu, seconds);
  return 0;
}

}  // namespace
}  // namespace vereshchagin

int main(int argc, char** argv) {
  const long solves = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 10000;
  const auto seed = static_cast<std::uint32_t>(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 1);
  if (solves <= 0) {
    std::fprintf(stderr, "usage: vereshchagin_soak [solves > 0] [seed]\n");
    return 2;
  }
  return vereshchagin::run(solves, seed);
}
