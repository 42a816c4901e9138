// Singularity diagnostics: the rank the solver's policies reveal equals rank(AᵀJ) from the geometric
// Jacobian on many random and constructed singular tasks; the report's KUKA case; lost directions
// produce no joint torque; feasible tasks leave nothing unmet; behaviour on a walk into the elbow
// singularity; on the two-armed torso (a tree), which constraint set lost which directions.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/SVD>

#include "support/random.hpp"
#include "support/solver_test_support.hpp"
#include "support/status_assertions.hpp"
#include "vereshchagin/diagnostics/words.hpp"
#include "vereshchagin/io/urdf.hpp"
#include "vereshchagin/precompiled.hpp"

namespace {

using namespace vereshchagin;
using test::isOk;
using test::constraintJacobian;
using test::referenceRank;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const Vector3<double> kGravity(0, 0, -9.81);

Model<double> kuka() { return loadUrdfFile(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/kuka_lwr.urdf"); }

AccelerationConstraint<double> constraintSet(LinkIndex link, ReferenceFrame frame, const MatrixXd& directions) {
  AccelerationConstraint<double> c;
  c.link = link;
  c.frame = frame;
  c.directions = directions;
  c.acceleration_energy = VectorXd::Zero(directions.cols());
  return c;
}

struct Case {
  Model<double> model;
  VectorXd q, qd, tau;
  AccelerationConstraints<double> sets;
};

// Random and constructed-singular cases, deterministic from the index.
Case makeCase(int index, const Model<double>& lwr) {
  test::Random rng(1000u + static_cast<std::uint32_t>(index));
  const int kind = index % 6;
  Case c{lwr, VectorXd(), VectorXd(), VectorXd(), {}};
  if (kind <= 2) {  // random chains or trees, generic (0), duplicated directions (1), more rows than joints (2)
    RandomModelOptions options;
    options.links = kind == 2 ? 2 + index % 3 : 3 + index % 10;
    options.tree = index % 4 == 3;
    options.tool_frames = 1;
    c.model = randomModel<double>(options, 77u + static_cast<std::uint32_t>(index));
  }
  const Model<double>& model = c.model;
  const int n = model.dof();
  c.q = rng.matrix(n, 1, -2.0, 2.0);
  c.qd = rng.matrix(n, 1);
  c.tau = rng.matrix(n, 1);
  const ReferenceFrame frames[3] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};
  const ReferenceFrame frame = frames[index % 3];
  const LinkIndex tip(model.linkCount() - 1);
  if (kind == 0) {
    const int m = 1 + index % 8;
    c.sets.push_back(constraintSet(tip, frame, rng.matrix(6, m)));
    if (index % 5 == 0 && model.linkCount() > 3)  // a second set on an intermediate link
      c.sets.push_back(constraintSet(LinkIndex(model.linkCount() / 2), frame, rng.matrix(6, 2)));
  } else if (kind == 1) {
    MatrixXd a = rng.matrix(6, 4);
    a.col(3) = 0.5 * a.col(0) - 2.0 * a.col(1);  // exactly dependent
    c.sets.push_back(constraintSet(tip, frame, a));
  } else if (kind == 2) {
    c.sets.push_back(constraintSet(tip, frame, rng.matrix(6, 6)));
  } else {
    // The KUKA LWR: stretched (3), elbow at zero (4), wrist axes aligned (5); identity rows or subsets.
    if (kind == 3) c.q.setZero();
    if (kind == 4) c.q[3] = 0.0;
    if (kind == 5) c.q[5] = 0.0;
    const int rows = 3 + index % 4;
    MatrixXd a = MatrixXd::Identity(6, 6).leftCols(rows);
    if (index % 2) a = MatrixXd::Identity(6, 6).rightCols(rows);
    const LinkIndex link = (index / 6) % 2 ? lwr.linkIndex("tool0") : lwr.linkIndex("link_7");
    c.sets.push_back(constraintSet(link, frame, a));
  }
  for (auto& s : c.sets) s.acceleration_energy = rng.matrix(s.directions.cols(), 1);
  return c;
}

struct RankTally {
  int cases = 0, grey = 0, agree = 0, reported_higher = 0, reported_lower = 0;
};

template <typename Policy>
RankTally tallyRanks(int count) {
  const Model<double> lwr = kuka();
  RankTally t;
  for (int i = 0; i < count; ++i) {
    const Case c = makeCase(i, lwr);
    const int truth = referenceRank(constraintJacobian(c.model, c.q, c.sets));
    ++t.cases;
    if (truth < 0) {
      ++t.grey;
      continue;
    }
    HybridDynamics<double, Policy> solver(c.model, constraintRowCount(c.sets));
    EXPECT_TRUE(isOk(solver.compute(c.q, c.qd, c.tau, kGravity, {}, c.sets)));
    const int rank = solver.policy().rank();
    if (rank == truth) ++t.agree;
    if (rank > truth) ++t.reported_higher;
    if (rank < truth) ++t.reported_lower;
  }
  return t;
}

void printTally(const char* policy, const RankTally& t) {
  std::printf("[ rank ] %-12s %d cases, %d in the grey zone, %d agree, %d reported too high (false full rank), "
              "%d too low\n",
              policy, t.cases, t.grey, t.agree, t.reported_higher, t.reported_lower);
}

constexpr int kRankCases = 1200;

TEST(RankAgreement, SvdMatchesJacobianRankEverywhere) {
  const RankTally t = tallyRanks<Svd<double>>(kRankCases);
  printTally("Svd", t);
  EXPECT_GE(t.cases - t.grey, 1000);
  EXPECT_EQ(t.reported_higher + t.reported_lower, 0);
}

TEST(RankAgreement, RrqrMatchesJacobianRankEverywhere) {
  const RankTally t = tallyRanks<Rrqr<double>>(kRankCases);
  printTally("Rrqr", t);
  EXPECT_GE(t.cases - t.grey, 1000);
  EXPECT_EQ(t.reported_higher + t.reported_lower, 0);
}

TEST(RankAgreement, LdltRankOneFalseNegativesAreCountedAndRare) {
  // LDLᵀ without pivoting is not rank revealing: it may report a lost direction as kept (rank too
  // high), never the reverse. The count is printed; docs/singularity.md quotes it.
  const RankTally t = tallyRanks<LdltRankOne<double>>(kRankCases);
  printTally("LdltRankOne", t);
  EXPECT_GE(t.cases - t.grey, 1000);
  EXPECT_EQ(t.reported_lower, 0);
  EXPECT_LE(t.reported_higher, (t.cases - t.grey) / 20);
}

template <typename Policy>
class KukaStretched : public ::testing::Test {};
using Policies = ::testing::Types<Svd<double>, LdltRankOne<double>, Rrqr<double>>;
/// Test names read "KukaStretched/Svd.…".
struct PolicyTypeName {
  template <typename P>
  static std::string GetName(int) {
    if (std::is_same<P, Svd<double>>::value) return "Svd";
    if (std::is_same<P, LdltRankOne<double>>::value) return "LdltRankOne";
    return "Rrqr";
  }
};
TYPED_TEST_SUITE(KukaStretched, Policies, PolicyTypeName);

// The report's case: the arm stretched along z, the end effector fully constrained.
TYPED_TEST(KukaStretched, RankThreeOfSixWithTheReportedLostSubspace) {
  const Model<double> model = kuka();
  AccelerationConstraints<double> sets{constraintSet(model.linkIndex("link_7"), ReferenceFrame::BaseAligned, MatrixXd::Identity(6, 6))};
  HybridDynamics<double, TypeParam> solver(model, 6);
  const VectorXd zero = VectorXd::Zero(model.dof());
  ASSERT_TRUE(isOk(solver.compute(zero, zero, zero, kGravity, {}, sets)));
  const SingularityReport<double> report = singularityReport(solver, sets);
  EXPECT_EQ(report.constraints, 6);
  EXPECT_EQ(report.rank, 3);
  EXPECT_EQ(report.status, CouplingStatus::Singular);
  ASSERT_EQ(report.lost_combinations.cols(), 3);
  // As a subspace: the projector onto the lost directions is the one onto {linear y, linear z, angular x}.
  MatrixXd expected = MatrixXd::Zero(6, 6);
  expected(1, 1) = expected(2, 2) = expected(3, 3) = 1.0;
  const MatrixXd projector = report.lost_combinations * report.lost_combinations.transpose();
  EXPECT_LT((projector - expected).norm(), 1e-9);
  EXPECT_EQ(subspaceInWords(Eigen::Matrix<double, 6, Eigen::Dynamic>(report.lost_combinations)),
            "linear y, linear z, angular x");
  // Three kept, three (numerically) zero singular values; the condition number of what is kept.
  ASSERT_EQ(report.singular_values.size(), 6);
  EXPECT_GT(report.singular_values[2], 0.5);
  EXPECT_LT(report.singular_values[3], 1e-11 * report.singular_values[0]);
  EXPECT_NEAR(report.condition_number, report.singular_values[0] / report.singular_values[2], 1e-12);
  // The rank grows joint by joint from the tip and stops growing at joint 4 (model order 1..7).
  const std::vector<int> expected_rank{3, 3, 3, 3, 2, 2, 1};
  EXPECT_EQ(report.rank_by_joint, expected_rank);
  // Lost directions are reported as wrenches at link_7 in its frame.
  ASSERT_EQ(report.lost_directions.size(), 3u);
  for (const auto& lost : report.lost_directions) {
    EXPECT_EQ(lost.link, model.linkIndex("link_7"));
    EXPECT_EQ(lost.frame, ReferenceFrame::BaseAligned);
    EXPECT_NEAR(lost.wrench.toVector().norm(), 1.0, 1e-12);
  }
  // Per set: the one set lost that subspace, named in words.
  ASSERT_EQ(report.lost_by_set.size(), 1u);
  EXPECT_EQ(report.lost_by_set[0].constraint, 0);
  EXPECT_EQ(report.lost_by_set[0].wrenches.cols(), 3);
  EXPECT_TRUE(report.lost_by_set[0].axis_aligned);
  EXPECT_EQ(report.lost_by_set[0].words, "linear y, linear z, angular x");
}

// A force along a lost direction does no work on any joint: Jᵀ (A n) = 0.
TYPED_TEST(KukaStretched, ForcesAlongLostDirectionsProduceNoJointTorque) {
  const Model<double> lwr = kuka();
  int checked = 0;
  for (int i = 0; i < 120; ++i) {
    const Case c = makeCase(i, lwr);
    HybridDynamics<double, TypeParam> solver(c.model, constraintRowCount(c.sets));
    ASSERT_TRUE(isOk(solver.compute(c.q, c.qd, c.tau, kGravity, {}, c.sets)));
    const SingularityReport<double> report = singularityReport(solver, c.sets);
    if (report.lost_combinations.cols() == 0) continue;
    const MatrixXd jc = constraintJacobian(c.model, c.q, c.sets);
    const double scale = jc.norm();
    for (int j = 0; j < report.lost_combinations.cols(); ++j) {
      EXPECT_LE((jc.transpose() * report.lost_combinations.col(j)).norm(), 1e-7 * scale) << "case " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

// Feasible tasks (b made from an achievable q̈) leave nothing unmet.
TYPED_TEST(KukaStretched, UnmetIsZeroForFeasibleTasks) {
  const Model<double> lwr = kuka();
  for (int i = 0; i < 120; ++i) {
    Case c = makeCase(i, lwr);
    test::Random rng(5000u + static_cast<std::uint32_t>(i));
    const VectorXd qdd = rng.matrix(c.model.dof(), 1);
    Workspace<double> ws(c.model);
    ASSERT_TRUE(isOk(forwardKinematics(c.model, ws, c.q, c.qd, qdd)));
    for (auto& s : c.sets)
      for (int k = 0; k < s.directions.cols(); ++k)
        s.acceleration_energy[k] = s.directions.col(k).dot(linkAcceleration(c.model, ws, s.link, s.frame, s.kind).toVector());
    HybridDynamics<double, TypeParam> solver(c.model, constraintRowCount(c.sets));
    ASSERT_TRUE(isOk(solver.compute(c.q, c.qd, c.tau, kGravity, {}, c.sets)));
    double b_scale = 1.0;
    for (const auto& s : c.sets) b_scale = std::max(b_scale, s.acceleration_energy.cwiseAbs().maxCoeff());
    EXPECT_LT(solver.unmet().cwiseAbs().maxCoeff(), 1e-6 * b_scale) << "case " << i;
  }
}

// Walking into the elbow singularity q4 → 0 with q̇4 = 0.5 and the tool held still: without damping
// every output stays finite and q̈ and the torques bounded (KDL's q̈ jumps 200× where its absolute
// threshold truncates); with damping the outputs are also continuous.
struct WalkStep {
  double eps;
  VectorXd qdd, nu, tau_c;
};

template <typename Policy>
std::vector<WalkStep> elbowWalk(bool damped) {
  const Model<double> model = kuka();
  AccelerationConstraints<double> sets{constraintSet(model.linkIndex("link_7"), ReferenceFrame::BaseAligned, MatrixXd::Identity(6, 6))};
  HybridDynamics<double, Policy> solver(model, 6);
  CouplingThresholds<double> thresholds;
  thresholds.damped = damped;
  solver.policy().setThresholds(thresholds);
  std::vector<WalkStep> steps;
  VectorXd q(7), qd = VectorXd::Zero(7);
  qd[3] = 0.5;
  for (double eps = 1e-1; eps > 1e-9; eps /= std::pow(10.0, 1.0 / 64)) {  // 64 steps a decade
    q << 0.3, 0.6, 0.2, eps, 0.4, 0.7, 0.1;
    EXPECT_TRUE(isOk(solver.compute(q, qd, VectorXd::Zero(7), kGravity, {}, sets)));
    steps.push_back({eps, solver.jointAccelerations(), solver.constraintForces(), solver.tauConstraint()});
  }
  return steps;
}

double largestStep(const std::vector<WalkStep>& steps, VectorXd WalkStep::*field) {
  double largest = 0.0;
  for (std::size_t k = 1; k < steps.size(); ++k)
    largest = std::max(largest, (steps[k].*field - steps[k - 1].*field).cwiseAbs().maxCoeff());
  return largest;
}

TYPED_TEST(KukaStretched, ElbowWalkStaysBoundedAndDampingMakesItContinuous) {
  const std::vector<WalkStep> exact = elbowWalk<TypeParam>(false);
  for (const WalkStep& s : exact) {
    EXPECT_TRUE(s.qdd.allFinite() && s.nu.allFinite() && s.tau_c.allFinite());
    EXPECT_LT(s.qdd.cwiseAbs().maxCoeff(), 20.0) << "eps " << s.eps;
    EXPECT_LT(s.tau_c.cwiseAbs().maxCoeff(), 50.0) << "eps " << s.eps;
  }
  // Exact enforcement jumps where the lost threshold is crossed (q̈ by ≈ 3.5×, where KDL's jumps 200×).
  EXPECT_GT(largestStep(exact, &WalkStep::qdd), 4.0);
  // Damped least squares: at 64 steps a decade no output jumps, and ν stays bounded.
  const std::vector<WalkStep> damped = elbowWalk<TypeParam>(true);
  EXPECT_LT(largestStep(damped, &WalkStep::qdd), 0.6);
  EXPECT_LT(largestStep(damped, &WalkStep::tau_c), 0.6);
  double largest_nu = 0.0;
  for (const WalkStep& s : damped) largest_nu = std::max(largest_nu, s.nu.cwiseAbs().maxCoeff());
  EXPECT_LT(largest_nu, 2e4);
  // Far into the singularity both drop the lost direction and agree.
  EXPECT_LT((damped.back().qdd - exact.back().qdd).norm(), 1e-3);
}

// --- per constraint set, on a tree -------------------------------------------------------------------

Model<double> torso() { return loadUrdfFile(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/torso_two_arms.urdf"); }

// Joints: waist, left shoulder, upper arm, forearm (prismatic), wrist, then the right arm's four. In the
// singular pose the left shoulder is at -90 deg and the upper-arm joint (behind a 0.1 rad roll, about x)
// has turned the wrist axis onto the shoulder axis (0, 0.6, 0.8): the waist, shoulder, upper-arm and
// wrist axes all lie in the chest's y-z plane, so the left gripper cannot turn about the chest's x axis.
// The right arm is in a regular pose. (This arm has a prismatic forearm: stretching it out is not
// singular; this folded pose is.)
VectorXd torsoPose(double waist, bool singular) {
  VectorXd q(9);
  if (singular) {
    q << waist, -M_PI / 2, std::atan2(0.8, 0.6) - 0.1, 0.05, 0.4, -0.3, 0.4, 0.08, -0.2;
  } else {
    q << waist, 0.3, -0.4, 0.1, 0.3, -0.3, 0.4, 0.08, -0.2;
  }
  return q;
}

// Set 0: the left gripper keeps its orientation (angular rows); set 1: the right gripper holds its
// position (linear rows); both in base_aligned.
AccelerationConstraints<double> grippers(const Model<double>& model) {
  return {constraintSet(model.linkIndex("left_tool0"), ReferenceFrame::BaseAligned, MatrixXd::Identity(6, 6).rightCols(3)),
          constraintSet(model.linkIndex("right_tool0"), ReferenceFrame::BaseAligned, MatrixXd::Identity(6, 6).leftCols(3))};
}

template <typename Policy>
SingularityReport<double> torsoReport(const Model<double>& model, const VectorXd& q,
                                      const AccelerationConstraints<double>& sets) {
  HybridDynamics<double, Policy> solver(model, constraintRowCount(sets));
  const VectorXd zero = VectorXd::Zero(model.dof());
  EXPECT_TRUE(isOk(solver.compute(q, zero, zero, kGravity, {}, sets)));
  return singularityReport(solver, sets);
}

template <typename Policy>
class TorsoPerSet : public ::testing::Test {};
TYPED_TEST_SUITE(TorsoPerSet, Policies, PolicyTypeName);

TYPED_TEST(TorsoPerSet, TheFoldedLeftArmLosesOneDirectionOfItsOwnSetOnly) {
  const Model<double> model = torso();
  const AccelerationConstraints<double> sets = grippers(model);
  const LinkIndex left = model.linkIndex("left_tool0");

  // Regular: nothing lost.
  const SingularityReport<double> regular = torsoReport<TypeParam>(model, torsoPose(0.0, false), sets);
  EXPECT_EQ(regular.rank, 6);
  EXPECT_TRUE(regular.lost_by_set.empty());

  const SingularityReport<double> r = torsoReport<TypeParam>(model, torsoPose(0.0, true), sets);
  EXPECT_EQ(r.rank, 5);
  EXPECT_EQ(r.status, CouplingStatus::Singular);
  ASSERT_EQ(r.lost_combinations.cols(), 1);
  // The lost combination lives on set 0's rows (0..2) only.
  EXPECT_LT(r.lost_combinations.col(0).tail(3).norm(), 1e-9);
  EXPECT_NEAR(std::abs(r.lost_combinations(0, 0)), 1.0, 1e-9);  // set 0's row 0: angular x
  for (const auto& d : r.lost_directions) EXPECT_EQ(d.constraint, 0);
  ASSERT_EQ(r.lost_by_set.size(), 1u);
  const LostOnSet<double>& lost = r.lost_by_set[0];
  EXPECT_EQ(lost.constraint, 0);
  EXPECT_EQ(lost.link, left);
  EXPECT_EQ(lost.frame, ReferenceFrame::BaseAligned);
  ASSERT_EQ(lost.rows.rows(), 3);
  ASSERT_EQ(lost.rows.cols(), 1);
  ASSERT_EQ(lost.wrenches.cols(), 1);
  Vector6<double> angular_x = Vector6<double>::Zero();
  angular_x[3] = 1.0;
  EXPECT_NEAR(std::abs(lost.wrenches.col(0).dot(angular_x)), 1.0, 1e-9);
  EXPECT_TRUE(lost.axis_aligned);
  EXPECT_EQ(lost.words, "angular x");

  // The same sets in the other order: the attribution follows the set, not its position.
  const AccelerationConstraints<double> swapped{sets[1], sets[0]};
  const SingularityReport<double> s = torsoReport<TypeParam>(model, torsoPose(0.0, true), swapped);
  ASSERT_EQ(s.lost_by_set.size(), 1u);
  EXPECT_EQ(s.lost_by_set[0].constraint, 1);
  EXPECT_EQ(s.lost_by_set[0].link, left);
  EXPECT_EQ(s.lost_by_set[0].words, "angular x");
  EXPECT_LT(s.lost_combinations.col(0).head(3).norm(), 1e-9);

  // With the waist turned by 0.3 rad the lost axis turns with the chest: not a coordinate axis of the
  // base, so the words are the vector (cos 0.3, sin 0.3) in the angular part.
  const SingularityReport<double> t = torsoReport<TypeParam>(model, torsoPose(0.3, true), sets);
  EXPECT_EQ(t.rank, 5);
  ASSERT_EQ(t.lost_by_set.size(), 1u);
  EXPECT_EQ(t.lost_by_set[0].constraint, 0);
  EXPECT_FALSE(t.lost_by_set[0].axis_aligned);
  EXPECT_EQ(t.lost_by_set[0].words, "[0 0 0 0.955 0.296 0]");
  Vector6<double> turned = Vector6<double>::Zero();
  turned[3] = std::cos(0.3);
  turned[4] = std::sin(0.3);
  EXPECT_NEAR(std::abs(t.lost_by_set[0].wrenches.col(0).dot(turned)), 1.0, 1e-9);
}

// A row repeated in a second set on the same link loses a combination of both sets: both are named,
// each with the direction; rows repeated inside one set lose a row but no wrench direction.
TYPED_TEST(TorsoPerSet, SharedAndRedundantRows) {
  const Model<double> model = torso();
  const VectorXd q = torsoPose(0.0, false);
  AccelerationConstraints<double> shared = grippers(model);
  shared.push_back(constraintSet(model.linkIndex("left_tool0"), ReferenceFrame::BaseAligned, MatrixXd::Identity(6, 6).col(4)));
  const SingularityReport<double> a = torsoReport<TypeParam>(model, q, shared);
  EXPECT_EQ(a.rank, 6);
  ASSERT_EQ(a.lost_by_set.size(), 2u);
  EXPECT_EQ(a.lost_by_set[0].constraint, 0);
  EXPECT_EQ(a.lost_by_set[1].constraint, 2);
  EXPECT_EQ(a.lost_by_set[0].words, "angular y");
  EXPECT_EQ(a.lost_by_set[1].words, "angular y");
  // The one lost combination (set 0's angular-y row against set 2's, over √2) puts a real wrench on
  // both sets: each is reported, with half of its unit norm squared, and named.
  ASSERT_EQ(a.lost_directions.size(), 2u);
  EXPECT_EQ(a.lost_directions[0].constraint, 0);
  EXPECT_EQ(a.lost_directions[1].constraint, 2);
  for (const auto& d : a.lost_directions) {
    EXPECT_EQ(d.direction, 0);
    EXPECT_EQ(d.link, model.linkIndex("left_tool0"));
    EXPECT_NEAR(d.wrench.toVector().norm(), std::sqrt(0.5), 1e-9);
    EXPECT_EQ(axisName(d.wrench.toVector()), "angular y");
  }

  AccelerationConstraints<double> redundant = grippers(model);
  MatrixXd twice(6, 2);
  twice << 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  redundant[1] = constraintSet(model.linkIndex("right_tool0"), ReferenceFrame::BaseAligned, twice);
  const SingularityReport<double> b = torsoReport<TypeParam>(model, q, redundant);
  EXPECT_EQ(b.rank, 4);
  ASSERT_EQ(b.lost_by_set.size(), 1u);
  EXPECT_EQ(b.lost_by_set[0].constraint, 1);
  EXPECT_EQ(b.lost_by_set[0].rows.cols(), 1);
  EXPECT_EQ(b.lost_by_set[0].wrenches.cols(), 0);
  EXPECT_EQ(b.lost_by_set[0].words, "redundant rows (no wrench direction lost)");
  // The lost combination is set 1's row 0 against its row 1: the wrench it puts on right_tool0 is zero
  // to rounding, and lost_directions now reports it as exactly zero, which axisName names as nothing.
  // (No test asserted the old behaviour, where the rounding residue was kept and, axisName being
  // scale-invariant, could be named as an axis such as "linear x".)
  int on_redundant_set = 0;
  for (const auto& d : b.lost_directions) {
    if (d.constraint != 1) continue;
    ++on_redundant_set;
    EXPECT_EQ(d.link, model.linkIndex("right_tool0"));
    EXPECT_EQ(d.frame, ReferenceFrame::BaseAligned);
    EXPECT_TRUE(d.wrench.toVector().isZero(0.0)) << d.wrench.toVector().transpose();
    EXPECT_EQ(axisName(d.wrench.toVector()), "");
  }
  EXPECT_EQ(on_redundant_set, 1);
}

// --- rank_by_joint ---------------------------------------------------------------------------------

// rank_by_joint is accumulated in one inward pass; it must give what the definition gives: for each
// body, the rank (same thresholds, same rule) of the sum of the rank-one terms of the bodies of its
// subtree on the subtree's columns, each subtree summed on its own (as the report computed it before).
template <typename Policy>
std::vector<int> rankByJointPerSubtree(const HybridDynamics<double, Policy>& solver) {
  const Model<double>& model = solver.model();
  std::vector<int> ranks(model.dof(), 0);
  const MatrixXd& w = solver.couplingTerms();
  const VectorXd& d = solver.jointArticulatedInertias();
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const int cb = solver.subtreeColumnBegin(i), cc = solver.subtreeColumnEnd(i) - cb;
    if (cc == 0) continue;
    MatrixXd partial = MatrixXd::Zero(cc, cc);
    for (BodyIndex j = i; j < solver.subtreeBodyEnd(i); ++j)
      partial += w.col(j).segment(cb, cc) * w.col(j).segment(cb, cc).transpose() / d[j];
    ranks[i] = detail::scaledRank(partial, solver.policy().thresholds());
  }
  return ranks;
}

template <typename Policy>
class RankByJoint : public ::testing::Test {};
TYPED_TEST_SUITE(RankByJoint, Policies, PolicyTypeName);

TYPED_TEST(RankByJoint, OneInwardPassEqualsEachSubtreeSummedOnItsOwn) {
  const Model<double> lwr = kuka();
  int compared = 0, with_loss = 0;
  for (int i = 0; i < 300; ++i) {
    const Case c = makeCase(i, lwr);
    HybridDynamics<double, TypeParam> solver(c.model, constraintRowCount(c.sets));
    ASSERT_TRUE(isOk(solver.compute(c.q, c.qd, c.tau, kGravity, {}, c.sets)));
    const SingularityReport<double> report = singularityReport(solver, c.sets);
    ASSERT_EQ(static_cast<int>(report.rank_by_joint.size()), c.model.dof());
    EXPECT_EQ(report.rank_by_joint, rankByJointPerSubtree(solver)) << "case " << i;
    ++compared;
    with_loss += report.rank < report.constraints ? 1 : 0;
  }
  EXPECT_EQ(compared, 300);
  EXPECT_GT(with_loss, 30);
}

TYPED_TEST(RankByJoint, TorsoBranchesAreRankedSeparately) {
  // Sets on two branches of a tree (the inward pass must not mix their column blocks), in both orders,
  // regular and singular, and with shared and repeated rows.
  const Model<double> model = torso();
  const AccelerationConstraints<double> sets = grippers(model);
  const AccelerationConstraints<double> swapped{sets[1], sets[0]};
  const AccelerationConstraints<double> shared{
      sets[0], sets[1],
      constraintSet(model.linkIndex("left_tool0"), ReferenceFrame::BaseAligned, MatrixXd::Identity(6, 6).col(4))};
  for (const auto* task : {&sets, &swapped, &shared}) {
    for (const double waist : {0.0, 0.3}) {
      for (const bool singular : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "sets " << task->size() << ", waist " << waist
                                          << ", singular " << singular);
        HybridDynamics<double, TypeParam> solver(model, constraintRowCount(*task));
        const VectorXd zero = VectorXd::Zero(model.dof());
        ASSERT_TRUE(isOk(solver.compute(torsoPose(waist, singular), zero, zero, kGravity, {}, *task)));
        const SingularityReport<double> report = singularityReport(solver, *task);
        EXPECT_EQ(report.rank_by_joint, rankByJointPerSubtree(solver));
      }
    }
  }
  // docs/singularity.md: "rank_by_joint: waist 5 | left arm 2 2 1 1 | right arm 3 3 2 1".
  const SingularityReport<double> r = torsoReport<TypeParam>(model, torsoPose(0.0, true), sets);
  const std::vector<int> expected{5, 2, 2, 1, 1, 3, 3, 2, 1};
  EXPECT_EQ(r.rank_by_joint, expected);
}

// --- words -----------------------------------------------------------------------------------------

TEST(Words, AxisNameNamesCoordinateAxesAndNothingElse) {
  Vector6<double> v = Vector6<double>::Zero();
  EXPECT_EQ(axisName(v), "");  // the zero vector is no direction
  v[2] = -3.0;
  EXPECT_EQ(axisName(v), "linear z");
  v[4] = 1e-9;  // within the tolerance of an axis
  EXPECT_EQ(axisName(v), "linear z");
  v << 0, 0, 0, 0, 0.6, 0.8;
  EXPECT_EQ(axisName(v), "");
  v << 0, 0, 0, 0, 0, 2.0;
  EXPECT_EQ(axisName(v), "angular z");
  // Scale does not matter: a rounding residue along an axis would be named like the axis, which is
  // why the report makes such wrenches exactly zero.
  Vector6<double> tiny = Vector6<double>::Zero();
  tiny[0] = 1e-17;
  EXPECT_EQ(axisName(tiny), "linear x");
}

TEST(Words, SubspacesInWordsOrAsVectors) {
  using Basis = Eigen::Matrix<double, 6, Eigen::Dynamic>;
  EXPECT_EQ(subspaceInWords(Basis(6, 0)), "none");
  EXPECT_EQ(describeSubspace(Basis(6, 0)), "none");
  Basis axes(6, 2);
  axes << MatrixXd::Identity(6, 6).col(1), -MatrixXd::Identity(6, 6).col(3);
  EXPECT_EQ(subspaceInWords(axes), "linear y, angular x");
  bool aligned = false;
  EXPECT_EQ(describeSubspace(axes, &aligned), "linear y, angular x");
  EXPECT_TRUE(aligned);
  Basis turned = Basis::Zero(6, 1);
  turned(3, 0) = -std::cos(0.3);
  turned(4, 0) = -std::sin(0.3);
  EXPECT_EQ(subspaceInWords(turned), "");
  EXPECT_EQ(describeSubspace(turned, &aligned), "[0 0 0 0.955 0.296 0]");  // sign: largest entry positive
  EXPECT_FALSE(aligned);
}

}  // namespace
