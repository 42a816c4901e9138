// Every spatial operation (double) runs without touching the heap: neither through Eigen (malloc)
// nor through operator new, both counted by tests/support/no_allocation.cpp in every build type.
// Positive controls prove that both are caught.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "support/no_allocation.hpp"
#include "support/random_spatial.hpp"
#include "vereshchagin/spatial/spatial.hpp"

namespace vereshchagin {
namespace {

using test::NoAllocationGuard;


void* volatile g_sink = nullptr;  // keeps the positive control's allocation observable

struct Inputs {
  Motion<double> v, m;
  Force<double> f;
  Transform<double> x, y;
  RigidBodyInertia<double> body, body2;
  ArticulatedBodyInertia<double> abi;
  Vector6<double> raw;
  Inputs() {
    test::Random rng(61);
    v = test::randomMotion<double>(rng);
    m = test::randomMotion<double>(rng);
    f = test::randomForce<double>(rng);
    x = test::randomTransform<double>(rng);
    y = test::randomTransform<double>(rng);
    body = test::randomRigidBodyInertia<double>(rng);
    body2 = test::randomRigidBodyInertia<double>(rng);
    abi = test::randomArticulatedBodyInertia<double>(rng);
    raw = rng.matrix<6, 1>();
  }
};

/// Runs every spatial operation once and folds all results into one number, so the optimiser can
/// drop none of them and the guarded and unguarded runs can be compared.
double everySpatialOperation(const Inputs& in) {
  double sum = 0.0;
  auto add = [&sum](const auto& matrix) { sum += matrix.sum(); };
  // Motion / Force
  const Motion<double> v = Motion<double>::fromVector(in.raw);
  const Force<double> f = Force<double>::fromVector(in.raw);
  add(v.toVector());
  add(f.toVector());
  Motion<double> mv = (v + in.m) - in.v * 2.0 + 0.5 * (-in.m);
  mv += in.v;
  mv -= in.m;
  add(mv.toVector());
  Force<double> ff = (f + in.f) - in.f * 2.0 + 0.5 * (-in.f);
  ff += in.f;
  ff -= f;
  add(ff.toVector());
  add(Motion<double>::Zero().toVector());
  add(Force<double>::Zero().toVector());
  sum += in.v.isApprox(in.m) ? 1.0 : 0.0;
  sum += in.f.isApprox(ff) ? 1.0 : 0.0;
  add(in.v.cast<float>().toVector().cast<double>());
  // Products
  sum += dot(in.v, in.f) + dot(in.f, in.m);
  add(in.v.cross(in.m).toVector());
  add(crossDual(in.v, in.f).toVector());
  add(motionCrossMatrix(in.v));
  add(forceCrossMatrix(in.v));
  add(skew(in.v.linear()));
  // Transform
  const Transform<double> xy = in.x * in.y;
  const Transform<double> inv = in.x.inverse();
  add(xy.rotation());
  add(inv.translation());
  add((in.x * in.v).toVector());
  add((in.x * in.f).toVector());
  add(in.x.applyInverse(in.v).toVector());
  add(in.x.applyInverse(in.f).toVector());
  add(in.x.motionMatrix());
  add(in.x.forceMatrix());
  add(Transform<double>::Identity().motionMatrix());
  add(Transform<double>::fromRotation(in.x.rotation()).motionMatrix());
  add(Transform<double>::fromTranslation(in.x.translation()).forceMatrix());
  sum += in.x.isApprox(xy) ? 1.0 : 0.0;
  add(in.x.cast<float>().rotation().cast<double>());
  // Rigid-body inertia
  add((in.body * in.v).toVector());
  add(in.body.matrix());
  add(in.body.inertiaAboutOrigin());
  const RigidBodyInertia<double> joined = in.body + in.body2;
  RigidBodyInertia<double> acc = in.body;
  acc += in.body2;
  add(joined.matrix());
  add(acc.com());
  add((RigidBodyInertia<double>::Zero() + RigidBodyInertia<double>()).matrix());
  add(in.body.transformed(in.x).matrix());
  sum += in.body.mass() + in.body.com().sum() + in.body.inertiaAboutCom().sum();
  sum += in.body.isPhysicallyValid() ? 1.0 : 0.0;
  sum += in.body.whyNotPhysicallyValid() == nullptr ? 1.0 : 0.0;
  add(in.body.cast<float>().matrix().cast<double>());
  add(crossDual(in.v, in.body * in.v).toVector());
  // Articulated-body inertia
  const ArticulatedBodyInertia<double> a(in.body);
  ArticulatedBodyInertia<double> b = a + in.abi - ArticulatedBodyInertia<double>::Zero();
  b += in.abi;
  b += in.body2;
  add(b.matrix());
  add((in.abi * in.v).toVector());
  add(in.abi.transformed(in.x).matrix());
  add(ArticulatedBodyInertia<double>(in.abi.matrix()).matrix());
  add(in.abi.cast<float>().matrix().cast<double>());
  // Rotations
  add(rotationX(0.3));
  add(rotationY(0.4));
  add(rotationZ(0.5));
  add(rotationAxisAngle(in.v.angular().normalized().eval(), 0.7));
  add(rotationRollPitchYaw(0.1, 0.2, 0.3));
  const Eigen::Vector4d q = quaternionFromRotation(in.x.rotation());
  add(q);
  add(rotationFromQuaternion(q(0), q(1), q(2), q(3)));
  add(quaternionFromRotation(rotationX(3.1)));
  add(quaternionFromRotation(rotationY(3.1)));
  add(quaternionFromRotation(rotationZ(3.1)));
  return sum;
}

TEST(NoAllocation, EverySpatialOperation) {
  const Inputs in;
  const double unguarded = everySpatialOperation(in);
  NoAllocationGuard guard;
  const double guarded = everySpatialOperation(in);
  const std::size_t allocations = guard.stop();
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(std::isfinite(guarded));
  EXPECT_EQ(guarded, unguarded);
}

TEST(NoAllocation, OperatorNewIsCounted) {
  // Positive control for the operator-new counter (vector growth, a plain new).
  const std::size_t counted = test::countAllocations([] {
    std::vector<int> grows;
    for (int i = 0; i < 3; ++i) grows.push_back(i);
    g_sink = grows.data();
    int* p = new int(42);
    g_sink = p;
    delete p;
  });
  EXPECT_GE(counted, 2u);
  NoAllocationGuard outer;
  {
    NoAllocationGuard inner;  // guards nest
    g_sink = new double(1.0);
    EXPECT_EQ(inner.allocations(), 1u);
    delete static_cast<double*>(g_sink);
  }
  EXPECT_EQ(outer.stop(), 1u);
  EXPECT_EQ(outer.allocations(), 1u);  // frozen after stop()
}

TEST(NoAllocation, EigenHeapAllocationIsCounted) {
  // Positive control for Eigen, which allocates with malloc: a dynamic-size matrix inside the guard
  // is counted, in every build type (no assertion is involved).
  if (!test::countsMalloc()) GTEST_SKIP() << "this platform's malloc cannot be counted (not glibc, no sanitizer)";
  NoAllocationGuard guard;
  {
    Eigen::MatrixXd dynamic(8, 8);
    g_sink = dynamic.data();
  }
  EXPECT_GE(guard.stop(), 1u);
  // A fixed-size one is not an allocation.
  EXPECT_EQ(test::countAllocations([] {
              Eigen::Matrix<double, 6, 6> fixed = Eigen::Matrix<double, 6, 6>::Identity();
              g_sink = fixed.data();
            }),
            0u);
}

}  // namespace
}  // namespace vereshchagin
