// The real-time calls allocate nothing once the Workspace exists: no operator new and no malloc
// (Eigen's heap), both counted by tests/support/no_allocation.cpp in every build type.

#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "support/algorithm_test_helpers.hpp"
#include "support/no_allocation.hpp"

namespace vereshchagin {
namespace {

using test::countAllocations;


void* volatile g_sink = nullptr;  // keeps the positive controls' allocations observable (no heap elision)

TEST(AlgorithmsNoAllocation, TheGuardSeesAllocations) {
  EXPECT_GT(countAllocations([] {
              std::vector<double> v(100, 1.0);
              g_sink = v.data();
            }),
            0u);
  EXPECT_EQ(countAllocations([] {}), 0u);
}

TEST(AlgorithmsNoAllocation, TheGuardSeesEigenHeapAllocations) {
  if (!test::countsMalloc()) GTEST_SKIP() << "this platform's malloc cannot be counted (not glibc, no sanitizer)";
  double sum = 0.0;
  EXPECT_GE(countAllocations([&sum] {
              Eigen::VectorXd v = Eigen::VectorXd::Ones(64);
              sum = v.sum();
            }),
            1u);
  EXPECT_EQ(sum, 64.0);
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
  const LinkIndex tool = model.linkIndex("tool_1");

  Workspace<double> ws(model);
  Eigen::VectorXd tau(n), qdd(n);
  Eigen::MatrixXd mass(n, n);
  Eigen::MatrixXd jacobian(6, n);
  Motion<double> jdqd, velocity, acceleration;
  Transform<double> pose;
  // The statuses are kept and checked after the guarded region (a gtest assertion allocates).
  constexpr int kCalls = 16;
  Status status[kCalls];
  int calls = 0;

  const std::size_t count = countAllocations([&] {
    status[calls++] = forwardKinematics(model, ws, s.q);
    status[calls++] = forwardKinematics(model, ws, s.q, s.qd);
    status[calls++] = forwardKinematics(model, ws, s.q, s.qd, s.qdd);
    pose = linkPose(model, ws, tool);
    for (ReferenceFrame frame : {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned}) {
      status[calls++] = linkJacobian(model, ws, tool, frame, jacobian);
      status[calls++] = linkJacobianDotTimesQd(model, ws, tool, frame, jdqd);
      velocity = linkVelocity(model, ws, tool, frame);
      acceleration = linkAcceleration(model, ws, tool, frame, AccelerationKind::Classical);
    }
    status[calls++] = rnea(model, ws, s.q, s.qd, s.qdd, gravity, tau);
    status[calls++] = rnea(model, ws, s.q, s.qd, s.qdd, gravity, no_wrenches, tau);
    status[calls++] = rnea(model, ws, s.q, s.qd, s.qdd, gravity, wrenches, tau);
    status[calls++] = crba(model, ws, s.q, mass);
    status[calls++] = aba(model, ws, s.q, s.qd, s.tau, gravity, qdd);
    status[calls++] = aba(model, ws, s.q, s.qd, s.tau, gravity, no_wrenches, qdd);
    status[calls++] = aba(model, ws, s.q, s.qd, s.tau, gravity, wrenches, qdd);
  });
  EXPECT_EQ(count, 0u);
  ASSERT_EQ(calls, kCalls);
  for (int k = 0; k < kCalls; ++k) EXPECT_TRUE(test::isOk(status[k])) << "call " << k;
  // The calls did real work (the outputs are those of fresh workspaces).
  EXPECT_TRUE(qdd.isApprox(test::forwardDynamics(model, s.q, s.qd, s.tau, gravity, wrenches), 1e-12));
  EXPECT_TRUE(mass.isApprox(test::massMatrix(model, s.q), 1e-14));
  EXPECT_GT(jacobian.cwiseAbs().maxCoeff(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(ChainAndTree, AlgorithmsNoAllocation, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "tree" : "chain"; });

}  // namespace
}  // namespace vereshchagin
