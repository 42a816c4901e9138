// KDL's own solver tests reproduced with the numbers they publish (orocos_kdl 1.5.1
// tests/solvertest.cpp), every policy:
//  - VereshchaginTest: the 7-segment kukaLWR chain (no 0.31 m base segment) with KDL's exact,
//    non-physical inertias and the rotor inertias d; alfa = e_vx, e_vy, e_vz, e_wz (KDL's two zero
//    columns dropped, which KDL's result does not notice), root orientation at the tip = our
//    LinkBaseAligned, spatial rows. KDL's β includes the fictitious base acceleration −g: our b (true
//    acceleration) is β − alfaᵀ[−g; 0] = (−0.5, −0.5, −9.81, 0.2).
//  - FdAndVereshchaginSolversConsistencyTest: six all-zero alfa columns (legal, all lost) = forward
//    dynamics.
//
// KDL prints 6–8 significant digits and the task is badly conditioned (ν₁ ≈ 6.7e5), so the comparison
// is relative 1e-6 plus half a unit of the last printed digit.
// Worst deviations seen, relative per entry (all three policies alike, and all at the level of KDL's
// printed digits): q̈ 2.1e-8 (8 digits), ν 8.2e-8 (ν₃ = −639.5238 has 7), D_i q̈_i 5.2e-7 (−6.05957 has
// 6), Jᵀ F_c 1.9e-6 (6 digits). Against KDL run live on the same task (kdl_crosscheck_test.cpp): 2.6e-13.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

class KdlReferenceTest : public ::testing::TestWithParam<test::PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, KdlReferenceTest, ::testing::ValuesIn(test::allPolicies()),
                         test::PolicyParamName());

/// Every |actual_i − expected_i| ≤ 1e-6 |expected_i| + half a unit of the last digit KDL printed
/// (given as `digits` significant digits); returns the worst |difference| / |expected| (scaled by the
/// vector's largest entry for entries printed as 0).
double expectMatchesPrinted(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected, int digits,
                            const std::string& what) {
  EXPECT_EQ(actual.size(), expected.size()) << what;
  double worst = 0.0;
  const double largest = expected.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < std::min(actual.size(), expected.size()); ++i) {
    const double e = expected[i];
    const double last_digit = e == 0.0 ? 0.0 : std::pow(10.0, std::floor(std::log10(std::abs(e))) - (digits - 1));
    const double allowed = 1e-6 * std::abs(e) + 0.5 * last_digit + 1e-12 * largest;
    EXPECT_LE(std::abs(actual[i] - e), allowed)
        << what << "[" << i << "] = " << actual[i] << ", KDL " << e << " (difference " << actual[i] - e << ")";
    worst = std::max(worst, std::abs(actual[i] - e) / std::max(std::abs(e), 1e-12 * largest));
  }
  return worst;
}

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST_P(KdlReferenceTest, VereshchaginTest) {
  const Model<double> model = test::kukaLwr(/*kdl_inertias=*/true, /*rotor=*/true);
  const LinkIndex tip = model.linkIndex("link_7");
  const Eigen::VectorXd q = vec({1.6, 0.0, -1.6, -1.57, 0.0, 1.57, -0.8});
  const Eigen::VectorXd qd = vec({1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0});
  const Eigen::VectorXd tau = vec({5.0, 0.0, 0.0, 0.0, 0.0, -6.0, 0.0});
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);  // KDL: root_acc = −g = (0, 0, 9.81)
  const LinkWrenches<double> wrenches = {
      {tip, ReferenceFrame::BaseAligned, Force<double>(Eigen::Vector3d(10, 15, 0), Eigen::Vector3d(0, 0, 5))}};
  AccelerationConstraint<double> set;
  set.link = tip;
  set.frame = ReferenceFrame::BaseAligned;
  set.kind = AccelerationKind::Spatial;
  set.directions = Matrix6X<double>::Zero(6, 4);
  set.directions(0, 0) = set.directions(1, 1) = set.directions(2, 2) = set.directions(5, 3) = 1.0;
  const Eigen::VectorXd beta_kdl = vec({-0.5, -0.5, 0.0, 0.2});
  const Vector6<double> minus_g = (Vector6<double>() << -gravity, Eigen::Vector3d::Zero()).finished();
  set.acceleration_energy = beta_kdl - set.directions.transpose() * minus_g;
  ASSERT_MATRIX_NEAR(set.acceleration_energy, vec({-0.5, -0.5, -9.81, 0.2}), 1e-15);
  const AccelerationConstraints<double> constraints = {set};

  const auto solver_ptr = test::makeSolver(GetParam(), model, 4);
  test::AnySolver& solver = *solver_ptr;
  ASSERT_TRUE(test::isOk(solver.compute(q, qd, tau, gravity, wrenches, constraints)));
  EXPECT_EQ(solver.rank(), 4);
  const std::string policy = test::policyName(GetParam());

  const double e_qdd = expectMatchesPrinted(
      solver.jointAccelerations(),
      vec({573.38989, -1447.4742, 925.00688, 23.014342, -14.322013, -15.349682, 1443.9185}), 8, "q̈");
  // KDL's ν has the same sign as ours: the wrench on the robot is −alfa ν.
  const double e_nu = expectMatchesPrinted(solver.constraintForces(),
                                           vec({669693.30355, 5930.60826, -639.5238, 573.90485}), 9, "ν");
  // KDL's getTotalTorque is D_i q̈_i.
  const Eigen::VectorXd total = solver.jointArticulatedInertias().cwiseProduct(solver.jointAccelerations());
  const double e_total = expectMatchesPrinted(
      total, vec({2013.3541, -6073.4999, 2227.4487, 56.87456, -11.3789, -6.05957, 569.0776}), 8, "D q̈");
  // Our tauConstraint is the physical Jᵀ F_c of the reference (not KDL's constraint_torques).
  const double e_tau = expectMatchesPrinted(
      solver.tauConstraint(), vec({1739.04, -5447.61, 1739.04, 41.4294, -0.457016, 1.53532e-05, 573.904}), 6,
      "tauConstraint");
  test::recordError(policy + "/KDL VereshchaginTest: qdd (vs 8 digits)", e_qdd);
  test::recordError(policy + "/KDL VereshchaginTest: nu (vs 9 digits)", e_nu);
  test::recordError(policy + "/KDL VereshchaginTest: D qdd (vs 8 digits)", e_total);
  test::recordError(policy + "/KDL VereshchaginTest: tau_constraint (vs 6 digits)", e_tau);

  // The constraint rows hold; KDL's x[7] (spatial, root orientation at the tip, including −g) is
  // (−0.5, −0.5, −8.8e-12, −1456.5827, −68.933861, 0.2).
  EXPECT_MATRIX_NEAR(solver.unmet(), Eigen::VectorXd::Zero(4), 1e-8);
  const Vector6<double> x7 =
      solver.linkAcceleration(tip, ReferenceFrame::BaseAligned, AccelerationKind::Spatial).toVector() + minus_g;
  expectMatchesPrinted(x7.segment(3, 2), vec({-1456.5827, -68.933861}), 8, "x[7] angular x, y");
  EXPECT_NEAR(x7[0], -0.5, 1e-8);
  EXPECT_NEAR(x7[1], -0.5, 1e-8);
  EXPECT_NEAR(x7[2], 0.0, 1e-8);
  EXPECT_NEAR(x7[5], 0.2, 1e-8);

  // KDL's published m = 6 form (two zero columns) gives the same answer: they are lost rows with ν = 0.
  AccelerationConstraint<double> six = set;
  six.directions = Matrix6X<double>::Zero(6, 6);
  six.directions.col(0) = set.directions.col(0);
  six.directions.col(1) = set.directions.col(1);
  six.directions.col(2) = set.directions.col(2);
  six.directions.col(5) = set.directions.col(3);
  six.acceleration_energy = vec({-0.5, -0.5, -9.81, 0.0, 0.0, 0.2});
  const auto solver6_ptr = test::makeSolver(GetParam(), model, 6);
  test::AnySolver& solver6 = *solver6_ptr;
  ASSERT_TRUE(test::isOk(solver6.compute(q, qd, tau, gravity, wrenches, {six})));
  EXPECT_EQ(solver6.rank(), 4);
  // The unit-scaled L of this task has condition ≈ 3e7: agreement to ~1e-8 relative.
  EXPECT_MATRIX_NEAR(solver6.jointAccelerations(), solver.jointAccelerations(), 1e-8);
  const Eigen::VectorXd nu6 = solver6.constraintForces();
  EXPECT_MATRIX_NEAR(vec({nu6[0], nu6[1], nu6[2], nu6[5]}), solver.constraintForces(), 1e-8);
  EXPECT_NEAR(nu6[3], 0.0, 1e-6);
  EXPECT_NEAR(nu6[4], 0.0, 1e-6);
}

TEST_P(KdlReferenceTest, FdAndVereshchaginSolversConsistencyTest) {
  const Model<double> model = test::kukaLwr(/*kdl_inertias=*/true, /*rotor=*/true);
  const LinkIndex tip = model.linkIndex("link_7");
  const Eigen::VectorXd q = vec({1.0, 0.0, 0.0, -1.57, 0.0, 1.57, -0.8});
  const Eigen::VectorXd qd = vec({1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0});
  const Eigen::VectorXd tau = vec({50.0, -20.0, 10.0, 40.0, -60.0, 15.0, -10.0});
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  // The tool wrench in tip-local coordinates (KDL gives RNE the local one and Vereshchagin pose.M * f).
  const LinkWrenches<double> wrenches = {
      {tip, ReferenceFrame::Link, Force<double>(Eigen::Vector3d(10, -20, 30), Eigen::Vector3d(3, -4, 5))}};
  AccelerationConstraint<double> set;
  set.link = tip;
  set.frame = ReferenceFrame::BaseAligned;
  set.directions = Matrix6X<double>::Zero(6, 6);
  set.acceleration_energy = VectorX<double>::Zero(6);
  const auto solver_ptr = test::makeSolver(GetParam(), model, 6);
  test::AnySolver& solver = *solver_ptr;
  ASSERT_TRUE(test::isOk(solver.compute(q, qd, tau, gravity, wrenches, {set})));
  EXPECT_EQ(solver.rank(), 0);
  EXPECT_EQ(solver.status(), CouplingStatus::Singular);
  const Eigen::VectorXd expected = vec({14.864510402, 3.87253897434, 3.83188726842, 5.55398174077, -76.3080064073,
                                        50.0135568477, -12.6929577993});
  const double e = expectMatchesPrinted(solver.jointAccelerations(), expected, 11, "q̈");
  test::recordError(test::policyName(GetParam()) + "/KDL FdAndVereshchagin: qdd (vs 11 digits)", e);
  EXPECT_MATRIX_NEAR(solver.constraintForces(), Eigen::VectorXd::Zero(6), 0.0);
  EXPECT_MATRIX_NEAR(solver.tauConstraint(), Eigen::VectorXd::Zero(7), 0.0);
  // And it is ABA.
  Workspace<double> ws(model);
  Eigen::VectorXd qdd(7);
  EXPECT_TRUE(test::isOk(aba(model, ws, q, qd, tau, gravity, wrenches, qdd)));
  EXPECT_MATRIX_NEAR(solver.jointAccelerations(), qdd, 1e-12);
}

}  // namespace
}  // namespace vereshchagin
