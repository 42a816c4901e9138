// Svd::setWarmStart (policy/svd.hpp, policy/one_sided_jacobi_svd.hpp): off by default, and then a reused
// solver stays bit-identical to a fresh one; on, every output agrees with the cold (fresh) solve to
// rounding — on a smooth 1 kHz KUKA LWR trajectory into and out of the stretched pose q = 0, and on
// random jumps between regular, near-stretched and stretched poses — with identical ranks and status,
// singular calls bit for bit, and far fewer Jacobi sweeps on the trajectory. compute() still allocates
// nothing; a non-finite call does not poison the next; V does not drift from orthogonality over a long
// run; a call whose R̃ is far from the previous one is decomposed cold, bit for bit a fresh solver's.
// (With AutoDiff scalars: svd_warm_start_autodiff_test.cpp.) And which decomposition a cold call runs:
// from the rows of R̃ when the task is of full rank, from its columns otherwise.
//
// Tolerances. Both solves are backward-stable SVDs of the same R̃ (every step an exact rotation, the
// same stopping test), so they differ by rounding: the singular values by a few eps·σ_max, the solve
// ν = S⁻¹ Ṽ Σ̃⁻² Ṽᵀ S⁻¹ r by a few eps·κ relative (κ = λ̃_max / λ̃_min of the kept part, the condition
// of that solve), and q̈ by as much as ν moves it, through wᵢᵀν / Dᵢ at each of the n = 7 joints. The
// bounds below are 64 eps (σ), 64 eps · κ (ν) and 7 · 64 eps · κ (q̈), a margin of 4 to 8 over the worst
// seen (stated at each check). Singular calls are decomposed cold, and must be bit-identical.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "support/no_allocation.hpp"
#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
using Solver = HybridDynamics<double, Svd<double>>;

/// The benchmarks' trajectory pool (benchmarks/bench_support.hpp, kukaTrajectory), `samples` of the
/// 2000 1-ms samples of its 2 s period: q = 0 exactly at sample 1000.
struct Sample {
  Eigen::VectorXd q, qd, tau;
};
std::vector<Sample> kukaTrajectory(int first, int count) {
  const double pi = 3.14159265358979323846, w = pi;  // w = 2π / (2 s)
  const double bent[7] = {0.4, 1.0, -0.5, -1.2, 0.6, 0.9, -0.3};
  std::vector<Sample> samples;
  for (int k = first; k < first + count; ++k) {
    const double phase = pi * (2.0 * k / 2000);
    const double c = 0.5 * (1.0 + std::cos(phase)), dc = -0.5 * w * std::sin(phase);
    Sample s{Eigen::VectorXd(7), Eigen::VectorXd(7), Eigen::VectorXd(7)};
    for (int j = 0; j < 7; ++j) {
      const double d = bent[j] + 0.3 * std::sin(3.0 * phase + j), dd = 0.9 * w * std::cos(3.0 * phase + j);
      s.q[j] = c * d;
      s.qd[j] = dc * d + c * dd;
      s.tau[j] = 5.0 * std::sin(phase + j);
    }
    samples.push_back(s);
  }
  return samples;
}

AccelerationConstraints<double> tipTask(const Model<double>& model, int rows) {
  AccelerationConstraint<double> set;
  set.link = model.linkIndex("link_7");
  set.frame = ReferenceFrame::BaseAligned;
  set.directions = Matrix6X<double>::Identity(6, 6).leftCols(rows);
  set.acceleration_energy = Eigen::VectorXd::Zero(rows);
  return {set};
}

/// The worst normalised differences of a run, to print and to bound.
struct Worst {
  double sigma = 0, nu = 0, qdd = 0;
  int calls = 0, singular = 0;
  long cold_sweeps = 0, warm_sweeps = 0;
  long identity_sweeps = 0;  // the Jacobi from the columns (compute(), cyclic order) started from V = I
};

/// One state, solved by the warm solver (its history is whatever came before) and by a fresh cold one.
void compareWithCold(Solver& warm, const Model<double>& model, const Sample& s, const AccelerationConstraints<double>& task,
                     Worst& worst) {
  const int m = constraintRowCount(task);
  Solver cold(model, m);
  const Eigen::Vector3d g(0, 0, -9.81);
  ASSERT_TRUE(warm.compute(s.q, s.qd, s.tau, g, {}, task).ok());
  ASSERT_TRUE(cold.compute(s.q, s.qd, s.tau, g, {}, task).ok());
  const Svd<double>& pw = warm.policy();
  const Svd<double>& pc = cold.policy();
  ASSERT_EQ(pw.rank(), pc.rank()) << "q = " << s.q.transpose();
  ASSERT_EQ(pw.info(), pc.info()) << "q = " << s.q.transpose();
  ++worst.calls;
  worst.cold_sweeps += pc.sweeps();
  worst.warm_sweeps += pw.sweeps();
  {
    // R̃ = R with unit columns: what the policy decomposes, to rounding.
    MatrixX<double> scaled = pc.squareRootFactor();
    for (int j = 0; j < m; ++j) scaled.col(j).normalize();
    detail::OneSidedJacobiSvd<double> from_identity;
    from_identity.resize(m);
    worst.identity_sweeps += from_identity.compute(scaled);
  }
  const Eigen::VectorXd& lw = pw.scaledEigenvalues();
  const Eigen::VectorXd& lc = pc.scaledEigenvalues();
  // σ̃ = √λ̃: compared in units of σ̃_max.
  const double sigma_max = std::sqrt(lc[0]);
  for (int j = 0; j < m; ++j)
    worst.sigma = std::max(worst.sigma, std::abs(std::sqrt(lw[j]) - std::sqrt(lc[j])) / (kEps * sigma_max));
  const int rank = pc.rank();
  const double kappa = lc[0] / lc[rank - 1];
  const Eigen::VectorXd& nw = warm.constraintForces();
  const Eigen::VectorXd& nc = cold.constraintForces();
  worst.nu = std::max(worst.nu, (nw - nc).cwiseAbs().maxCoeff() / (kEps * kappa * std::max(1.0, nc.cwiseAbs().maxCoeff())));
  const Eigen::VectorXd& qw = warm.jointAccelerations();
  const Eigen::VectorXd& qc = cold.jointAccelerations();
  // q̈ inherits ν's rounding through wᵀν / D: measured against the larger of the two.
  const double size = std::max({1.0, qc.cwiseAbs().maxCoeff(), nc.cwiseAbs().maxCoeff()});
  worst.qdd = std::max(worst.qdd, (qw - qc).cwiseAbs().maxCoeff() / (kEps * kappa * size));
  if (rank < m) {
    // A singular call is decomposed cold: bit for bit a fresh solver's.
    ++worst.singular;
    EXPECT_EQ(pw.scaledEigenvalues(), pc.scaledEigenvalues());
    EXPECT_EQ(pw.lostCombinations(), pc.lostCombinations());
    EXPECT_EQ(nw, nc);
    EXPECT_EQ(qw, qc);
  }
}

/// A random state: q ∈ [−2, 2), q̇ ∈ [−1, 1), τ ∈ [−5, 5).
Sample randomPose(test::Random& rng) {
  Sample s{Eigen::VectorXd(7), Eigen::VectorXd(7), Eigen::VectorXd(7)};
  for (int j = 0; j < 7; ++j) {
    s.q[j] = rng.uniform(-2.0, 2.0);
    s.qd[j] = rng.uniform();
    s.tau[j] = rng.uniform(-5.0, 5.0);
  }
  return s;
}

void expectWithinRounding(const Worst& w) {
  // Worst seen on the trajectory (the random jumps are beyond the warm start's reach, so cold: 0).
  EXPECT_LE(w.sigma, 64.0);    // worst seen: 8.5
  EXPECT_LE(w.nu, 64.0);       // worst seen: 8.4
  EXPECT_LE(w.qdd, 7 * 64.0);  // q̈_i gathers ν's rounding along the chain (7 joints); worst seen: 110
}

TEST(SvdWarmStart, OffByDefaultAndThenAReusedSolverIsBitIdenticalToAFreshOne) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const AccelerationConstraints<double> task = tipTask(model, 6);
  Solver reused(model, 6);
  EXPECT_FALSE(reused.policy().warmStart());
  for (const Sample& s : kukaTrajectory(990, 20)) {
    Solver fresh(model, 6);
    ASSERT_TRUE(reused.compute(s.q, s.qd, s.tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
    ASSERT_TRUE(fresh.compute(s.q, s.qd, s.tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
    EXPECT_EQ(reused.jointAccelerations(), fresh.jointAccelerations());
    EXPECT_EQ(reused.constraintForces(), fresh.constraintForces());
    EXPECT_EQ(reused.policy().scaledEigenvalues(), fresh.policy().scaledEigenvalues());
    EXPECT_EQ(reused.policy().sweeps(), fresh.policy().sweeps());
  }
}

TEST(SvdWarmStart, TrajectoryThroughTheStretchedPoseMatchesColdToRounding) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  for (int m : {3, 6}) {
    SCOPED_TRACE("m = " + std::to_string(m));
    const AccelerationConstraints<double> task = tipTask(model, m);
    Solver warm(model, m);
    warm.policy().setWarmStart(true);
    EXPECT_TRUE(warm.policy().warmStart());
    Worst worst;
    // 1.2 s of the trajectory: the regular region, into q = 0 (sample 1000) and out again.
    for (const Sample& s : kukaTrajectory(400, 1200)) {
      compareWithCold(warm, model, s, task, worst);
      if (testing::Test::HasFatalFailure()) return;
    }
    std::printf("m = %d: worst |Δσ̃|/(eps σ̃max) %.2g, |Δν|/(eps κ |ν|) %.2g, |Δq̈|/(eps κ max(|q̈|, |ν|)) %.2g; "
                "%d singular calls; sweeps per call cold %.2f, warm %.2f, from V = I %.2f\n",
                m, worst.sigma, worst.nu, worst.qdd, worst.singular, double(worst.cold_sweeps) / worst.calls,
                double(worst.warm_sweeps) / worst.calls, double(worst.identity_sweeps) / worst.calls);
    expectWithinRounding(worst);
    EXPECT_GE(worst.singular, 1);  // q = 0 was reached (rank 1 for m = 3, 3 for m = 6)
    // The point of it: on a 1 kHz trajectory the sweeps of the Jacobi it starts drop from six or seven
    // (m = 6; about five for m = 3) to about four, and it takes fewer than the cold solver, which
    // decomposes R̃ from its rows (about four sweeps for m = 3, six for m = 6 near the stretched pose).
    EXPECT_LE(double(worst.warm_sweeps) / worst.calls, 4.5);
    EXPECT_GE(double(worst.identity_sweeps - worst.warm_sweeps) / worst.calls, 1.5);
    EXPECT_GE(double(worst.cold_sweeps - worst.warm_sweeps) / worst.calls, m == 3 ? 0.75 : 1.5);
  }
}

TEST(SvdWarmStart, StretchedPoseHasTheColdRankAndLostDirections) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const AccelerationConstraints<double> task = tipTask(model, 6);
  Solver warm(model, 6);
  warm.policy().setWarmStart(true);
  Worst worst;
  // 999: 1e-6 rad from stretched; 1000: q = 0 exactly; then again from a regular pose straight into it.
  const std::vector<Sample> near = kukaTrajectory(998, 3), regular = kukaTrajectory(0, 1);
  for (const Sample& s : {near[0], near[1], near[2], regular[0], near[2], near[1]}) {
    compareWithCold(warm, model, s, task, worst);
    if (testing::Test::HasFatalFailure()) return;
  }
  EXPECT_EQ(worst.singular, 5);  // 998 has rank 5, 999 rank 4, q = 0 rank 3
  expectWithinRounding(worst);
  const Sample& stretched = near[2];
  ASSERT_TRUE(stretched.q.isZero(0.0));
  ASSERT_TRUE(warm.compute(stretched.q, stretched.qd, stretched.tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
  EXPECT_EQ(warm.policy().rank(), 3);
  EXPECT_EQ(warm.policy().info(), CouplingStatus::Singular);
}

// A random jump lies beyond Svd::kWarmStartReach, so these calls are decomposed cold, which must hold
// through every kind of pose (before the reach, they were warm and agreed to rounding: worst 7.7 eps in
// σ̃, 17 eps κ in ν, 87 in q̈).
TEST(SvdWarmStart, RandomJumpsMatchColdToRounding) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  test::Random rng(1313);
  for (int m : {3, 6}) {
    SCOPED_TRACE("m = " + std::to_string(m));
    const AccelerationConstraints<double> task = tipTask(model, m);
    Solver warm(model, m);
    warm.policy().setWarmStart(true);
    Worst worst;
    for (int k = 0; k < 300; ++k) {
      Sample s = randomPose(rng);
      const int kind = k % 5;  // regular, regular, near-stretched (bending joints ~1e-4), stretched, a twisted stretch
      if (kind == 2)
        for (int j : {1, 3, 5}) s.q[j] *= 1e-4;
      if (kind == 3) s.q.setZero();
      if (kind == 4)
        for (int j : {1, 3, 5}) s.q[j] = 0.0;
      compareWithCold(warm, model, s, task, worst);
      if (testing::Test::HasFatalFailure()) return;
    }
    std::printf("m = %d: worst |Δσ̃|/(eps σ̃max) %.2g, |Δν|/(eps κ |ν|) %.2g, |Δq̈|/(eps κ max(|q̈|, |ν|)) %.2g; "
                "%d singular calls; sweeps per call cold %.2f, warm %.2f, from V = I %.2f\n",
                m, worst.sigma, worst.nu, worst.qdd, worst.singular, double(worst.cold_sweeps) / worst.calls,
                double(worst.warm_sweeps) / worst.calls, double(worst.identity_sweeps) / worst.calls);
    expectWithinRounding(worst);
    EXPECT_GE(worst.singular, 120);  // every stretched and twisted-stretched pose (and maybe a near one)
  }
}

/// R̃ = R S⁻¹ exactly as the policy forms it (upper triangle).
MatrixX<double> scaledFactor(const Svd<double>& policy) {
  const int m = policy.rows();
  MatrixX<double> scaled = MatrixX<double>::Zero(m, m);
  for (int j = 0; j < m; ++j) {
    const double inverse = 1.0 / policy.scaling()[j];
    for (int i = 0; i <= j; ++i) scaled(i, j) = policy.squareRootFactor()(i, j) * inverse;
  }
  return scaled;
}

// The warm start reaches only Svd::kWarmStartReach: a call whose R̃ is farther from the previous call's
// is decomposed as by a fresh solver, bit for bit (the previous V would save no sweep there), and a
// call within reach starts warm, agrees with the cold solve to rounding and takes fewer sweeps.
// Steps of 1, 40 and 160 ms along the trajectory, and random poses, give both kinds.
TEST(SvdWarmStart, OnlyACallWithinReachStartsWarmAFartherOneIsColdBitForBit) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const AccelerationConstraints<double> task = tipTask(model, 6);
  const Eigen::Vector3d g(0, 0, -9.81);
  const std::vector<Sample> trajectory = kukaTrajectory(0, 2000);
  std::vector<Sample> samples;
  for (int k = 0; k < 2000; k += 160) samples.push_back(trajectory[k]);
  for (int k = 100; k < 900; k += 40) samples.push_back(trajectory[k]);
  for (int k = 1100; k < 1200; ++k) samples.push_back(trajectory[k]);
  test::Random rng(77);
  for (int k = 0; k < 40; ++k) samples.push_back(randomPose(rng));
  Solver warm(model, 6);
  warm.policy().setWarmStart(true);
  MatrixX<double> previous;
  bool previous_singular = true;
  int far = 0, near = 0;
  long near_warm_sweeps = 0, near_cold_sweeps = 0;
  for (const Sample& s : samples) {
    Solver cold(model, 6);
    ASSERT_TRUE(warm.compute(s.q, s.qd, s.tau, g, {}, task).ok());
    ASSERT_TRUE(cold.compute(s.q, s.qd, s.tau, g, {}, task).ok());
    const MatrixX<double> scaled = scaledFactor(cold.policy());
    const double distance = previous.size() == 0 ? 1e300 : (scaled - previous).norm();
    const bool from_a_regular_call = !previous_singular;
    previous = scaled;
    previous_singular = cold.policy().rank() < 6;
    ASSERT_GT(std::abs(distance - Svd<double>::kWarmStartReach), 1e-9);  // no call on the edge of the reach
    if (distance > Svd<double>::kWarmStartReach) {
      ++far;
      EXPECT_EQ(warm.policy().sweeps(), cold.policy().sweeps()) << "distance " << distance;
      EXPECT_EQ(warm.policy().scaledEigenvalues(), cold.policy().scaledEigenvalues());
      EXPECT_EQ(warm.constraintForces(), cold.constraintForces());
      EXPECT_EQ(warm.jointAccelerations(), cold.jointAccelerations());
    } else if (from_a_regular_call && cold.policy().rank() == 6) {
      ++near;
      near_warm_sweeps += warm.policy().sweeps();
      near_cold_sweeps += cold.policy().sweeps();
      // Warm, and the same to rounding (the bound of expectWithinRounding for ν).
      const Eigen::VectorXd& lc = cold.policy().scaledEigenvalues();
      const Eigen::VectorXd& nc = cold.constraintForces();
      EXPECT_EQ(warm.policy().info(), cold.policy().info());
      EXPECT_LE((warm.constraintForces() - nc).cwiseAbs().maxCoeff(),
                64 * kEps * (lc[0] / lc[5]) * std::max(1.0, nc.cwiseAbs().maxCoeff()));
    }
  }
  std::printf("%d calls farther than the reach, %d within it: sweeps per call there warm %.2f, cold %.2f\n", far, near,
              double(near_warm_sweeps) / near, double(near_cold_sweeps) / near);
  EXPECT_GE(far, 50);  // the strides of 160 and 40 ms and every random pose
  EXPECT_GE(near, 80);
  EXPECT_GE(double(near_cold_sweeps - near_warm_sweeps) / near, 1.0);
}

TEST(SvdWarmStart, ComputeAllocatesNothing) {
  if (!test::countsMalloc()) GTEST_SKIP() << "malloc is not counted on this platform";
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const AccelerationConstraints<double> task = tipTask(model, 6);
  Solver warm(model, 6);
  warm.policy().setWarmStart(true);
  const std::vector<Sample> samples = kukaTrajectory(985, 30);  // regular, singular near q = 0 and at it, and out
  const Eigen::Vector3d g(0, 0, -9.81);
  const LinkWrenches<double> none;
  ASSERT_TRUE(warm.compute(samples[0].q, samples[0].qd, samples[0].tau, g, none, task).ok());
  bool all_ok = true;
  test::NoAllocationGuard guard;
  for (const Sample& s : samples) all_ok = warm.compute(s.q, s.qd, s.tau, g, none, task).ok() && all_ok;
  const std::size_t allocations = guard.stop();
  EXPECT_TRUE(all_ok);
  EXPECT_EQ(allocations, 0u);
  EXPECT_LT(warm.policy().sweeps(), 6);  // it did warm-start (the cold solve of this pose takes 6)
}

// The m × m copy of R̃ that the warm start compares with exists only while it is on: a cold solver
// does not carry it (2 MB at m = 500), turning the warm start on allocates it once, and with a
// compile-time maximum of rows it is on the stack either way.
TEST(SvdWarmStart, OnlyTheWarmStartHoldsThePreviousFactor) {
  if (!test::countsMalloc()) GTEST_SKIP() << "malloc is not counted on this platform";
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  Solver solver(model, 6);
  auto allocationsOf = [](auto&& action) {
    test::NoAllocationGuard guard;
    action();
    return guard.stop();
  };
  EXPECT_EQ(allocationsOf([&] { solver.policy().setWarmStart(true); }), 1u);
  EXPECT_EQ(allocationsOf([&] { solver.policy().setWarmStart(true); }), 0u);   // already there
  EXPECT_EQ(allocationsOf([&] { solver.policy().setWarmStart(false); }), 0u);  // freed
  EXPECT_EQ(allocationsOf([&] { solver.policy().setWarmStart(true); }), 1u);
  HybridDynamics<double, Svd<double, 6>> fixed(model, 6);
  EXPECT_EQ(allocationsOf([&] { fixed.policy().setWarmStart(true); }), 0u);
  // And a solver copied while cold allocates one block fewer than one copied while warm.
  const std::size_t copy_warm = allocationsOf([&] { const Solver copy(solver); });
  solver.policy().setWarmStart(false);
  const std::size_t copy_cold = allocationsOf([&] { const Solver copy(solver); });
  EXPECT_EQ(copy_warm, copy_cold + 1);
}

// --- the decomposition itself ---------------------------------------------------------------------------

using Jacobi = detail::OneSidedJacobiSvd<double>;

/// An upper-triangular factor that turns slowly with t.
Eigen::MatrixXd slowlyTurning(int m, double t) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = i; j < m; ++j) a(i, j) = std::sin(1.0 + 0.7 * i + 1.3 * j + t * (1.0 + 0.1 * i * j)) + (i == j ? 2.0 : 0.0);
  return a;
}

TEST(SvdWarmStart, VStaysOrthogonalOverALongRun) {
  // Every warm call multiplies the previous V by more rotations; without re-orthonormalising it, their
  // rounding would accumulate call after call. 20000 calls of 1 ms: V stays orthogonal to rounding.
  const int m = 6;
  Jacobi svd, cold;
  svd.resize(m);
  cold.resize(m);
  double worst_orthogonality = 0, worst_sigma = 0;
  long sweeps = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::MatrixXd a = slowlyTurning(m, 1e-3 * k);
    sweeps += svd.computeWarm(a, true);
    const Eigen::MatrixXd& v = svd.matrixV();
    worst_orthogonality = std::max(worst_orthogonality, (v.transpose() * v - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff());
    if (k % 1000 == 0) {
      cold.compute(a);
      worst_sigma = std::max(worst_sigma, (svd.singularValues() - cold.singularValues()).cwiseAbs().maxCoeff() / cold.singularValues()[0]);
    }
  }
  EXPECT_LE(worst_orthogonality, 16 * kEps);  // worst seen: 4.4e-16
  EXPECT_LE(worst_sigma, 16 * kEps);          // worst seen: 4.4e-16
  EXPECT_LE(double(sweeps) / 20000, 4.5);
}

TEST(SvdWarmStart, ANonFiniteCallDoesNotPoisonTheNext) {
  const int m = 4;
  Jacobi warm, cold;
  warm.resize(m);
  cold.resize(m);
  const Eigen::MatrixXd a = slowlyTurning(m, 0.0);
  warm.computeWarm(a, true);
  Eigen::MatrixXd bad = a;
  bad(0, 1) = std::numeric_limits<double>::infinity();
  warm.computeWarm(bad, true);  // V may come out non-finite here
  const Eigen::MatrixXd b = slowlyTurning(m, 0.01);
  warm.computeWarm(b, true);
  cold.compute(b);
  EXPECT_TRUE(warm.matrixV().allFinite());
  EXPECT_LE((warm.singularValues() - cold.singularValues()).cwiseAbs().maxCoeff(), 16 * kEps * cold.singularValues()[0]);
}

TEST(SvdWarmStart, WithoutAPreviousCallOrAfterForgettingItIsTheColdDecompositionBitForBit) {
  const int m = 5;
  const Eigen::MatrixXd a = slowlyTurning(m, 0.3), b = slowlyTurning(m, 0.31);
  Jacobi warm, cold;
  warm.resize(m);
  cold.resize(m);
  EXPECT_EQ(warm.computeWarm(a, true), cold.compute(a));
  EXPECT_EQ(warm.singularValues(), cold.singularValues());
  EXPECT_EQ(warm.matrixV(), cold.matrixV());
  EXPECT_LT(warm.computeWarm(b, true), cold.compute(b));  // the warm start itself
  warm.forgetPrevious();
  EXPECT_EQ(warm.computeWarm(b, true), cold.compute(b));
  EXPECT_EQ(warm.matrixV(), cold.matrixV());
  // setWarmStart(false) on the policy is the cold path: same bits as a policy that never had it on.
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const AccelerationConstraints<double> task = tipTask(model, 6);
  Solver toggled(model, 6), plain(model, 6);
  const std::vector<Sample> samples = kukaTrajectory(100, 3);
  toggled.policy().setWarmStart(true);
  ASSERT_TRUE(toggled.compute(samples[0].q, samples[0].qd, samples[0].tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
  ASSERT_TRUE(toggled.compute(samples[1].q, samples[1].qd, samples[1].tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
  toggled.policy().setWarmStart(false);
  ASSERT_TRUE(toggled.compute(samples[2].q, samples[2].qd, samples[2].tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
  ASSERT_TRUE(plain.compute(samples[2].q, samples[2].qd, samples[2].tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
  EXPECT_EQ(toggled.jointAccelerations(), plain.jointAccelerations());
  EXPECT_EQ(toggled.constraintForces(), plain.constraintForces());
}

// Which decomposition the cold policy ran (policy/svd.hpp): R̃ from its rows for a full-rank task, from
// its columns (the original algorithm, bit for bit) for a near-singular or singular one. R̃ is rebuilt
// exactly as the policy builds it, and each call's λ̃ must be the chosen decomposition's, bit for bit.
TEST(SvdDecomposition, FullRankFromTheRowsNearSingularAndSingularFromTheColumns) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  const AccelerationConstraints<double> task = tipTask(model, 6);
  Solver solver(model, 6);
  int seen[3] = {0, 0, 0};
  // Through the stretched pose q = 0 (sample 1000): regular, near-singular and singular calls.
  for (const Sample& s : kukaTrajectory(700, 301)) {
    ASSERT_TRUE(solver.compute(s.q, s.qd, s.tau, Eigen::Vector3d(0, 0, -9.81), {}, task).ok());
    const Svd<double>& policy = solver.policy();
    const MatrixX<double> scaled = scaledFactor(policy);
    const CouplingStatus status = policy.info();
    detail::OneSidedJacobiSvd<double> reference;
    reference.resize(6);
    if (status == CouplingStatus::FullRank)
      reference.computeFromRows(scaled);
    else
      reference.compute(scaled);
    EXPECT_EQ(policy.scaledEigenvalues(), reference.singularValues().cwiseAbs2().eval())
        << "status " << couplingStatusName(status) << ", q = " << s.q.transpose();
    ++seen[static_cast<int>(status)];
  }
  EXPECT_GE(seen[0], 1) << "no full-rank call";
  EXPECT_GE(seen[1], 1) << "no near-singular call";
  EXPECT_GE(seen[2], 1) << "no singular call";
  std::printf("full rank %d, near singular %d, singular %d calls\n", seen[0], seen[1], seen[2]);
}

}  // namespace
}  // namespace vereshchagin
