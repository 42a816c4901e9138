// Agreement with KDL's ChainHdSolver_Vereshchagin (orocos_kdl 1.5.1), built and run live, every policy.
//
// The same chain is built in both libraries from one description: segment k has a joint (rotation
// about, or translation along, axis a_k through the segment's root frame, rotor inertia d_k), a tip
// frame F_k and an inertia written in the joint frame (after the joint, before F_k). KDL stores that
// inertia in the tip frame (F_k⁻¹ · I); we give it to link_k (our link frame = KDL's joint frame) and
// add a massless tip_k on a fixed joint at F_k, so the next joint's origin is KDL's tip and every KDL
// reference point is one of our links. KDL cannot handle fixed segments in this solver; ours
// here are exactly what KDL folds into f_tip.
//
// Conventions mapped (docs/solver.md, "For KDL users"): root_acc = −g; alfa in root orientation at the last tip =
// our LinkBaseAligned at tip_n, spatial rows; β_KDL = b + alfaᵀ[−g; 0] (KDL constrains the
// acceleration including −g); f_ext[k] in root orientation at segment k's tip = our LinkBaseAligned at
// tip_k; x[k + 1] = our linkAcceleration(tip_k, LinkBaseAligned, Spatial) + [−g; 0]; KDL's ν is ours.
//
// Cases: KDL's VereshchaginTest chain and inputs (checks the mapping against KDL itself), then 20
// random chains of 6–12 joints (revolute and prismatic, random axes, rotor inertias on some joints,
// wrenches on some segments), 1–6 orthonormal constraint rows. Tolerance relative
// 1e-10 · max(1, cond(L̃)). Worst differences seen: random chains q̈ 1.4e-14, ν 7.6e-15, x[i] 1.0e-14,
// D q̈ 5.8e-15; VereshchaginTest q̈ 2.6e-13, ν 2.1e-13 (its ν₁ ≈ 6.7e5).

#include <gtest/gtest.h>

#include "support/solver_test_support.hpp"
#include "support/matrix_compare.hpp"

#ifdef VERESHCHAGIN_HAVE_KDL

#include <cmath>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainhdsolver_vereshchagin.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "support/random_spatial.hpp"

namespace vereshchagin {
namespace {

struct SegmentSpec {
  bool prismatic = false;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double rotor = 0.0;
  Transform<double> tip;              ///< F_k: tip frame in the joint frame
  RigidBodyInertia<double> inertia;   ///< in the joint frame
};

KDL::Vector toKdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }
KDL::Frame toKdl(const Transform<double>& x) {
  const Matrix3<double>& r = x.rotation();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    toKdl(x.translation()));
}
Vector6<double> fromKdl(const KDL::Twist& t) {
  Vector6<double> v;
  v << t.vel.x(), t.vel.y(), t.vel.z(), t.rot.x(), t.rot.y(), t.rot.z();
  return v;
}

KDL::Chain kdlChain(const std::vector<SegmentSpec>& spec) {
  KDL::Chain chain;
  for (std::size_t k = 0; k < spec.size(); ++k) {
    const SegmentSpec& s = spec[k];
    const KDL::Joint joint("joint_" + std::to_string(k + 1), KDL::Vector::Zero(), toKdl(s.axis),
                           s.prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis, 1.0, 0.0, s.rotor);
    const Matrix3<double>& ic = s.inertia.inertiaAboutCom();
    const KDL::RigidBodyInertia in_joint_frame(
        s.inertia.mass(), toKdl(s.inertia.com()),
        KDL::RotationalInertia(ic(0, 0), ic(1, 1), ic(2, 2), ic(0, 1), ic(0, 2), ic(1, 2)));
    const KDL::Frame f_tip = toKdl(s.tip);
    chain.addSegment(KDL::Segment("segment_" + std::to_string(k + 1), joint, f_tip, f_tip.Inverse() * in_joint_frame));
  }
  return chain;
}

Model<double> ourChain(const std::vector<SegmentSpec>& spec, bool physical) {
  ModelBuilder<double> builder;
  builder.addLink("base");
  for (std::size_t k = 0; k < spec.size(); ++k) {
    const SegmentSpec& s = spec[k];
    const std::string n = std::to_string(k + 1);
    builder.addLink("link_" + n, s.inertia);
    builder.addLink("tip_" + n);
    builder.addJoint("joint_" + n, s.prismatic ? JointType::Prismatic : JointType::Continuous,
                     k == 0 ? "base" : "tip_" + std::to_string(k), "link_" + n, Transform<double>(), s.axis, s.rotor);
    builder.addJoint("tip_joint_" + n, JointType::Fixed, "link_" + n, "tip_" + n, s.tip);
  }
  BuildOptions options;
  options.require_physical_inertia = physical;
  return builder.build(options);
}

struct KdlResult {
  Eigen::VectorXd qdd, nu, total_torque;
  std::vector<Vector6<double>> x;  // x[k], k = 0..ns
};

KdlResult runKdl(const KDL::Chain& chain, const test::Problem& p, const Matrix6X<double>& alfa,
                 const Eigen::VectorXd& beta, const std::vector<Vector6<double>>& f_ext) {
  const unsigned n = chain.getNrOfJoints(), ns = chain.getNrOfSegments();
  const unsigned nc = static_cast<unsigned>(alfa.cols());
  const KDL::Twist root_acc(toKdl(-p.gravity), KDL::Vector::Zero());
  KDL::ChainHdSolver_Vereshchagin solver(chain, root_acc, nc);
  KDL::JntArray q(n), qd(n), qdd(n), ff(n), constraint_torques(n), total(n);
  q.data = p.q;
  qd.data = p.qd;
  ff.data = p.tau;
  KDL::Jacobian a(nc);
  a.data = alfa;
  KDL::JntArray b(nc);
  b.data = beta;
  KDL::Wrenches wrenches(ns);
  for (unsigned k = 0; k < ns; ++k)
    wrenches[k] = KDL::Wrench(KDL::Vector(f_ext[k][0], f_ext[k][1], f_ext[k][2]),
                              KDL::Vector(f_ext[k][3], f_ext[k][4], f_ext[k][5]));
  EXPECT_EQ(solver.CartToJnt(q, qd, qdd, a, b, wrenches, ff, constraint_torques), 0);
  KdlResult r;
  r.qdd = qdd.data;
  r.nu.resize(nc);  // KDL asserts the size
  solver.getContraintForceMagnitude(r.nu);
  solver.getTotalTorque(total);
  r.total_torque = total.data;
  std::vector<KDL::Twist> x(ns + 1);  // (KDL::ChainHdSolver_Vereshchagin::Twists is private)
  solver.getTransformedLinkAcceleration(x);
  for (const auto& t : x) r.x.push_back(fromKdl(t));
  return r;
}

class KdlCrossCheckTest : public ::testing::TestWithParam<test::PolicyKind> {};
INSTANTIATE_TEST_SUITE_P(Policies, KdlCrossCheckTest, ::testing::ValuesIn(test::allPolicies()),
                         test::PolicyParamName());

struct Worst {
  double qdd = 0, nu = 0, x = 0, total = 0, condition = 1;
  int count = 0;
};

/// Runs one task through KDL and through our solver and compares everything; `tol` relative.
void compare(test::PolicyKind policy, const std::vector<SegmentSpec>& spec, bool physical, const test::Problem& problem,
             const Matrix6X<double>& alfa, const Eigen::VectorXd& b, const std::vector<Vector6<double>>& f_ext,
             Worst& worst) {
  const Model<double> model = ourChain(spec, physical);
  const int ns = static_cast<int>(spec.size());
  test::Problem p = problem;
  p.wrenches.clear();
  for (int k = 0; k < ns; ++k)
    if (!f_ext[k].isZero(0.0))
      p.wrenches.push_back(LinkWrench<double>{model.linkIndex("tip_" + std::to_string(k + 1)), ReferenceFrame::BaseAligned,
                                              Force<double>::fromVector(f_ext[k])});
  AccelerationConstraint<double> set;
  set.link = model.linkIndex("tip_" + std::to_string(ns));
  set.frame = ReferenceFrame::BaseAligned;
  set.kind = AccelerationKind::Spatial;
  set.directions = alfa;
  set.acceleration_energy = b;
  p.constraints = {set};
  const test::Oracle oracle = test::kktOracle(model, p);
  const double tol = test::conditionedTolerance(oracle.condition);

  Vector6<double> minus_g;
  minus_g << -p.gravity, Eigen::Vector3d::Zero();
  const Eigen::VectorXd beta = b + alfa.transpose() * minus_g;
  const KdlResult kdl = runKdl(kdlChain(spec), p, alfa, beta, f_ext);

  const auto solver_ptr = test::makeSolver(policy, model, static_cast<int>(alfa.cols()));
  test::AnySolver& solver = *solver_ptr;
  ASSERT_TRUE(test::isOk(solver.compute(p)));
  EXPECT_MATRIX_NEAR(solver.jointAccelerations(), kdl.qdd, tol);
  EXPECT_MATRIX_NEAR(solver.constraintForces(), kdl.nu, tol);
  const Eigen::VectorXd total = solver.jointArticulatedInertias().cwiseProduct(solver.jointAccelerations());
  EXPECT_MATRIX_NEAR(total, kdl.total_torque, tol);
  Eigen::MatrixXd ours(6, ns + 1), theirs(6, ns + 1);
  ours.col(0) = minus_g;
  theirs.col(0) = kdl.x[0];
  for (int k = 1; k <= ns; ++k) {
    ours.col(k) = solver.linkAcceleration(model.linkIndex("tip_" + std::to_string(k)), ReferenceFrame::BaseAligned,
                                          AccelerationKind::Spatial)
                      .toVector() +
                  minus_g;
    theirs.col(k) = kdl.x[k];
  }
  EXPECT_MATRIX_NEAR(ours, theirs, tol);
  worst.qdd = std::max(worst.qdd, test::relativeError(solver.jointAccelerations(), kdl.qdd));
  worst.nu = std::max(worst.nu, test::relativeError(solver.constraintForces(), kdl.nu));
  worst.total = std::max(worst.total, test::relativeError(total, kdl.total_torque));
  worst.x = std::max(worst.x, test::relativeError(ours, theirs));
  worst.condition = std::max(worst.condition, oracle.condition);
  ++worst.count;
}

TEST_P(KdlCrossCheckTest, VereshchaginTestChainLive) {
  // orocos_kdl models/kukaLWR_DHnew.cpp and tests/solvertest.cpp: KDL's kukaLWR segments, non-physical inertias, rotor inertias d.
  const double h = 1.5707963;
  const double alpha[7] = {h, -h, -h, h, h, -h, 0.0};
  const double d[7] = {0.0, 0.4, 0.0, 0.39, 0.0, 0.0, 0.0};
  const double rotor[7] = {3.19, 3.05, 1.98, 2.05, 0.787, 0.391, 0.394};
  const Model<double> reference = test::kukaLwr(true, true);
  std::vector<SegmentSpec> spec(7);
  for (int k = 0; k < 7; ++k) {
    spec[k].rotor = rotor[k];
    spec[k].tip = Transform<double>(rotationX(alpha[k]), Eigen::Vector3d(0.0, -std::sin(alpha[k]) * d[k],
                                                                          std::cos(alpha[k]) * d[k]));
    spec[k].inertia = reference.linkInertia(reference.linkIndex("link_" + std::to_string(k + 1)));
  }
  test::Problem p;
  p.q = (Eigen::VectorXd(7) << 1.6, 0.0, -1.6, -1.57, 0.0, 1.57, -0.8).finished();
  p.qd = (Eigen::VectorXd(7) << 1.0, -2.0, 3.0, -4.0, 5.0, -6.0, 7.0).finished();
  p.tau = (Eigen::VectorXd(7) << 5.0, 0.0, 0.0, 0.0, 0.0, -6.0, 0.0).finished();
  Matrix6X<double> alfa = Matrix6X<double>::Zero(6, 4);
  alfa(0, 0) = alfa(1, 1) = alfa(2, 2) = alfa(5, 3) = 1.0;
  const Eigen::VectorXd b = (Eigen::VectorXd(4) << -0.5, -0.5, -9.81, 0.2).finished();
  std::vector<Vector6<double>> f_ext(7, Vector6<double>::Zero());
  f_ext[6] << 10, 15, 0, 0, 0, 5;
  Worst worst;
  compare(GetParam(), spec, false, p, alfa, b, f_ext, worst);
  const std::string key = test::policyName(GetParam()) + "/KDL live, VereshchaginTest";
  test::recordError(key + ": qdd", worst.qdd, worst.condition);
  test::recordError(key + ": nu", worst.nu, worst.condition);
}

TEST_P(KdlCrossCheckTest, RandomChains) {
  test::Random rng(9001);
  Worst worst;
  for (int chain = 0; chain < 20; ++chain) {
    SCOPED_TRACE("chain " + std::to_string(chain));
    const int n = 6 + static_cast<int>(rng.uniform(0.0, 7.0));
    std::vector<SegmentSpec> spec(static_cast<std::size_t>(n));
    for (auto& s : spec) {
      s.prismatic = rng.uniform(0.0, 1.0) < 0.2;
      s.axis = rng.unitVector();
      s.rotor = rng.uniform(0.0, 1.0) < 0.4 ? rng.uniform(0.01, 0.3) : 0.0;
      s.tip = test::randomTransform<double>(rng, 0.3);
      s.inertia = test::randomRigidBodyInertia<double>(rng, 0.5, 4.0, 0.15);
    }
    const Model<double> model = ourChain(spec, true);
    // Draw tasks until L is well enough conditioned for a meaningful comparison.
    for (int attempt = 0; attempt < 20; ++attempt) {
      test::Problem p = test::randomState(model, rng, 0);
      const int nc = 1 + static_cast<int>(rng.uniform(0.0, 6.0)) % 6;
      const AccelerationConstraint<double> set = test::randomConstraintSet(
          rng, model.linkIndex("tip_" + std::to_string(n)), nc, ReferenceFrame::BaseAligned, AccelerationKind::Spatial,
          true);
      std::vector<Vector6<double>> f_ext(static_cast<std::size_t>(n), Vector6<double>::Zero());
      for (auto& f : f_ext)
        if (rng.uniform(0.0, 1.0) < 0.3) f = Eigen::VectorXd(rng.matrix(6, 1, -5.0, 5.0));
      p.constraints = {set};
      const test::Oracle o = test::kktOracle(model, p);
      if (o.rank < nc || o.condition > 1e7) continue;
      compare(GetParam(), spec, true, p, set.directions, set.acceleration_energy, f_ext, worst);
      break;
    }
  }
  EXPECT_GE(worst.count, 18) << "too few chains had a well-conditioned task";
  const std::string key = test::policyName(GetParam()) + "/KDL live, 20 random chains";
  test::recordError(key + ": qdd", worst.qdd, worst.condition);
  test::recordError(key + ": nu", worst.nu, worst.condition);
  test::recordError(key + ": link accelerations x[i]", worst.x, worst.condition);
  test::recordError(key + ": total torque D qdd", worst.total, worst.condition);
}

}  // namespace
}  // namespace vereshchagin

#else  // VERESHCHAGIN_HAVE_KDL

TEST(KdlCrossCheck, SkippedWithoutKdl) {
  GTEST_SKIP() << "orocos_kdl was not found by CMake: the live comparison with KDL's ChainHdSolver_Vereshchagin "
                  "is not built (install liborocos-kdl-dev and reconfigure)";
}

#endif  // VERESHCHAGIN_HAVE_KDL
