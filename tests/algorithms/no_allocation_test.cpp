// The real-time calls allocate nothing once the Workspace exists: no operator new (counted) and no
// Eigen heap allocation (EIGEN_RUNTIME_NO_MALLOC is defined for this whole executable, so an Eigen
// allocation inside the guard would abort the test).

#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "algorithm_test_helpers.hpp"
#include "support/no_allocation.hpp"

namespace vereshchagin {
namespace {

using test::countAllocations;

static_assert(test::kChecksEigenAllocations, "algorithms_tests must be compiled with EIGEN_RUNTIME_NO_MALLOC");

TEST(AlgorithmsNoAllocation, TheGuardSeesAllocations) {
  EXPECT_GT(countAllocations([] {
              std::vector<double> v(100, 1.0);
              EXPECT_EQ(v.size(), 100u);
            }),
            0u);
  EXPECT_EQ(countAllocations([] {}), 0u);
}

TEST(AlgorithmsNoAllocationDeathTest, TheGuardForbidsEigenHeapAllocations) {
#ifdef NDEBUG
  GTEST_SKIP() << "Eigen's allocation check is an eigen_assert, disabled by NDEBUG";
#endif
  ::testing::FLAGS_gtest_death_test_style = "threadsafe";
  EXPECT_DEATH(
      {
        test::NoAllocationGuard guard;
        Eigen::VectorXd v = Eigen::VectorXd::Ones(64);
        guard.stop();
        std::printf("%g\n", v.sum());
      },
      "");
}

class AlgorithmsNoAllocation : public ::testing::TestWithParam<bool> {};

TEST_P(AlgorithmsNoAllocation, AlgorithmsAllocateNothingAfterTheWorkspaceExists) {
  RandomModelOptions o;
  o.links = 20;
  o.tree = GetParam();
  o.prismatic_fraction = 0.25;
  o.fixed_fraction = 0.2;
  o.rotor_inertia_fraction = 0.5;
  o.tool_frames = 2;
  const Model<double> model = randomModel<double>(o, 1234);
  const int n = model.dof();
  test::Random rng(1235);
  const test::State s = test::randomState(model, rng);
  const Eigen::Vector3d gravity = test::standardGravity();
  const LinkWrenches<double> no_wrenches;
  const LinkWrenches<double> wrenches = test::randomWrenches(model, rng, 6);
  const int tool = model.linkIndex("tool_1");

  Workspace<double> ws(model);
  Eigen::VectorXd tau(n), qdd(n);
  Eigen::MatrixXd mass(n, n);
  Matrix6X<double> jacobian(6, n);
  Motion<double> jdqd, velocity, acceleration;
  Transform<double> pose;

  const std::size_t count = countAllocations([&] {
    forwardKinematics(model, ws, s.q);
    forwardKinematics(model, ws, s.q, s.qd);
    forwardKinematics(model, ws, s.q, s.qd, s.qdd);
    pose = linkPose(model, ws, tool);
    for (Frame frame : {Frame::Base, Frame::Link, Frame::LinkBaseAligned}) {
      linkJacobian(model, ws, tool, frame, jacobian);
      jdqd = linkJacobianDotTimesQd(model, ws, tool, frame);
      velocity = linkVelocity(model, ws, tool, frame);
      acceleration = linkAcceleration(model, ws, tool, frame, AccelerationKind::Classical);
    }
    rnea(model, ws, s.q, s.qd, s.qdd, gravity, tau);
    rnea(model, ws, s.q, s.qd, s.qdd, gravity, no_wrenches, tau);
    rnea(model, ws, s.q, s.qd, s.qdd, gravity, wrenches, tau);
    crba(model, ws, s.q, mass);
    aba(model, ws, s.q, s.qd, s.tau, gravity, qdd);
    aba(model, ws, s.q, s.qd, s.tau, gravity, no_wrenches, qdd);
    aba(model, ws, s.q, s.qd, s.tau, gravity, wrenches, qdd);
  });
  EXPECT_EQ(count, 0u);
  // The calls did real work (the outputs are those of fresh workspaces).
  EXPECT_TRUE(qdd.isApprox(test::forwardDynamics(model, s.q, s.qd, s.tau, gravity, wrenches), 1e-12));
  EXPECT_TRUE(mass.isApprox(test::massMatrix(model, s.q), 1e-14));
  EXPECT_GT(jacobian.cwiseAbs().maxCoeff(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(ChainAndTree, AlgorithmsNoAllocation, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "tree" : "chain"; });

}  // namespace
}  // namespace vereshchagin
