// HybridDynamics, aba and rnea with Scalar = Eigen::AutoDiffScalar<Eigen::VectorXd> (the only translation
// unit of solver_tests that instantiates anything but double), for every policy: d q̈ / d q through the whole
// solver equals central finite differences of the double solver, on a small well-conditioned chain
// with m = 2 feasible rows (one spatial in the link frame on a fixed tool, one classical in
// base-aligned axes). Worst relative difference seen: 1.3e-9 (h = 1e-6, relative to
// max(1, |d q̈ / d q|)).
//
// On a free-flyer root (the same chain, nv = 6 + 4, nq = 11; see "floating bases" below), for every
// policy with m = 3 feasible rows and with m = 0: d q̈ / d q along the tangent space (q(ε) =
// integrate(q0, ε)), d q̈ / d q̇ and d q̈ / d τ against central differences of the double solver with the
// same policy, and d q̈ / d τ against the KKT solution map M⁻¹ (I − Jcᵀ L⁻¹ Jc M⁻¹). Worst relative
// differences measured (h = 1e-6, relative to max(1, |derivative|), tolerance 1e-6): d/dq 1.1e-9,
// d/dq̇ 3.7e-9, d/dτ 5.5e-9 (pure rounding: q̈ is affine in τ); d/dτ against the KKT map 5.0e-15.
// The AutoDiff q is integrate's exact first-order jet built by hand (tangentJet), checked against
// central differences of integrate<double> (9e-11); integrate<ADX>(q0, ε) gives the same jet and, through
// every policy, the same d q̈ / d q (difference 0, tolerance 1e-12). d/dv of integrate<ADX> and d/dq1
// of difference<ADX> (tangent) match central differences of the double versions (worst 1.8e-10),
// also at v = 0 and q1 = q0, where the angle is exactly zero.
//
// aba and rnea (section "aba and rnea" at the end): d q̈ / d q and d q̈ / d q̇ of aba against central
// differences (2.3e-10, 3.6e-9), d q̈ / d τ against crba's M⁻¹ and d τ / d q̈ of rnea against M (4e-16).
// A call whose derivative count differs from the one the model's constants took in their first call
// (Eigen's make_coherent resizes them in place) is refused with InputError::DerivativeSize; it used to
// abort on an Eigen assertion.
//
// Svd and LdltRankOne used to abort here on an Eigen assertion (CwiseBinaryOp: aLhs.rows() ==
// aRhs.rows()): their factors start as setZero(), i.e. AutoDiff numbers with EMPTY derivative
// vectors, and compound expressions such as c * factor(j, k) + s * row[k] or d_j + α p² add an empty
// derivative expression to one of size n, which AutoDiffScalar<VectorXd> only reconciles for plain
// operands. The policies now give their zero-initialised storage the stream's derivative size first
// (matchDerivativeSize in spatial/autodiff.hpp; nothing for plain scalars).

#include <cmath>
#include <string>
#include <utility>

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

/// Wrenches and constraint rows as AutoDiff constants (no derivatives, n of them).
LinkWrenches<ADX> constantWrenches(const LinkWrenches<double>& in, int n) {
  LinkWrenches<ADX> out;
  for (const auto& w : in) {
    Force<ADX> f;
    for (int k = 0; k < 3; ++k) {
      f.linear()[k] = constant(w.wrench.linear()[k], n);
      f.angular()[k] = constant(w.wrench.angular()[k], n);
    }
    out.push_back(LinkWrench<ADX>{w.link, w.frame, f});
  }
  return out;
}

AccelerationConstraints<ADX> constantConstraints(const AccelerationConstraints<double>& in, int n) {
  AccelerationConstraints<ADX> out;
  for (const auto& s : in) {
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
    out.push_back(c);
  }
  return out;
}

/// The small well-conditioned chain of every test here (seed 81), fixed or on a free-flyer.
RandomModelOptions chainOptions() {
  RandomModelOptions o;
  o.links = 4;
  o.fixed_fraction = 0.0;
  o.prismatic_fraction = 0.25;
  o.rotor_inertia_fraction = 0.5;
  o.tool_frames = 1;
  return o;
}

template <typename ADPolicy>
void checkDerivative(const char* policy_name) {
  const RandomModelOptions o = chainOptions();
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
  const LinkWrenches<ADX> wrenches = constantWrenches(p.wrenches, n);
  const AccelerationConstraints<ADX> constraints = constantConstraints(p.constraints, n);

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


// --- floating bases ----------------------------------------------------------------------------------
//
// The same chain (links = 4, a tool) on a free-flyer root: nv = 6 + 4 = 10, nq = 11 (one unit
// quaternion). One AutoDiff solve per case carries N = 3 nv derivatives: slots [0, nv) the tangent
// coordinates ε of q(ε) = integrate(q0, ε), [nv, 2 nv) q̇, [2 nv, 3 nv) τ. Ground truth: central
// differences (h = 1e-6) of HybridDynamics<double, same policy>, along q(±h e_k) = integrate(q0, ±h e_k)
// for the q block (so the quaternion stays unit); d q̈ / d τ also exactly against the oracle's KKT
// solution map M⁻¹ (I − Jcᵀ L⁻¹ Jc M⁻¹) (M⁻¹ when m = 0). Tolerance 1e-6 relative to
// max(1, |derivative|): a central difference's rounding error is ~ ε_mach |q̈| / h ≈ 1e-10 |q̈|, its
// truncation error ~ h² |third derivative| ≈ 1e-12.
//
// The AutoDiff q is built by hand (tangentJet), independently of integrate<ADX> (which did not compile
// until configuration.hpp's small-angle branches became if/else on θ²; the tests after these compare the
// two). tangentJet is the exact first-order jet of ε ↦ integrate(q0, ε) at ε = 0,
// which is all AutoDiff propagates: value q0; a one-DoF coordinate moves with its ε; a free-flyer's
// position with R(quat0) ρ (V(0) = 1) and its quaternion with ½ quat0 ⊗ (0, φ), tangent to the unit
// sphere. FloatingBaseTangentJetIsTheDerivativeOfIntegrate checks it against central differences of
// integrate<double>.

ADX withDerivative(double v, int n, int slot) { return ADX(v, Eigen::VectorXd::Unit(n, slot)); }

/// q0 (nq) as AutoDiff numbers whose derivatives in slots [offset, offset + nv) of n are d/dε of
/// integrate(q0, ε) at ε = 0.
VectorX<ADX> tangentJet(const Model<double>& model, const Eigen::VectorXd& q0, int n, int offset) {
  VectorX<ADX> q(model.nq());
  for (int k = 0; k < model.nq(); ++k) q[k] = constant(q0[k], n);
  // d/dφ_c of quat ⊗ exp(φ) = ½ quat ⊗ (0, e_c), for the quaternion (w, x, y, z) at `at`.
  auto rotate = [&](int at, int first_slot) {
    const double w = q0[at];
    const Eigen::Vector3d u = q0.segment<3>(at + 1);
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(c);
      const Eigen::Vector3d xyz = 0.5 * (w * e + u.cross(e));
      q[at].derivatives()[first_slot + c] = -0.5 * u.dot(e);
      for (int r = 0; r < 3; ++r) q[at + 1 + r].derivatives()[first_slot + c] = xyz[r];
    }
  };
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const int k = model.configurationIndexOfBody(i);
    const int slot = offset + i.value();
    switch (model.bodyPlacement(i)) {
      case BodyPlacement::OneDof: q[k].derivatives()[slot] = 1.0; break;
      case BodyPlacement::FreeFlyer: {
        const Eigen::Matrix3d r = rotationFromQuaternion(q0[k + 3], q0[k + 4], q0[k + 5], q0[k + 6]);
        for (int c = 0; c < 3; ++c)
          for (int row = 0; row < 3; ++row) q[k + row].derivatives()[slot + c] = r(row, c);
        rotate(k + 3, slot + 3);
        break;
      }
      case BodyPlacement::Spherical: rotate(k, slot); break;
      case BodyPlacement::SameAsParent: break;
    }
  }
  return q;
}

const Model<double>& floatingModelDouble() {
  static const Model<double> m = withRootJoint(randomModel<double>(chainOptions(), 81), RootJoint::FreeFlyer);
  return m;
}
const Model<ADX>& floatingModelAutoDiff() {
  static const Model<ADX> m = withRootJoint(randomModel<ADX>(chainOptions(), 81), RootJoint::FreeFlyer);
  return m;
}

/// A random instant on the floating chain: q on the manifold, q̇, τ, three wrenches (one per frame,
/// one on the free-flyer's own link) and, if `constrained`, m = 3 rows: two spatial rows in the link
/// frame of the tool, one classical row in base-aligned axes on link_2.
test::Problem floatingProblem(bool constrained) {
  const Model<double>& model = floatingModelDouble();
  test::Random rng(85);
  test::Problem p;
  p.q = randomConfiguration(model, rng.engine());
  p.qd = rng.matrix(model.nv(), 1, -1.5, 1.5);
  p.tau = rng.matrix(model.nv(), 1, -10.0, 10.0);
  const std::pair<const char*, ReferenceFrame> wrenched[] = {
      {"link_0", ReferenceFrame::Base}, {"link_3", ReferenceFrame::Link}, {"tool_1", ReferenceFrame::BaseAligned}};
  for (const auto& [name, frame] : wrenched)
    p.wrenches.push_back(
        LinkWrench<double>{model.linkIndex(name), frame, Force<double>(rng.vector3(-10.0, 10.0), rng.vector3(-3.0, 3.0))});
  if (constrained)
    p.constraints = {test::randomConstraintSet(rng, model.linkIndex("tool_1"), 2, ReferenceFrame::Link,
                                               AccelerationKind::Spatial, true),
                     test::randomConstraintSet(rng, model.linkIndex("link_2"), 1, ReferenceFrame::BaseAligned,
                                               AccelerationKind::Classical, false)};
  return p;
}

template <typename ADPolicy>
void checkFloatingDerivatives(test::PolicyKind kind, bool constrained) {
  const Model<double>& md = floatingModelDouble();
  const Model<ADX>& ma = floatingModelAutoDiff();
  const int nv = md.nv(), nq = md.nq(), n = 3 * nv;
  ASSERT_EQ(nv, 10);
  ASSERT_EQ(nq, 11);
  ASSERT_EQ(md.bodyPlacement(BodyIndex(0)), BodyPlacement::FreeFlyer);
  const test::Problem p = floatingProblem(constrained);
  const int m = constraintRowCount(p.constraints);
  ASSERT_EQ(m, constrained ? 3 : 0);
  const test::Oracle oracle = test::kktOracle(md, p);
  ASSERT_EQ(oracle.rank, m);
  ASSERT_LT(oracle.condition, 1e3);

  const VectorX<ADX> q = tangentJet(md, p.q, n, 0);
  VectorX<ADX> qd(nv), tau(nv);
  for (int i = 0; i < nv; ++i) {
    qd[i] = withDerivative(p.qd[i], n, nv + i);
    tau[i] = withDerivative(p.tau[i], n, 2 * nv + i);
  }
  Vector3<ADX> gravity;
  for (int k = 0; k < 3; ++k) gravity[k] = constant(p.gravity[k], n);

  HybridDynamics<ADX, ADPolicy> solver(ma, m);
  ASSERT_TRUE(test::isOk(
      solver.compute(q, qd, tau, gravity, constantWrenches(p.wrenches, n), constantConstraints(p.constraints, n))));
  Eigen::VectorXd qdd_value(nv);
  Eigen::MatrixXd jacobian(nv, n);
  for (int i = 0; i < nv; ++i) {
    const ADX& x = solver.jointAccelerations()[i];
    qdd_value[i] = x.value();
    ASSERT_EQ(x.derivatives().size(), n) << "qdd[" << i << "] lost its derivatives";
    jacobian.row(i) = x.derivatives();
  }
  EXPECT_MATRIX_NEAR(qdd_value, oracle.qdd, 1e-10);

  // Central differences of the double solver with the same policy.
  const double h = 1e-6;
  const auto plain = test::makeSolver(kind, md, m);
  auto qdd_at = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, const Eigen::VectorXd& tt) {
    EXPECT_TRUE(test::isOk(plain->compute(qq, vv, tt, p.gravity, p.wrenches, p.constraints)));
    return Eigen::VectorXd(plain->jointAccelerations());
  };
  Eigen::MatrixXd fd_q(nv, nv), fd_qd(nv, nv), fd_tau(nv, nv);
  for (int j = 0; j < nv; ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(nv, j);
    const Eigen::VectorXd qp = integrate(md, p.q, e, 1.0), qm = integrate(md, p.q, Eigen::VectorXd(-e), 1.0);
    fd_q.col(j) = (qdd_at(qp, p.qd, p.tau) - qdd_at(qm, p.qd, p.tau)) / (2 * h);
    fd_qd.col(j) = (qdd_at(p.q, p.qd + e, p.tau) - qdd_at(p.q, p.qd - e, p.tau)) / (2 * h);
    fd_tau.col(j) = (qdd_at(p.q, p.qd, p.tau + e) - qdd_at(p.q, p.qd, p.tau - e)) / (2 * h);
  }
  const Eigen::MatrixXd d_q = jacobian.leftCols(nv), d_qd = jacobian.middleCols(nv, nv), d_tau = jacobian.rightCols(nv);
  EXPECT_MATRIX_NEAR(d_q, fd_q, 1e-6);
  EXPECT_MATRIX_NEAR(d_qd, fd_qd, 1e-6);
  EXPECT_MATRIX_NEAR(d_tau, fd_tau, 1e-6);
  // Not trivially zero; the free-flyer's rotation columns (the quaternion's tangent) matter.
  EXPECT_GT(d_q.middleCols(3, 3).cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_GT(d_q.rightCols(nv - 6).cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_GT(d_qd.cwiseAbs().maxCoeff(), 1e-2);

  // d q̈ / d τ exactly: the KKT solution map M⁻¹ (I − Jcᵀ L⁻¹ Jc M⁻¹), which Jc annihilates.
  const Eigen::MatrixXd m_inv = oracle.mass.inverse();
  Eigen::MatrixXd expected_tau = m_inv;
  if (m > 0) {
    const Eigen::MatrixXd l = oracle.jc * m_inv * oracle.jc.transpose();
    expected_tau -= m_inv * oracle.jc.transpose() * l.inverse() * oracle.jc * m_inv;
    EXPECT_MATRIX_NEAR(Eigen::MatrixXd(oracle.jc * d_tau), Eigen::MatrixXd::Zero(m, nv), 1e-10);
  }
  EXPECT_MATRIX_NEAR(d_tau, expected_tau, 1e-9);

  const std::string key = "floating " + test::policyName(kind) + (constrained ? " m=3" : " m=0") + "/AutoDiff ";
  test::recordError(key + "d qdd/dq (tangent) vs central differences", test::relativeError(d_q, fd_q), oracle.condition);
  test::recordError(key + "d qdd/dqd vs central differences", test::relativeError(d_qd, fd_qd), oracle.condition);
  test::recordError(key + "d qdd/dtau vs central differences", test::relativeError(d_tau, fd_tau), oracle.condition);
  test::recordError(key + "d qdd/dtau vs the KKT solution map", test::relativeError(d_tau, expected_tau), oracle.condition);
}

TEST(AutoDiff, FloatingBaseTangentJetIsTheDerivativeOfIntegrate) {
  const Model<double>& md = floatingModelDouble();
  const int nv = md.nv(), nq = md.nq();
  const test::Problem p = floatingProblem(false);
  const VectorX<ADX> jet = tangentJet(md, p.q, nv, 0);
  const double h = 1e-6;
  Eigen::MatrixXd d(nq, nv), fd(nq, nv);
  for (int k = 0; k < nq; ++k) {
    EXPECT_EQ(jet[k].value(), p.q[k]);
    d.row(k) = jet[k].derivatives();
  }
  for (int j = 0; j < nv; ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(nv, j);
    fd.col(j) = (integrate(md, p.q, e, 1.0) - integrate(md, p.q, Eigen::VectorXd(-e), 1.0)) / (2 * h);
  }
  EXPECT_MATRIX_NEAR(d, fd, 1e-8);
  // The quaternion's derivative is tangent to the unit sphere.
  const int qw = md.quaternionIndexOfBody(BodyIndex(0));
  ASSERT_GE(qw, 0);
  EXPECT_LT((p.q.segment<4>(qw).transpose() * d.middleRows(qw, 4)).cwiseAbs().maxCoeff(), 1e-15);
  test::recordError("floating/AutoDiff tangent jet vs central differences of integrate", test::relativeError(d, fd));
}

TEST(AutoDiff, FloatingBaseRrqrDerivativesMatchFiniteDifferences) {
  checkFloatingDerivatives<Rrqr<ADX>>(test::PolicyKind::Rrqr, true);
}
TEST(AutoDiff, FloatingBaseSvdDerivativesMatchFiniteDifferences) {
  checkFloatingDerivatives<Svd<ADX>>(test::PolicyKind::Svd, true);
}
TEST(AutoDiff, FloatingBaseLdltRankOneDerivativesMatchFiniteDifferences) {
  checkFloatingDerivatives<LdltRankOne<ADX>>(test::PolicyKind::LdltRankOne, true);
}
// m = 0: the solver's sweep is ABA (aba() itself is instantiated for no AutoDiffScalar<VectorXd>).
TEST(AutoDiff, FloatingBaseUnconstrainedRrqrDerivativesMatchFiniteDifferences) {
  checkFloatingDerivatives<Rrqr<ADX>>(test::PolicyKind::Rrqr, false);
}
TEST(AutoDiff, FloatingBaseUnconstrainedSvdDerivativesMatchFiniteDifferences) {
  checkFloatingDerivatives<Svd<ADX>>(test::PolicyKind::Svd, false);
}
TEST(AutoDiff, FloatingBaseUnconstrainedLdltRankOneDerivativesMatchFiniteDifferences) {
  checkFloatingDerivatives<LdltRankOne<ADX>>(test::PolicyKind::LdltRankOne, false);
}


// --- integrate and difference in AutoDiff ----------------------------------------------------------
//
// integrate<ADX> and difference<ADX> on the floating chain. Ground truth: central differences
// (h = 1e-6) of integrate<double> / difference<double>, compared coordinate by coordinate. For
// integrate that is in q itself (nq rows): q ⊕ v dt is smooth in v and nothing in it flips a
// quaternion's sign, so each coordinate of q has a central difference, and comparing all of them
// also checks the component normal to the unit sphere (zero), which a comparison through
// difference<double> would project away. difference's output is already in the tangent space (nv).
// Each case includes the point where the small-angle branches are taken at exactly zero angle (v = 0,
// q1 = q0), where the derivative of sqrt(θ²) would be 0·∞ = NaN, and one where they are taken at a
// small nonzero angle.

/// The derivative matrix (rows: x's entries, columns: n slots) of AutoDiff numbers; an entry without
/// derivatives is a constant (zero row).
Eigen::MatrixXd derivativesOf(const VectorX<ADX>& x, int n) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(x.size(), n);
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    if (x[k].derivatives().size() == 0) continue;
    EXPECT_EQ(x[k].derivatives().size(), n) << "entry " << k;
    d.row(k) = x[k].derivatives();
  }
  return d;
}
Eigen::VectorXd valuesOf(const VectorX<ADX>& x) {
  Eigen::VectorXd v(x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) v[k] = x[k].value();
  return v;
}
VectorX<ADX> constantVector(const Eigen::VectorXd& x, int n) {
  VectorX<ADX> out(x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) out[k] = constant(x[k], n);
  return out;
}
/// x as AutoDiff numbers with the unit derivatives: x[k] is variable k of x.size().
VectorX<ADX> variables(const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  VectorX<ADX> out(n);
  for (int k = 0; k < n; ++k) out[k] = withDerivative(x[k], n, k);
  return out;
}

/// d/dv of integrate(q0, v, dt) at v0, in AutoDiff and by central differences of the double version.
void checkIntegrateDerivative(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double dt, const std::string& key,
                              Eigen::MatrixXd* derivative = nullptr) {
  const Model<double>& md = floatingModelDouble();
  const Model<ADX>& ma = floatingModelAutoDiff();
  const int nv = md.nv(), nq = md.nq();
  const VectorX<ADX> q1 = integrate(ma, constantVector(q0, nv), variables(v0), constant(dt, nv));
  ASSERT_EQ(q1.size(), nq);
  const Eigen::MatrixXd d = derivativesOf(q1, nv);
  ASSERT_TRUE(d.allFinite()) << key << ":\n" << d;
  EXPECT_MATRIX_NEAR(valuesOf(q1), integrate(md, q0, v0, dt), 1e-14);

  const double h = 1e-6;
  Eigen::MatrixXd fd(nq, nv);
  for (int j = 0; j < nv; ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(nv, j);
    fd.col(j) = (integrate(md, q0, Eigen::VectorXd(v0 + e), dt) - integrate(md, q0, Eigen::VectorXd(v0 - e), dt)) / (2 * h);
  }
  EXPECT_MATRIX_NEAR(d, fd, 1e-8) << key;
  // The one-DoF coordinates move with v dt; the quaternion's derivative is tangent to the unit sphere.
  EXPECT_MATRIX_NEAR(d.bottomRightCorner(nq - 7, nv - 6), Eigen::MatrixXd::Identity(nq - 7, nv - 6) * dt, 1e-14);
  const int qw = md.quaternionIndexOfBody(BodyIndex(0));
  const Eigen::Vector4d quat1 = valuesOf(q1).segment<4>(qw);
  EXPECT_LT((quat1.transpose() * d.middleRows(qw, 4)).cwiseAbs().maxCoeff(), 1e-14) << key;
  EXPECT_GT(d.middleRows(qw, 4).cwiseAbs().maxCoeff(), 1e-2 * dt) << key;  // not trivially zero
  test::recordError("floating/AutoDiff d integrate/dv " + key + " vs central differences", test::relativeError(d, fd));
  if (derivative != nullptr) *derivative = d;
}

TEST(AutoDiff, FloatingBaseIntegrateDerivativeMatchesFiniteDifferences) {
  const Model<double>& md = floatingModelDouble();
  const int nv = md.nv();
  const test::Problem p = floatingProblem(false);
  const double dt = 0.7;
  test::Random rng(86);
  const Eigen::VectorXd v = rng.matrix(nv, 1, -1.5, 1.5);
  checkIntegrateDerivative(p.q, v, dt, "at v != 0");
  // |φ dt| ≈ 1e-5: the small-angle series with θ > 0 (θ² < 1e-8).
  Eigen::VectorXd v_small = v;
  v_small.segment<3>(3) *= 1e-5 / (dt * v.segment<3>(3).norm());
  checkIntegrateDerivative(p.q, v_small, dt, "at a small angle");
  ASSERT_LT((dt * v_small.segment<3>(3)).squaredNorm(), 1e-8);

  // v = 0: θ = 0 exactly. The derivative is then the tangent jet (built by hand, above) times dt.
  Eigen::MatrixXd at_zero;
  checkIntegrateDerivative(p.q, Eigen::VectorXd::Zero(nv), dt, "at v = 0", &at_zero);
  const Eigen::MatrixXd jet = derivativesOf(tangentJet(md, p.q, nv, 0), nv);
  EXPECT_MATRIX_NEAR(at_zero, Eigen::MatrixXd(dt * jet), 1e-14);
  test::recordError("floating/AutoDiff d integrate/dv at v = 0 vs dt * tangentJet",
                    test::relativeError(at_zero, dt * jet));
}

/// d/dε of difference(q0, q1 ⊕ ε) at ε = 0, with q1 ⊕ ε the hand-built jet, against central
/// differences of difference<double>(q0, integrate<double>(q1, ±h e_j)).
Eigen::MatrixXd checkDifferenceDerivative(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const std::string& key) {
  const Model<double>& md = floatingModelDouble();
  const Model<ADX>& ma = floatingModelAutoDiff();
  const int nv = md.nv();
  const VectorX<ADX> v = difference(ma, constantVector(q0, nv), tangentJet(md, q1, nv, 0));
  const Eigen::MatrixXd d = derivativesOf(v, nv);
  EXPECT_TRUE(d.allFinite()) << key << ":\n" << d;
  EXPECT_MATRIX_NEAR(valuesOf(v), difference(md, q0, q1), 1e-14);

  const double h = 1e-6;
  Eigen::MatrixXd fd(nv, nv);
  for (int j = 0; j < nv; ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(nv, j);
    fd.col(j) = (difference(md, q0, integrate(md, q1, e, 1.0)) - difference(md, q0, integrate(md, q1, Eigen::VectorXd(-e), 1.0))) /
                (2 * h);
  }
  EXPECT_MATRIX_NEAR(d, fd, 1e-8) << key;
  test::recordError("floating/AutoDiff d difference/dq1 (tangent) " + key + " vs central differences",
                    test::relativeError(d, fd));
  return d;
}

TEST(AutoDiff, FloatingBaseDifferenceDerivativeMatchesFiniteDifferences) {
  const Model<double>& md = floatingModelDouble();
  const int nv = md.nv();
  const test::Problem p = floatingProblem(false);
  test::Random rng(87);
  // q1 far from q0 (a rotation of about 2 rad), then near it (θ ≈ 1e-5: the log's and V⁻¹'s series
  // with θ > 0).
  const Eigen::VectorXd far = integrate(md, p.q, Eigen::VectorXd(rng.matrix(nv, 1, -1.0, 1.0)), 1.0);
  const Eigen::MatrixXd d_far = checkDifferenceDerivative(p.q, far, "far");
  EXPECT_GT((d_far - Eigen::MatrixXd::Identity(nv, nv)).cwiseAbs().maxCoeff(), 1e-2);  // V⁻¹ and the log matter
  checkDifferenceDerivative(p.q, integrate(md, p.q, Eigen::VectorXd(rng.matrix(nv, 1, -1e-5, 1e-5)), 1.0), "near");
  // q1 = q0: the relative rotation is exactly the identity (s = 0). difference(q0, q0 ⊕ ε) = ε, so
  // the derivative is the identity.
  const Eigen::MatrixXd d_same = checkDifferenceDerivative(p.q, p.q, "at q1 = q0");
  EXPECT_MATRIX_NEAR(d_same, Eigen::MatrixXd::Identity(nv, nv), 1e-14);
  test::recordError("floating/AutoDiff d difference/dq1 at q1 = q0 vs identity",
                    test::relativeError(d_same, Eigen::MatrixXd::Identity(nv, nv)));
}

/// d q̈ / dε through HybridDynamics<ADX, Policy> with q = integrate<ADX>(q0, ε, 1) at ε = 0 equals the
/// same with q = tangentJet (the hand-built jet): two routes to the same first-order jet of q.
template <typename ADPolicy>
void checkIntegrateJetThroughSolver(test::PolicyKind kind, bool constrained) {
  const Model<double>& md = floatingModelDouble();
  const Model<ADX>& ma = floatingModelAutoDiff();
  const int nv = md.nv();
  const test::Problem p = floatingProblem(constrained);
  const int m = constraintRowCount(p.constraints);
  const VectorX<ADX> q_integrate = integrate(ma, constantVector(p.q, nv), variables(Eigen::VectorXd::Zero(nv)), constant(1.0, nv));
  const VectorX<ADX> q_jet = tangentJet(md, p.q, nv, 0);
  EXPECT_MATRIX_NEAR(valuesOf(q_integrate), p.q, 1e-14);
  EXPECT_MATRIX_NEAR(derivativesOf(q_integrate, nv), derivativesOf(q_jet, nv), 1e-14);

  auto solve = [&](const VectorX<ADX>& q, Eigen::VectorXd& value) {
    HybridDynamics<ADX, ADPolicy> solver(ma, m);
    Vector3<ADX> gravity;
    for (int k = 0; k < 3; ++k) gravity[k] = constant(p.gravity[k], nv);
    EXPECT_TRUE(test::isOk(solver.compute(q, constantVector(p.qd, nv), constantVector(p.tau, nv), gravity,
                                          constantWrenches(p.wrenches, nv), constantConstraints(p.constraints, nv))));
    value = valuesOf(solver.jointAccelerations());
    return derivativesOf(solver.jointAccelerations(), nv);
  };
  Eigen::VectorXd value_integrate, value_jet;
  const Eigen::MatrixXd d_integrate = solve(q_integrate, value_integrate), d_jet = solve(q_jet, value_jet);
  ASSERT_TRUE(d_integrate.allFinite());
  EXPECT_MATRIX_NEAR(value_integrate, value_jet, 1e-12);
  EXPECT_MATRIX_NEAR(d_integrate, d_jet, 1e-12);
  EXPECT_GT(d_integrate.middleCols(3, 3).cwiseAbs().maxCoeff(), 1e-2);  // the quaternion's tangent matters
  test::recordError("floating " + test::policyName(kind) + (constrained ? " m=3" : " m=0") +
                        "/AutoDiff d qdd/dq, q = integrate<ADX>(q0, eps) vs the hand-built jet",
                    test::relativeError(d_integrate, d_jet));
}

TEST(AutoDiff, FloatingBaseIntegrateJetThroughSolverEqualsHandBuiltJet) {
  checkIntegrateJetThroughSolver<Rrqr<ADX>>(test::PolicyKind::Rrqr, true);
  checkIntegrateJetThroughSolver<Svd<ADX>>(test::PolicyKind::Svd, true);
  checkIntegrateJetThroughSolver<LdltRankOne<ADX>>(test::PolicyKind::LdltRankOne, true);
  checkIntegrateJetThroughSolver<Rrqr<ADX>>(test::PolicyKind::Rrqr, false);
}

// --- aba and rnea --------------------------------------------------------------------------------------
//
// The classical algorithms with AutoDiff scalars, on the fixed-base chain above (prismatic joints, rotor
// inertia, two external wrenches). One aba call carries 3 n derivatives (q, q̇, τ); ground truth: central
// differences of aba<double> for q and q̇, and for τ the inverse of the mass matrix that crba<double>
// forms (q̈ is affine in τ with slope M⁻¹). One rnea call at the q̈ found carries n derivatives (q̈):
// it must return the τ that went in, with dτ/dq̈ = M.

TEST(AutoDiff, AbaAndRneaDerivativesMatchFiniteDifferencesAndTheMassMatrix) {
  const RandomModelOptions o = chainOptions();
  const Model<double> md = randomModel<double>(o, 81);
  const Model<ADX> ma = randomModel<ADX>(o, 81);
  const int n = md.dof(), slots = 3 * n;
  test::Random rng(83);
  const test::Problem p = test::randomState(md, rng, 2);
  ASSERT_EQ(p.wrenches.size(), 2u);
  Workspace<double> wd(md);
  Workspace<ADX> wa(ma);
  auto aba_at = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
    Eigen::VectorXd qdd(n);
    EXPECT_TRUE(test::isOk(aba(md, wd, q, qd, tau, p.gravity, p.wrenches, qdd)));
    return qdd;
  };

  VectorX<ADX> q(n), qd(n), tau(n), qdd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = withDerivative(p.q[i], slots, i);
    qd[i] = withDerivative(p.qd[i], slots, n + i);
    tau[i] = withDerivative(p.tau[i], slots, 2 * n + i);
  }
  Vector3<ADX> gravity;
  for (int k = 0; k < 3; ++k) gravity[k] = constant(p.gravity[k], slots);
  ASSERT_TRUE(test::isOk(aba(ma, wa, q, qd, tau, gravity, constantWrenches(p.wrenches, slots), qdd)));
  const Eigen::VectorXd qdd_value = valuesOf(qdd);
  const Eigen::MatrixXd jacobian = derivativesOf(qdd, slots);
  ASSERT_TRUE(jacobian.allFinite());
  EXPECT_MATRIX_NEAR(qdd_value, aba_at(p.q, p.qd, p.tau), 1e-12);

  const double h = 1e-6;
  Eigen::MatrixXd fd_q(n, n), fd_qd(n, n);
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(n, j);
    fd_q.col(j) = (aba_at(p.q + e, p.qd, p.tau) - aba_at(p.q - e, p.qd, p.tau)) / (2 * h);
    fd_qd.col(j) = (aba_at(p.q, p.qd + e, p.tau) - aba_at(p.q, p.qd - e, p.tau)) / (2 * h);
  }
  Eigen::MatrixXd mass(n, n);
  ASSERT_TRUE(test::isOk(crba(md, wd, p.q, mass)));
  const Eigen::MatrixXd m_inv = mass.inverse();
  const Eigen::MatrixXd d_q = jacobian.leftCols(n), d_qd = jacobian.middleCols(n, n), d_tau = jacobian.rightCols(n);
  EXPECT_MATRIX_NEAR(d_q, fd_q, 1e-6);
  EXPECT_MATRIX_NEAR(d_qd, fd_qd, 1e-6);
  EXPECT_MATRIX_NEAR(d_tau, m_inv, 1e-10);
  EXPECT_GT(d_q.cwiseAbs().maxCoeff(), 1e-2);  // not trivially zero
  EXPECT_GT(d_qd.cwiseAbs().maxCoeff(), 1e-2);

  // Another derivative count: another model (the first one's constants now carry 3 n derivatives).
  const Model<ADX> ma_n = randomModel<ADX>(o, 81);
  Workspace<ADX> wa_n(ma_n);
  VectorX<ADX> qdd_variable(n), tau_back(n);
  for (int i = 0; i < n; ++i) qdd_variable[i] = withDerivative(qdd_value[i], n, i);
  Vector3<ADX> gravity_n;
  for (int k = 0; k < 3; ++k) gravity_n[k] = constant(p.gravity[k], n);
  ASSERT_TRUE(test::isOk(rnea(ma_n, wa_n, constantVector(p.q, n), constantVector(p.qd, n), qdd_variable, gravity_n,
                              constantWrenches(p.wrenches, n), tau_back)));
  EXPECT_MATRIX_NEAR(valuesOf(tau_back), p.tau, 1e-9);
  EXPECT_MATRIX_NEAR(derivativesOf(tau_back, n), mass, 1e-12);

  test::recordError("aba/AutoDiff d qdd/dq vs central differences", test::relativeError(d_q, fd_q));
  test::recordError("aba/AutoDiff d qdd/dqd vs central differences", test::relativeError(d_qd, fd_qd));
  test::recordError("aba/AutoDiff d qdd/dtau vs crba's inverse mass matrix", test::relativeError(d_tau, m_inv));
  test::recordError("rnea/AutoDiff d tau/dqdd vs crba's mass matrix",
                    test::relativeError(derivativesOf(tau_back, n), mass));
}

// Eigen's AutoDiffScalar gives the model's constants the derivative count of their first call, in place
// (algorithms/derivative_counts.hpp). A call with another count used to abort on an Eigen assertion
// (and to read past the end of derivative vectors with NDEBUG); now it is refused with DerivativeSize,
// as are inputs whose counts differ among themselves, and the model keeps working with its own count.
TEST(AutoDiff, AnotherDerivativeCountThanTheModelsIsRefused) {
  const RandomModelOptions o = chainOptions();
  const Model<double> md = randomModel<double>(o, 81);
  const int n = md.dof();
  test::Random rng(84);
  const test::Problem p = test::randomState(md, rng, 0);
  auto variables = [&](const Eigen::VectorXd& x, int count, int first) {
    VectorX<ADX> out(x.size());
    for (Eigen::Index k = 0; k < x.size(); ++k) out[k] = withDerivative(x[k], count, first + static_cast<int>(k));
    return out;
  };
  auto gravityWith = [&](int count) {
    Vector3<ADX> g;
    for (int k = 0; k < 3; ++k) g[k] = constant(p.gravity[k], count);
    return g;
  };
  auto refused = [](const Status& s, int expected, int actual) {
    return s.error == InputError::DerivativeSize && s.expected == expected && s.actual == actual;
  };

  const Model<ADX> ma = randomModel<ADX>(o, 81);
  Workspace<ADX> ws(ma);
  VectorX<ADX> qdd(n);
  ASSERT_TRUE(test::isOk(aba(ma, ws, variables(p.q, n, 0), constantVector(p.qd, n), constantVector(p.tau, n),
                             gravityWith(n), qdd)));
  const Eigen::VectorXd first = valuesOf(qdd);
  // The same model with 2 n derivatives: refused by every algorithm, before anything is computed.
  const VectorX<ADX> q2 = variables(p.q, 2 * n, 0), qd2 = constantVector(p.qd, 2 * n);
  const Status by_aba = aba(ma, ws, q2, qd2, constantVector(p.tau, 2 * n), gravityWith(2 * n), qdd);
  EXPECT_TRUE(refused(by_aba, n, 2 * n)) << describe(by_aba);
  EXPECT_NE(describe(by_aba).find("AutoDiff derivative count"), std::string::npos) << describe(by_aba);
  EXPECT_TRUE(refused(forwardKinematics(ma, ws, q2), n, 2 * n));
  EXPECT_TRUE(refused(rnea(ma, ws, q2, qd2, constantVector(p.tau, 2 * n), gravityWith(2 * n), qdd), n, 2 * n));
  MatrixX<ADX> mass(n, n);
  EXPECT_TRUE(refused(crba(ma, ws, q2, mass), n, 2 * n));
  // With its own count it still works, and gives the same numbers.
  ASSERT_TRUE(test::isOk(aba(ma, ws, variables(p.q, n, 0), constantVector(p.qd, n), constantVector(p.tau, n),
                             gravityWith(n), qdd)));
  EXPECT_MATRIX_NEAR(valuesOf(qdd), first, 0.0);

  // Inputs with different counts, on a model not used yet (q with n, τ with 2 n).
  const Model<ADX> fresh = randomModel<ADX>(o, 81);
  Workspace<ADX> ws_fresh(fresh);
  EXPECT_TRUE(refused(aba(fresh, ws_fresh, variables(p.q, n, 0), constantVector(p.qd, n),
                          variables(p.tau, 2 * n, n), gravityWith(n), qdd),
                      n, 2 * n));

  // The solver: its own copy of the model keeps the count of its first compute.
  HybridDynamics<ADX, Svd<ADX>> solver(randomModel<ADX>(o, 81), 0);
  const LinkWrenches<ADX> none;
  const AccelerationConstraints<ADX> free;
  ASSERT_TRUE(test::isOk(solver.compute(variables(p.q, n, 0), constantVector(p.qd, n), constantVector(p.tau, n),
                                        gravityWith(n), none, free)));
  EXPECT_MATRIX_NEAR(valuesOf(solver.jointAccelerations()), first, 1e-12);
  const Status by_solver =
      solver.compute(q2, qd2, constantVector(p.tau, 2 * n), gravityWith(2 * n), none, free);
  EXPECT_TRUE(refused(by_solver, n, 2 * n)) << describe(by_solver);
}

}  // namespace
}  // namespace vereshchagin
