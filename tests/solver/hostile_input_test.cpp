// What a careless or hostile caller can hand the library, beyond wrong sizes (algorithms/
// input_check_test.cpp, solver/no_allocation_test.cpp):
//  - a model built with non-physical inertias whose mass matrix is indefinite: aba and the solver
//    report IndefiniteMassMatrix (naming the body) instead of dividing by D ≤ 0, and write nothing;
//  - a 100,000-link chain: built, extracted, solved with six rows at the tip and reported, with
//    finite results (every path is iterative and linear; the recursive builder used to overflow the
//    stack at about 65,000 links, and the report and extractSubtree were quadratic);
//  - extreme but valid numbers: finite results.

#include <chrono>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

using test::PolicyKind;
using test::Problem;

class HostileInputTest : public ::testing::TestWithParam<PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, HostileInputTest, ::testing::ValuesIn(test::allPolicies()), test::PolicyParamName());

/// base -> l1 -> l2 about z; l2 has a negative moment about z, so that with it the articulated inertia
/// of the second joint is negative (only allowed with require_physical_inertia = false).
Model<double> indefiniteTwoLink() {
  ModelBuilder<double> b;
  b.addLink("base");
  b.addLink("l1", RigidBodyInertia<double>(1.0, Vector3<double>(0.1, 0, 0), Matrix3<double>::Identity() * 0.01));
  b.addLink("l2", RigidBodyInertia<double>(1.0, Vector3<double>::Zero(),
                                           Vector3<double>(0.01, 0.01, -0.5).asDiagonal().toDenseMatrix()));
  b.addJoint("j1", JointType::Revolute, "base", "l1", Transform<double>());
  b.addJoint("j2", JointType::Revolute, "l1", "l2", Transform<double>::fromTranslation(Vector3<double>(0.3, 0, 0)));
  BuildOptions lenient;
  lenient.require_physical_inertia = false;
  return b.build(lenient);
}

TEST_P(HostileInputTest, AnIndefiniteMassMatrixIsReportedNotDividedBy) {
  const Model<double> model = indefiniteTwoLink();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  Workspace<double> ws(model);
  Eigen::VectorXd qdd = Eigen::VectorXd::Constant(2, 12345.0);
  EXPECT_TRUE(test::failedWith(aba(model, ws, zero, zero, zero, test::standardGravity(), qdd),
                               InputError::IndefiniteMassMatrix, 1));
  EXPECT_EQ(qdd, Eigen::VectorXd::Constant(2, 12345.0));
  test::Random rng(5);
  for (int rows : {0, 1}) {
    const auto solver = test::makeSolver(GetParam(), model, rows);
    AccelerationConstraints<double> task;
    if (rows > 0)
      task = {test::randomConstraintSet(rng, model.linkIndex("l2"), 1, ReferenceFrame::Link, AccelerationKind::Spatial, true)};
    const Status s = solver->compute(zero, zero, zero, test::standardGravity(), {}, task);
    EXPECT_TRUE(test::failedWith(s, InputError::IndefiniteMassMatrix, 1)) << rows << " rows";
    EXPECT_NE(describe(s).find("body 1"), std::string::npos) << describe(s);
  }
}

/// A chain of `links` links, each a revolute joint about an axis that turns from link to link.
Model<double> longChain(int links) {
  ModelBuilder<double> b;
  b.addLink("link_0");
  const Matrix3<double> inertia = Vector3<double>(0.02, 0.03, 0.04).asDiagonal();
  for (int k = 1; k <= links; ++k) {
    const std::string name = "link_" + std::to_string(k);
    b.addLink(name, RigidBodyInertia<double>(0.5, Vector3<double>(0.05, 0, 0), inertia));
    const Vector3<double> axis = k % 3 == 0 ? Vector3<double>::UnitX() : (k % 3 == 1 ? Vector3<double>::UnitY() : Vector3<double>::UnitZ());
    b.addJoint("joint_" + std::to_string(k), JointType::Revolute, "link_" + std::to_string(k - 1), name,
               Transform<double>::fromTranslation(Vector3<double>(0.1, 0, 0)), axis);
  }
  return b.build();
}

TEST(HostileInput, AHundredThousandLinkChainIsBuiltExtractedSolvedAndReported) {
  constexpr int kLinks = 100000;
  const auto start = std::chrono::steady_clock::now();
  const Model<double> model = longChain(kLinks);
  ASSERT_EQ(model.dof(), kLinks);
  const Model<double> subtree = extractSubtree(model, "link_50000");
  EXPECT_EQ(subtree.dof(), kLinks - 50000);
  const Model<double> chain = extractChain(model, "link_0", "link_99999");
  EXPECT_EQ(chain.dof(), kLinks - 1);

  Problem p;
  p.q = Eigen::VectorXd::Constant(kLinks, 1e-3);
  p.qd = Eigen::VectorXd::Zero(kLinks);
  p.tau = Eigen::VectorXd::Zero(kLinks);
  AccelerationConstraint<double> tip;
  tip.link = model.linkIndex("link_" + std::to_string(kLinks));
  tip.frame = ReferenceFrame::BaseAligned;
  tip.directions = Matrix6X<double>::Identity(6, 6);
  tip.acceleration_energy = VectorX<double>::Zero(6);
  p.constraints = {tip};
  const auto solver = test::makeSolver(PolicyKind::LdltRankOne, model, 6);
  ASSERT_TRUE(test::isOk(solver->compute(p)));
  EXPECT_TRUE(solver->jointAccelerations().allFinite());
  EXPECT_TRUE(solver->constraintForces().allFinite());
  EXPECT_TRUE(solver->tauConstraint().allFinite());
  const SingularityReport<double> report = solver->report(p.constraints);
  EXPECT_EQ(report.rank_by_joint.size(), static_cast<std::size_t>(kLinks));
  EXPECT_EQ(report.rank_by_joint.front(), report.rank);
  EXPECT_EQ(report.rank_by_joint.back(), 1);  // the last joint moves the tip along one direction
  Workspace<double> ws(model);
  Eigen::VectorXd qdd(kLinks);
  EXPECT_TRUE(test::isOk(aba(model, ws, p.q, p.qd, p.tau, p.gravity, qdd)));
  EXPECT_TRUE(qdd.allFinite());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("100,000-link chain: built, extracted twice, solved, reported and ABA in %.2f s\n", seconds);
}

TEST_P(HostileInputTest, ExtremeButValidNumbersGiveFiniteResults) {
  for (double scale : {1e-6, 1e6}) {
    RandomModelOptions o;
    o.links = 8;
    o.min_mass = 1e-6 * scale;
    o.max_mass = 2e-6 * scale;
    const Model<double> model = randomModel<double>(o, 17);
    test::Random rng(3);
    Problem p = test::randomState(model, rng, 2);
    p.qd *= 1e3;  // 1000 rad/s
    p.constraints = {test::randomConstraintSet(rng, LinkIndex(model.linkCount() - 1), 3, ReferenceFrame::Base,
                                               AccelerationKind::Classical, true)};
    const test::SolverOutput out = test::solveWith(GetParam(), model, p);
    EXPECT_TRUE(out.qdd.allFinite() && out.nu.allFinite() && out.tau_constraint.allFinite() && out.unmet.allFinite())
        << "mass scale " << scale;
  }
}

}  // namespace
}  // namespace vereshchagin
