// ABA's rounding on real robots, against ground truth: the same model rebuilt in long double (64-bit
// mantissa, 2048 times finer than double) is the reference. The articulated-body sweeps run in
// root-aligned frames at each body's origin (algorithms/aba.hpp); frames at the root's origin would
// carry the moment arms to the root in every inertia and lose about three digits on the light distal
// links of these arms (1e-13 relative on the KUKA LWR), which this test would catch.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "support/random.hpp"
#include "support/status_assertions.hpp"
#include "vereshchagin/io/urdf.hpp"
#include "vereshchagin/precompiled.hpp"

namespace vereshchagin {
namespace {

using LongDouble = long double;

Model<LongDouble> inLongDouble(const Model<double>& model) {
  ModelBuilder<LongDouble> builder;
  for (const auto& link : model.linkDescriptions()) builder.addLink(link.name, link.inertia.cast<LongDouble>());
  for (const auto& joint : model.jointDescriptions()) {
    JointDescription<LongDouble> d;
    d.name = joint.name;
    d.type = joint.type;
    d.parent = joint.parent;
    d.child = joint.child;
    d.origin = joint.origin.cast<LongDouble>();
    d.axis = joint.axis.cast<LongDouble>();
    d.rotor_inertia = joint.rotor_inertia;
    builder.addJoint(d);
  }
  return builder.build();
}

void expectAbaAgreesWithLongDouble(const std::string& file, double tolerance) {
  const Model<double> model = loadUrdfFile(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/" + file);
  const Model<LongDouble> reference = inLongDouble(model);
  Workspace<double> ws(model);
  Workspace<LongDouble> ws_reference(reference);
  const int n = model.dof();
  test::Random rng(77);
  double worst = 0, largest = 1;
  for (int trial = 0; trial < 50; ++trial) {
    VectorX<double> q(n), qd(n), tau(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = rng.uniform(-2, 2);
      qd[i] = rng.uniform(-2, 2);
      tau[i] = rng.uniform(-10, 10);
    }
    VectorX<LongDouble> qdd_reference(n);
    ASSERT_TRUE(test::isOk(aba(model, ws, q, qd, tau, Vector3<double>(0, 0, -9.81), qdd)));
    ASSERT_TRUE(test::isOk(aba(reference, ws_reference, VectorX<LongDouble>(q.cast<LongDouble>()),
                               VectorX<LongDouble>(qd.cast<LongDouble>()), VectorX<LongDouble>(tau.cast<LongDouble>()),
                               Vector3<LongDouble>(0, 0, LongDouble(-9.81)), qdd_reference)));
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, static_cast<double>(std::abs(static_cast<LongDouble>(qdd[i]) - qdd_reference[i])));
      largest = std::max(largest, static_cast<double>(std::abs(qdd_reference[i])));
    }
  }
  std::printf("[ LONG DBL ] %s: max |q̈ − q̈_long double| %.3g, relative %.3g (max |q̈| %.3g)\n", file.c_str(), worst,
              worst / largest, largest);
  EXPECT_LE(worst / largest, tolerance) << file << ": max |q̈ − q̈_long double| " << worst << ", max |q̈| " << largest;
}

// Random states give |q̈| up to 5.5e3 (KUKA) and 7.7e4 (UR5): light wrists. Measured: 2.8e-15, 1.3e-15.
TEST(urdf_long_double, KukaLwrAbaKeepsFifteenDigits) { expectAbaAgreesWithLongDouble("kuka_lwr.urdf", 1e-14); }
TEST(urdf_long_double, Ur5AbaKeepsFifteenDigits) { expectAbaAgreesWithLongDouble("ur5.urdf", 1e-14); }

}  // namespace
}  // namespace vereshchagin
