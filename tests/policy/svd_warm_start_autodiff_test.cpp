// Svd's warm start with Scalar = Eigen::AutoDiffScalar<VectorXd>: along a short trajectory of a small
// chain, the values and the derivatives d q̈ / d q of a solver with the warm start turned on equal those
// of a fresh cold one. With AutoDiff scalars every call decomposes cold (entries of L with and without
// derivative vectors cannot share one product with a constant guess), so nothing of an earlier call
// can leak into the next.

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "vereshchagin/spatial/autodiff.hpp"  // isfinite & co. for AutoDiffScalar

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

using ADX = Eigen::AutoDiffScalar<Eigen::VectorXd>;

TEST(SvdWarmStartAutoDiff, DerivativesMatchTheColdSolve) {
  RandomModelOptions o;
  o.links = 5;
  o.fixed_fraction = 0.0;
  o.prismatic_fraction = 0.0;
  const Model<ADX> model = randomModel<ADX>(o, 97);
  const int n = model.dof();
  ASSERT_EQ(n, 5);
  // Three spatial rows at the tip, base-aligned (a feasible, well-conditioned task for this chain).
  AccelerationConstraint<ADX> set;
  set.link = model.linkOfBody(BodyIndex(n - 1));
  set.frame = ReferenceFrame::BaseAligned;
  set.directions = Matrix6X<ADX>::Identity(6, 3);
  set.acceleration_energy = VectorX<ADX>::Zero(3);
  for (int r = 0; r < 3; ++r) set.acceleration_energy[r] = ADX(0.1 * r, Eigen::VectorXd::Zero(n));
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 3; ++c) set.directions(r, c) = ADX(r == c ? 1.0 : 0.0, Eigen::VectorXd::Zero(n));
  const AccelerationConstraints<ADX> task{set};
  HybridDynamics<ADX, Svd<ADX>> warm(model, 3);
  warm.policy().setWarmStart(true);
  Vector3<ADX> gravity;
  for (int k = 0; k < 3; ++k) gravity[k] = ADX(k == 2 ? -9.81 : 0.0, Eigen::VectorXd::Zero(n));
  double worst_value = 0, worst_derivative = 0;
  int warm_sweeps = 0, cold_sweeps = 0;
  for (int step = 0; step < 20; ++step) {
    VectorX<ADX> q(n), qd(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = ADX(0.3 + 0.2 * i + 1e-3 * step * (1 + i), Eigen::VectorXd::Unit(n, i));
      qd[i] = ADX(0.1 * i, Eigen::VectorXd::Zero(n));
      tau[i] = ADX(0.5 - 0.2 * i, Eigen::VectorXd::Zero(n));
    }
    HybridDynamics<ADX, Svd<ADX>> cold(model, 3);
    ASSERT_TRUE(warm.compute(q, qd, tau, gravity, {}, task).ok());
    ASSERT_TRUE(cold.compute(q, qd, tau, gravity, {}, task).ok());
    ASSERT_EQ(warm.policy().rank(), 3);
    ASSERT_EQ(cold.policy().rank(), 3);
    warm_sweeps += warm.policy().sweeps();
    cold_sweeps += cold.policy().sweeps();
    for (int i = 0; i < n; ++i) {
      const ADX& a = warm.jointAccelerations()[i];
      const ADX& b = cold.jointAccelerations()[i];
      ASSERT_EQ(a.derivatives().size(), n);
      worst_value = std::max(worst_value, std::abs(a.value() - b.value()) / std::max(1.0, std::abs(b.value())));
      worst_derivative = std::max(worst_derivative, (a.derivatives() - b.derivatives()).cwiseAbs().maxCoeff() /
                                                        std::max(1.0, b.derivatives().cwiseAbs().maxCoeff()));
    }
  }
  EXPECT_LE(worst_value, 1e-13);
  EXPECT_LE(worst_derivative, 1e-11);
  // AutoDiff scalars always decompose cold (one_sided_jacobi_svd.hpp): turning the warm start on is
  // harmless and changes nothing, down to the number of sweeps.
  EXPECT_EQ(warm_sweeps, cold_sweeps);
  std::printf("worst relative difference: q̈ %.2g, d q̈ / d q %.2g; sweeps warm %d, cold %d\n", worst_value,
              worst_derivative, warm_sweeps, cold_sweeps);
}

}  // namespace
}  // namespace vereshchagin
