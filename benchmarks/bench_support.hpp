#pragma once
// Shared set-up of the benchmark programs: the generated chains, state pools, constraint tasks, the
// KDL chain built from our model, and the one-time equivalence checks that decide whether the KDL rows
// are run at all. Everything here runs outside the timed loops.
//
// Generated chains ("mixed"): randomModel with `links = n`, no fixed joints (so dof = n), 20 %
// prismatic joints, the rest revolute or continuous, random joint axes and origins, physical random
// inertias, seed 2024 + n. The rows with constraints spread over intermediate links use revolute-only
// chains of the same kind (seed 4048 + n; see spreadConstraints for why). States: a pool of kStates random (q, q̇, τ), cycled through by every row of
// that robot (ours and KDL's alike), so that no row is timed on one lucky state; the KUKA LWR also has a
// trajectory pool (kukaTrajectory), cycled through in order, as a control loop calls the solver.

#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "vereshchagin/vereshchagin.hpp"

#ifdef VERESHCHAGIN_BENCH_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainhdsolver_vereshchagin.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#endif

namespace vbench {

using namespace vereshchagin;

constexpr int kStates = 16;

inline Eigen::Vector3d gravity() { return Eigen::Vector3d(0.0, 0.0, -9.81); }

/// One state of the pool.
struct State {
  Eigen::VectorXd q, qd, tau, qdd;  ///< qdd: the input of the inverse-dynamics rows
};

/// A robot with its state pool (and, when KDL is there, the same robot and states as KDL sees them).
struct Robot {
  std::string name;  ///< "chain" or "kuka"
  Model<double> model;
  std::vector<State> states;
  LinkWrenches<double> no_wrenches;
};

/// The generated chain of n bodies (see the file comment): mixed joints, or revolute/continuous only.
inline Model<double> randomChain(int n, bool revolute_only = false) {
  RandomModelOptions options;
  options.links = n;
  options.tree = false;
  options.fixed_fraction = 0.0;
  options.prismatic_fraction = revolute_only ? 0.0 : 0.2;
  options.random_axes = true;
  return randomModel<double>(options, static_cast<std::uint32_t>((revolute_only ? 4048 : 2024) + n));
}

/// kStates random states: q, q̇, q̈ uniform in [−1, 1), τ uniform in [−5, 5).
inline std::vector<State> randomStates(int dof, std::uint32_t seed) {
  std::vector<State> states;
  for (int k = 0; k < kStates; ++k) {
    const auto s = seed + 4u * static_cast<std::uint32_t>(k);
    states.push_back({randomJointVector<double>(dof, s, 1.0), randomJointVector<double>(dof, s + 1, 1.0),
                      randomJointVector<double>(dof, s + 2, 5.0), randomJointVector<double>(dof, s + 3, 1.0)});
  }
  return states;
}

/// The KUKA LWR's state pool. Regular: the bending joints a2, a4, a6 at 0.3–1.4 rad with random sign,
/// the others and q̇ in [−1, 1), τ in [−5, 5). Stretched: the same with q = 0 (the arm straight up,
/// rank J = 3).
inline std::vector<State> kukaStates(bool stretched) {
  std::vector<State> states = randomStates(7, 4242u);
  for (int k = 0; k < kStates; ++k) {
    State& s = states[static_cast<std::size_t>(k)];
    const Eigen::VectorXd magnitude = randomJointVector<double>(7, 900u + static_cast<std::uint32_t>(k), 1.0);
    for (int j : {1, 3, 5}) {
      const double u = magnitude[j];  // in [−1, 1): sign and size
      s.q[j] = (u < 0 ? -1.0 : 1.0) * (0.3 + 1.1 * std::abs(u));
    }
    if (stretched) s.q.setZero();
  }
  return states;
}

/// The KUKA LWR's trajectory pool: what a 1 kHz controller sees. kTrajectoryStates samples, 1 ms apart,
/// of one period (2 s) of a smooth closed joint trajectory, so that cycling through the pool never jumps:
/// q(t) = c(t) (q_bent + 0.3 sin(2π·3t/T + φ_j)) with c(t) = (1 + cos 2πt/T)/2, from a regular bent pose
/// (the bending joints a2, a4, a6 at 1.0, −1.2, 0.9 rad) through the regular region into the stretched
/// pose q = 0 exactly (at t = T/2, sample kTrajectoryStates/2) and back; q̇ is its exact derivative,
/// τ = 5 sin(2πt/T + j), the q̈ of the inverse-dynamics rows its second derivative.
constexpr int kTrajectoryStates = 2000;

inline std::vector<State> kukaTrajectory() {
  const double period = 2.0, pi = 3.14159265358979323846;
  const double bent[7] = {0.4, 1.0, -0.5, -1.2, 0.6, 0.9, -0.3};
  std::vector<State> states;
  for (int k = 0; k < kTrajectoryStates; ++k) {
    const double phase = pi * (2.0 * k / kTrajectoryStates), w = 2.0 * pi / period;  // phase = w t, exactly π at T/2
    const double c = 0.5 * (1.0 + std::cos(phase)), dc = -0.5 * w * std::sin(phase), ddc = -0.5 * w * w * std::cos(phase);
    State s{Eigen::VectorXd(7), Eigen::VectorXd(7), Eigen::VectorXd(7), Eigen::VectorXd(7)};
    for (int j = 0; j < 7; ++j) {
      const double d = bent[j] + 0.3 * std::sin(3.0 * phase + j), dd = 0.9 * w * std::cos(3.0 * phase + j),
                   ddd = -2.7 * w * w * std::sin(3.0 * phase + j);
      s.q[j] = c * d;
      s.qd[j] = dc * d + c * dd;
      s.qdd[j] = ddc * d + 2.0 * dc * dd + c * ddd;
      s.tau[j] = 5.0 * std::sin(phase + j);
    }
    states.push_back(s);
  }
  return states;
}

/// The set rows: unit constraint forces [f; n] along the first m axes of ReferenceFrame::BaseAligned
/// (m = 1: linear x; 3: linear x, y, z; 6: the full spatial acceleration), b = 0 (hold the tool point
/// and, for m = 6, the orientation: no true acceleration along those rows).
inline AccelerationConstraint<double> alignedSet(LinkIndex link, int rows) {
  AccelerationConstraint<double> set;
  set.link = link;
  set.frame = ReferenceFrame::BaseAligned;
  set.kind = AccelerationKind::Spatial;
  set.directions = Matrix6X<double>::Identity(6, 6).leftCols(rows);
  set.acceleration_energy = Eigen::VectorXd::Zero(rows);
  return set;
}

/// m rows on the link of the last body (what KDL's solver can express); empty for m = 0.
inline AccelerationConstraints<double> tipConstraints(const Model<double>& model, int m) {
  if (m == 0) return {};
  return {alignedSet(model.linkOfBody(BodyIndex(model.dof() - 1)), m)};
}

/// Many constraints spread over intermediate links: a full 6-row set on the link of every 6th body
/// (bodies 5, 11, 17, ...), then, if `rows` is not a multiple of 6, the remaining rows on the last body
/// along fixed generic unit directions. Each 6-row set pins its link completely, so the sub-chain of 6
/// joints between two consecutive sets is what carries it (block-triangular, well conditioned). One row
/// on every link would not do: a linear row at the origin of a link whose revolute axis passes through
/// that origin has a zero diagonal in the (triangular) task Jacobian, so it is always lost. And the
/// chain must be revolute-only: with 20 % prismatic joints, some of 83 six-joint blocks have four or
/// more prismatic joints, which cannot produce three independent angular accelerations (on the mixed
/// 500-chain two rows are exactly lost, λ̃_min ≈ 1e-35), and the rows would time the singular path.
inline AccelerationConstraints<double> spreadConstraints(const Model<double>& model, int rows) {
  AccelerationConstraints<double> sets;
  int left = rows;
  for (int body = 5; body < model.dof() && left >= 6; body += 6, left -= 6)
    sets.push_back(alignedSet(model.linkOfBody(BodyIndex(body)), 6));
  if (left > 0) {
    AccelerationConstraint<double> set = alignedSet(model.linkOfBody(BodyIndex(model.dof() - 1)), left);
    for (int c = 0; c < left; ++c) {
      Vector6<double> d;
      for (int r = 0; r < 6; ++r) d[r] = std::cos(1.0 + 0.7 * r + 2.3 * c);  // generic, fixed
      set.directions.col(c) = d.normalized();
    }
    sets.push_back(set);
  }
  return sets;
}

inline int rowCount(const AccelerationConstraints<double>& sets) { return constraintRowCount(sets); }

#ifdef VERESHCHAGIN_BENCH_HAVE_KDL

/// The same robot and states as KDL sees them. The chain is built from our bodies, as kdl_parser builds
/// it from a URDF: segment i = Joint(origin p, axis R a, RotAxis | TransAxis), f_tip = the tree placement
/// X = (R, p) of body i, inertia = our body inertia (mass, centre of mass, inertia about it) in the
/// body frame, which is the segment's tip frame; rotor inertia as the KDL joint inertia. So the tip frame
/// of segment i is our body frame i, and KDL's tip constraint (root axes, reference point at the last
/// tip) is our ReferenceFrame::BaseAligned on the last body's link.
struct KdlRobot {
  KDL::Chain chain;
  std::vector<KDL::JntArray> q, qd, tau, qdd;
  KDL::Wrenches no_wrenches;
  bool valid = false;   ///< set by checkKdl(): the KDL rows run only when KDL and we agree
  std::string report;   ///< what checkKdl() measured
};

inline KDL::Vector kdlVector(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

inline KDL::Frame kdlFrame(const Transform<double>& x) {
  const Eigen::Matrix3d& r = x.rotation();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    kdlVector(x.translation()));
}

inline KDL::JntArray kdlArray(const Eigen::VectorXd& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

/// Throws ModelError for a model KDL's chain solvers cannot represent (a tree).
inline std::unique_ptr<KdlRobot> makeKdlRobot(const Robot& robot) {
  const Model<double>& model = robot.model;
  auto kdl = std::make_unique<KdlRobot>();
  for (BodyIndex i(0); i < model.dof(); ++i) {
    if (model.parent(i) != BodyIndex(i - 1)) throw ModelError("KDL benchmark rows need a chain");
    const Transform<double>& x = model.treePlacement(i);
    const Eigen::Vector3d axis = x.rotation() * model.bodyJointAxis(i);
    const bool prismatic = model.bodyJointType(i) == JointType::Prismatic;
    const KDL::Joint joint(kdlVector(x.translation()), kdlVector(axis),
                           prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis, 1.0, 0.0,
                           model.rotorInertia(i));
    const RigidBodyInertia<double>& b = model.bodyInertia(i);
    const Eigen::Matrix3d& ic = b.inertiaAboutCom();
    const KDL::RigidBodyInertia inertia(b.mass(), kdlVector(b.com()),
                                        KDL::RotationalInertia(ic(0, 0), ic(1, 1), ic(2, 2), ic(0, 1), ic(0, 2), ic(1, 2)));
    kdl->chain.addSegment(KDL::Segment(joint, kdlFrame(x), inertia));
  }
  for (const State& s : robot.states) {
    kdl->q.push_back(kdlArray(s.q));
    kdl->qd.push_back(kdlArray(s.qd));
    kdl->tau.push_back(kdlArray(s.tau));
    kdl->qdd.push_back(kdlArray(s.qdd));
  }
  kdl->no_wrenches.assign(kdl->chain.getNrOfSegments(), KDL::Wrench::Zero());
  return kdl;
}

/// KDL's tip task for our tip task: alfa = our directions (root axes, reference point at the tip), and
/// β = b + alfaᵀ [−g; 0], since KDL's β constrains the acceleration including the fictitious −g.
inline void kdlTipTask(const AccelerationConstraints<double>& sets, int m, KDL::Jacobian& alfa, KDL::JntArray& beta) {
  alfa.resize(static_cast<unsigned>(m));
  beta.resize(static_cast<unsigned>(m));
  if (m == 0) return;
  const auto& set = sets.front();
  const Vector6<double> minus_g = (Vector6<double>() << -gravity(), Eigen::Vector3d::Zero()).finished();
  for (int c = 0; c < m; ++c) {
    alfa.setColumn(static_cast<unsigned>(c),
                   KDL::Twist(KDL::Vector(set.directions(0, c), set.directions(1, c), set.directions(2, c)),
                              KDL::Vector(set.directions(3, c), set.directions(4, c), set.directions(5, c))));
    beta(static_cast<unsigned>(c)) = set.acceleration_energy[c] + set.directions.col(c).dot(minus_g);
  }
}

inline double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

/// The set-up check: over the whole state pool, KDL's ChainFdSolver_RNE q̈ against our aba (must agree
/// to 1e-9 relative to max(1, |q̈|∞), else every KDL row of this robot is dropped), and, for the record,
/// ChainIdSolver_RNE against our rnea and ChainHdSolver_Vereshchagin (m = 6 at the tip) against our
/// HybridDynamics<Svd> where the task has full rank. A call of ours that does not return ok (it would
/// compute nothing) also drops the KDL rows, and the report says so.
inline void checkKdl(const Robot& robot, KdlRobot& kdl) {
  const Model<double>& model = robot.model;
  const int n = model.dof();
  const KDL::Vector g = kdlVector(gravity());
  KDL::ChainFdSolver_RNE fd(kdl.chain, g);
  KDL::ChainIdSolver_RNE id(kdl.chain, g);
  const AccelerationConstraints<double> tip6 = n >= 6 ? tipConstraints(model, 6) : AccelerationConstraints<double>();
  const int m = rowCount(tip6);
  KDL::ChainHdSolver_Vereshchagin hd(kdl.chain, KDL::Twist(-g, KDL::Vector::Zero()), static_cast<unsigned>(m));
  KDL::Jacobian alfa;
  KDL::JntArray beta;
  kdlTipTask(tip6, m, alfa, beta);
  HybridDynamics<double, Svd<double>> ours(model, m);
  Workspace<double> ws(model);
  Eigen::VectorXd qdd(n), tau(n);
  KDL::JntArray kdl_qdd(static_cast<unsigned>(n)), kdl_tau(static_cast<unsigned>(n)), kdl_tc(static_cast<unsigned>(n));
  double e_fd = 0, e_id = 0, e_hd = 0;
  int hd_compared = 0;
  Status failed;  // the first call of ours that did not return ok
  const auto record = [&failed](const Status& status) {
    if (failed.ok() && !status.ok()) failed = status;
    return status.ok();
  };
  for (std::size_t k = 0; k < robot.states.size(); ++k) {
    const State& s = robot.states[k];
    record(aba(model, ws, s.q, s.qd, s.tau, gravity(), qdd));
    fd.CartToJnt(kdl.q[k], kdl.qd[k], kdl.tau[k], kdl.no_wrenches, kdl_qdd);
    e_fd = std::max(e_fd, relativeError(kdl_qdd.data, qdd));
    record(rnea(model, ws, s.q, s.qd, qdd, gravity(), tau));
    id.CartToJnt(kdl.q[k], kdl.qd[k], kdlArray(qdd), kdl.no_wrenches, kdl_tau);
    e_id = std::max(e_id, relativeError(kdl_tau.data, tau));
    if (m > 0) {
      if (record(ours.compute(s.q, s.qd, s.tau, gravity(), robot.no_wrenches, tip6)) && ours.policy().rank() == m) {
        hd.CartToJnt(kdl.q[k], kdl.qd[k], kdl_qdd, alfa, beta, kdl.no_wrenches, kdl.tau[k], kdl_tc);
        e_hd = std::max(e_hd, relativeError(kdl_qdd.data, ours.jointAccelerations()));
        ++hd_compared;
      }
    }
  }
  kdl.valid = failed.ok() && e_fd <= 1e-9;
  std::ostringstream out;
  out << "FdSolver_RNE vs aba " << e_fd << ", IdSolver_RNE vs rnea " << e_id;
  if (m > 0) out << ", Vereshchagin m=6 vs Svd " << e_hd << " (" << hd_compared << " full-rank states)";
  if (!failed.ok()) out << ", our call failed: " << describe(failed);
  out << (kdl.valid ? " -> KDL rows on" : failed.ok() ? " -> KDL rows DROPPED (> 1e-9)" : " -> KDL rows DROPPED");
  kdl.report = out.str();
}

#endif  // VERESHCHAGIN_BENCH_HAVE_KDL

}  // namespace vbench
