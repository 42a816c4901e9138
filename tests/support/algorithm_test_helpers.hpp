#pragma once
// Shared helpers of the algorithms tests: value-returning wrappers around the workspace API, random
// states and wrenches, finite-difference utilities, and the set of random robots most tests run on.

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "support/random.hpp"
#include "support/robot_cases.hpp"
#include "support/status_assertions.hpp"
#include "vereshchagin/precompiled.hpp"

namespace vereshchagin::test {

using Model3 = Model<double>;
using Jacobian = Eigen::MatrixXd;

inline Eigen::Vector3d standardGravity() { return Eigen::Vector3d(0.0, 0.0, -9.81); }

// --- value-returning wrappers (each makes its own workspace) ---------------------------------------

inline Eigen::VectorXd inverseDynamics(const Model3& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity,
                                       const LinkWrenches<double>& wrenches = LinkWrenches<double>()) {
  Workspace<double> ws(model);
  Eigen::VectorXd tau(model.dof());
  EXPECT_TRUE(isOk(rnea(model, ws, q, qd, qdd, gravity, wrenches, tau)));
  return tau;
}

inline Eigen::MatrixXd massMatrix(const Model3& model, const Eigen::VectorXd& q) {
  Workspace<double> ws(model);
  Eigen::MatrixXd m(model.dof(), model.dof());
  EXPECT_TRUE(isOk(crba(model, ws, q, m)));
  return m;
}

inline Eigen::VectorXd forwardDynamics(const Model3& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& tau, const Eigen::Vector3d& gravity,
                                       const LinkWrenches<double>& wrenches = LinkWrenches<double>()) {
  Workspace<double> ws(model);
  Eigen::VectorXd qdd(model.dof());
  EXPECT_TRUE(isOk(aba(model, ws, q, qd, tau, gravity, wrenches, qdd)));
  return qdd;
}

inline Eigen::MatrixXd jacobianAt(const Model3& model, const Eigen::VectorXd& q, LinkIndex link, ReferenceFrame frame) {
  Workspace<double> ws(model);
  EXPECT_TRUE(isOk(forwardKinematics(model, ws, q)));
  Eigen::MatrixXd j(6, model.dof());
  EXPECT_TRUE(isOk(linkJacobian(model, ws, link, frame, j)));
  return j;
}

inline Transform<double> poseAt(const Model3& model, const Eigen::VectorXd& q, LinkIndex link) {
  Workspace<double> ws(model);
  EXPECT_TRUE(isOk(forwardKinematics(model, ws, q)));
  return linkPose(model, ws, link);
}

// --- small math ------------------------------------------------------------------------------------

/// The vector of the skew-symmetric part of m: vee((m − mᵀ)/2).
inline Eigen::Vector3d veeOfSkewPart(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

/// Smallest eigenvalue of a symmetric matrix.
inline double smallestEigenvalue(const Eigen::MatrixXd& m);

// --- random data -----------------------------------------------------------------------------------

struct State {
  Eigen::VectorXd q, qd, qdd, tau;
};

inline State randomState(const Model3& model, Random& rng) {
  State s;
  s.q = rng.matrix(model.dof(), 1, -3.0, 3.0);
  s.qd = rng.matrix(model.dof(), 1, -2.0, 2.0);
  s.qdd = rng.matrix(model.dof(), 1, -5.0, 5.0);
  s.tau = rng.matrix(model.dof(), 1, -20.0, 20.0);
  return s;
}

/// `count` wrenches on links drawn from all links (root, bodies, fixed links, tools), cycling through
/// the three frames so that each frame is used.
inline LinkWrenches<double> randomWrenches(const Model3& model, Random& rng, int count, double scale = 10.0) {
  const ReferenceFrame frames[] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};
  LinkWrenches<double> w;
  for (int k = 0; k < count; ++k) {
    const LinkIndex link(static_cast<int>(rng.uniform(0.0, 1.0) * model.linkCount()) % model.linkCount());
    const Eigen::Vector3d f = rng.vector3(-scale, scale), n = rng.vector3(-scale, scale);
    w.push_back(LinkWrench<double>{link, frames[k % 3], Force<double>(f, n)});
  }
  return w;
}

/// The robots most tests run on: chains and trees of 5–30 links with prismatic and fixed joints,
/// rotor inertias on some joints and massless tool frames at some tips.
inline std::vector<RobotCase> robotCases() {
  return {robotCase("chain5", 5, false, 11, 0.25, 0.0, 1),        robotCase("chain12_rotors", 12, false, 12, 0.25, 0.5, 1),
          robotCase("chain30", 30, false, 13, 0.25, 0.3, 1),      robotCase("tree8", 8, true, 21, 0.25, 0.0, 2),
          robotCase("tree15_rotors", 15, true, 22, 0.25, 0.5, 3), robotCase("tree30", 30, true, 23, 0.25, 0.3, 4)};
}

inline double smallestEigenvalue(const Eigen::MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0);
}

}  // namespace vereshchagin::test
