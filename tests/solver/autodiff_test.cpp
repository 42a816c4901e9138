// HybridDynamics with Scalar = Eigen::AutoDiffScalar<Eigen::VectorXd> (the only translation unit of
// solver_tests that instantiates anything but double), for every policy: d q̈ / d q through the whole
// solver equals central finite differences of the double solver, on a small well-conditioned chain
// with m = 2 feasible rows (one spatial in the link frame on a fixed tool, one classical in
// base-aligned axes). Worst relative difference seen: 1.3e-9 (h = 1e-6, relative to
// max(1, |d q̈ / d q|)).
//
// Svd and LdltRankOne used to abort here on an Eigen assertion (CwiseBinaryOp: aLhs.rows() ==
// aRhs.rows()): their factors start as setZero(), i.e. AutoDiff numbers with EMPTY derivative
// vectors, and compound expressions such as c * factor(j, k) + s * row[k] or d_j + α p² add an empty
// derivative expression to one of size n, which AutoDiffScalar<VectorXd> only reconciles for plain
// operands. The policies now give their zero-initialised storage the stream's derivative size first
// (matchDerivativeSize in spatial/autodiff.hpp; nothing for plain scalars).

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "vereshchagin/spatial/autodiff.hpp"  // isfinite & co. for AutoDiffScalar

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/matrix_compare.hpp"

namespace vereshchagin {
namespace {

using ADX = Eigen::AutoDiffScalar<Eigen::VectorXd>;

ADX constant(double v, int n) { return ADX(v, Eigen::VectorXd::Zero(n)); }

template <typename ADPolicy>
void checkDerivative(const char* policy_name) {
  RandomModelOptions o;
  o.links = 4;
  o.fixed_fraction = 0.0;
  o.prismatic_fraction = 0.25;
  o.rotor_inertia_fraction = 0.5;
  o.tool_frames = 1;
  const Model<double> md = randomModel<double>(o, 81);
  const Model<ADX> ma = randomModel<ADX>(o, 81);
  const int n = md.dof();
  ASSERT_EQ(n, 4);
  test::Random rng(82);
  test::Problem p = test::randomState(md, rng, 2);
  p.constraints = {test::randomConstraintSet(rng, md.linkIndex("tool_1"), 1, ReferenceFrame::Link, AccelerationKind::Spatial,
                                             true),
                   test::randomConstraintSet(rng, md.linkIndex("link_3"), 1, ReferenceFrame::BaseAligned,
                                             AccelerationKind::Classical, false)};
  const test::Oracle oracle = test::kktOracle(md, p);
  ASSERT_EQ(oracle.rank, 2);
  ASSERT_LT(oracle.condition, 1e3);

  // AutoDiff inputs: q carries the unit derivatives, everything else is constant.
  VectorX<ADX> q(n), qd(n), tau(n);
  for (int i = 0; i < n; ++i) {
    q[i] = ADX(p.q[i], Eigen::VectorXd::Unit(n, i));
    qd[i] = constant(p.qd[i], n);
    tau[i] = constant(p.tau[i], n);
  }
  Vector3<ADX> gravity;
  for (int k = 0; k < 3; ++k) gravity[k] = constant(p.gravity[k], n);
  LinkWrenches<ADX> wrenches;
  for (const auto& w : p.wrenches) {
    Force<ADX> f;
    for (int k = 0; k < 3; ++k) {
      f.linear()[k] = constant(w.wrench.linear()[k], n);
      f.angular()[k] = constant(w.wrench.angular()[k], n);
    }
    wrenches.push_back(LinkWrench<ADX>{w.link, w.frame, f});
  }
  AccelerationConstraints<ADX> constraints;
  for (const auto& s : p.constraints) {
    AccelerationConstraint<ADX> c;
    c.link = s.link;
    c.frame = s.frame;
    c.kind = s.kind;
    c.directions.resize(6, s.directions.cols());
    for (Eigen::Index j = 0; j < s.directions.cols(); ++j)
      for (int r = 0; r < 6; ++r) c.directions(r, j) = constant(s.directions(r, j), n);
    c.acceleration_energy.resize(s.acceleration_energy.size());
    for (Eigen::Index j = 0; j < s.acceleration_energy.size(); ++j)
      c.acceleration_energy[j] = constant(s.acceleration_energy[j], n);
    constraints.push_back(c);
  }

  HybridDynamics<ADX, ADPolicy> solver(ma, 2);
  ASSERT_TRUE(test::isOk(solver.compute(q, qd, tau, gravity, wrenches, constraints)));
  Eigen::VectorXd qdd_value(n);
  Eigen::MatrixXd jacobian(n, n);
  for (int i = 0; i < n; ++i) {
    const ADX& x = solver.jointAccelerations()[i];
    qdd_value[i] = x.value();
    jacobian.row(i) = x.derivatives().size() == n ? Eigen::VectorXd(x.derivatives()) : Eigen::VectorXd::Zero(n);
  }
  // The value is the double solver's.
  EXPECT_MATRIX_NEAR(qdd_value, oracle.qdd, 1e-10);

  // Central differences of the double solver.
  const double h = 1e-6;
  Eigen::MatrixXd fd(n, n);
  const auto plain = test::makeSolver(test::PolicyKind::Svd, md, 2);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd qp = p.q, qm = p.q;
    qp[j] += h;
    qm[j] -= h;
    ASSERT_TRUE(test::isOk(plain->compute(qp, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
    const Eigen::VectorXd plus = plain->jointAccelerations();
    ASSERT_TRUE(test::isOk(plain->compute(qm, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
    fd.col(j) = (plus - plain->jointAccelerations()) / (2 * h);
  }
  EXPECT_MATRIX_NEAR(jacobian, fd, 1e-6);
  EXPECT_GT(jacobian.cwiseAbs().maxCoeff(), 1e-2);  // not trivially zero
  test::recordError(std::string(policy_name) + "/AutoDiff d qdd/dq vs central differences",
                    test::relativeError(jacobian, fd), oracle.condition);
}

TEST(AutoDiff, RrqrDerivativeOfJointAccelerationsMatchesFiniteDifferences) {
  checkDerivative<Rrqr<ADX>>("Rrqr");
}

TEST(AutoDiff, SvdDerivativeOfJointAccelerationsMatchesFiniteDifferences) { checkDerivative<Svd<ADX>>("Svd"); }

TEST(AutoDiff, LdltRankOneDerivativeOfJointAccelerationsMatchesFiniteDifferences) {
  checkDerivative<LdltRankOne<ADX>>("LdltRankOne");
}

}  // namespace
}  // namespace vereshchagin
