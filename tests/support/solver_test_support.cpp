// The dense KKT oracle, random tasks and models, and the comparisons of solver_test_support.hpp.

#include "support/solver_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "support/matrix_compare.hpp"

#ifdef VERESHCHAGIN_HAVE_URDF
#include "vereshchagin/io/urdf.hpp"
#endif

namespace vereshchagin::test {

namespace {

const ReferenceFrame kFrames[] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};
const AccelerationKind kKinds[] = {AccelerationKind::Spatial, AccelerationKind::Classical};

// --- the worst-error summary -------------------------------------------------------------------------

struct Worst {
  double error = 0.0;
  double condition = 1.0;
  int count = 0;
};

std::map<std::string, Worst>& errorLog() {
  static std::map<std::string, Worst> log;
  return log;
}

class ErrorSummary : public ::testing::Environment {
 public:
  void TearDown() override {
    if (errorLog().empty()) return;
    std::printf("\nworst relative errors (max |a - e| / max(1, |e|)) by category:\n");
    for (const auto& [category, w] : errorLog())
      std::printf("  %-46s %9.2e  (%d records, largest scaled cond(L) %.1e)\n", category.c_str(), w.error, w.count,
                  w.condition);
  }
};

[[maybe_unused]] const ::testing::Environment* const kSummary = ::testing::AddGlobalTestEnvironment(new ErrorSummary);

}  // namespace

void recordError(const std::string& category, double error, double condition) {
  Worst& w = errorLog()[category];
  w.error = std::max(w.error, error);
  w.condition = std::max(w.condition, condition);
  ++w.count;
}

double relativeError(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  if (actual.size() == 0 && expected.size() == 0) return 0.0;
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) return INFINITY;
  const double scale = std::max({1.0, actual.cwiseAbs().maxCoeff(), expected.cwiseAbs().maxCoeff()});
  const double e = (actual - expected).cwiseAbs().maxCoeff() / scale;
  return std::isfinite(e) ? e : INFINITY;
}

double Errors::worst() const {
  return std::max({qdd, nu, tau_constraint, accelerations, coupling, unmet, rnea, wrenches});
}

ReferenceFrame frameOf(int index) { return kFrames[index % 3]; }
AccelerationKind kindOf(int index) { return kKinds[(index / 3) % 2]; }

// --- the oracle ----------------------------------------------------------------------------------------

Oracle kktOracle(const Model<double>& model, const Problem& p) {
  const int n = model.dof();
  const int m = constraintRowCount(p.constraints);
  Workspace<double> ws(model);
  Oracle o;
  o.mass.resize(n, n);
  EXPECT_TRUE(isOk(crba(model, ws, p.q, o.mass)));
  Eigen::VectorXd bias_forces(n);
  EXPECT_TRUE(isOk(rnea(model, ws, p.q, p.qd, Eigen::VectorXd::Zero(n), p.gravity, p.wrenches, bias_forces)));

  EXPECT_TRUE(isOk(forwardKinematics(model, ws, p.q, p.qd)));
  o.jc.setZero(m, n);
  Eigen::VectorXd rhs_rows(m);
  Eigen::MatrixXd jacobian(6, n);
  int row = 0;
  for (const auto& set : p.constraints) {
    EXPECT_TRUE(isOk(linkJacobian(model, ws, set.link, set.frame, jacobian)));
    // linkJacobianDotTimesQd is the spatial bias for Base and Link, the classical one for LinkBaseAligned.
    Motion<double> jdot_qd_motion;
    EXPECT_TRUE(isOk(linkJacobianDotTimesQd(model, ws, set.link, set.frame, jdot_qd_motion)));
    const Vector6<double> jdot_qd = jdot_qd_motion.toVector();
    const Motion<double> v = linkVelocity(model, ws, set.link, set.frame);
    const Eigen::Vector3d w_cross_v = v.angular().cross(v.linear());
    Vector6<double> spatial = jdot_qd;
    if (set.frame == ReferenceFrame::BaseAligned) spatial.head<3>() -= w_cross_v;
    Vector6<double> bias = spatial;
    if (set.kind == AccelerationKind::Classical) bias.head<3>() += w_cross_v;
    for (int j = 0; j < set.directions.cols(); ++j, ++row) {
      o.jc.row(row) = set.directions.col(j).transpose() * jacobian;
      rhs_rows[row] = set.acceleration_energy[j] - set.directions.col(j).dot(bias);
    }
  }
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = o.mass;
  kkt.topRightCorner(n, m) = o.jc.transpose();
  kkt.bottomLeftCorner(m, n) = o.jc;
  Eigen::VectorXd rhs(n + m);
  rhs << p.tau - bias_forces, rhs_rows;
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(kkt);
  const Eigen::VectorXd x = cod.solve(rhs);
  o.qdd = x.head(n);
  o.nu = x.tail(m);
  o.tau_constraint = -(o.jc.transpose() * o.nu);
  o.residual = o.jc * o.qdd - rhs_rows;

  o.coupling = Eigen::MatrixXd::Zero(m, m);
  o.rank = 0;
  o.condition = 1.0;
  if (m > 0) {  // (with no rows, Eigen's triangular solve would read a coefficient of the empty Jcᵀ: UBSan)
    o.coupling = o.jc * o.mass.llt().solve(o.jc.transpose());
    Eigen::VectorXd s = o.coupling.diagonal().cwiseMax(0.0).cwiseSqrt();
    const double floor_scale = s.maxCoeff() > 0 ? s.maxCoeff() : 1.0;
    for (int k = 0; k < m; ++k)
      if (!(s[k] > 1e-12 * floor_scale)) s[k] = floor_scale;
    const Eigen::MatrixXd scaled = s.cwiseInverse().asDiagonal() * o.coupling * s.cwiseInverse().asDiagonal();
    const Eigen::VectorXd lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (scaled + scaled.transpose()), Eigen::EigenvaluesOnly)
            .eigenvalues();
    const double largest = lambda.maxCoeff();
    double smallest_kept = largest;
    for (int k = 0; k < m; ++k)
      if (largest > 0 && lambda[k] > 1e-11 * largest) {
        ++o.rank;
        smallest_kept = std::min(smallest_kept, lambda[k]);
      }
    o.condition = largest > 0 ? largest / smallest_kept : 1.0;
  }
  return o;
}

// --- random data ----------------------------------------------------------------------------------------

Problem randomState(const Model<double>& model, Random& rng, int wrench_count) {
  const int n = model.dof();
  Problem p;
  p.q.resize(n);
  p.qd.resize(n);
  p.tau.resize(n);
  for (BodyIndex i(0); i < n; ++i) {
    const bool prismatic = model.bodyJointType(i) == JointType::Prismatic;
    p.q[i] = prismatic ? rng.uniform(-0.4, 0.4) : rng.uniform(-3.0, 3.0);
    p.qd[i] = rng.uniform(-1.5, 1.5);
    p.tau[i] = rng.uniform(-10.0, 10.0);
  }
  for (int k = 0; k < wrench_count; ++k) {
    const LinkIndex link(std::min(model.linkCount() - 1, static_cast<int>(rng.uniform(0.0, 1.0) * model.linkCount())));
    const Eigen::Vector3d f = rng.vector3(-10.0, 10.0), t = rng.vector3(-3.0, 3.0);
    p.wrenches.push_back(LinkWrench<double>{link, kFrames[k % 3], Force<double>(f, t)});
  }
  return p;
}

AccelerationConstraint<double> randomConstraintSet(Random& rng, LinkIndex link, int rows, ReferenceFrame frame,
                                                   AccelerationKind kind, bool orthonormal, double b_scale) {
  AccelerationConstraint<double> set;
  set.link = link;
  set.frame = frame;
  set.kind = kind;
  set.directions.resize(6, rows);
  if (orthonormal) {
    const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(rng.matrix(6, 6)).householderQ();
    set.directions = q.leftCols(rows);
  } else {
    for (int j = 0; j < rows; ++j) {
      Vector6<double> d;
      do {
        for (int i = 0; i < 6; ++i) d[i] = rng.uniform(-1.0, 1.0);
      } while (d.norm() < 0.2);
      set.directions.col(j) = d.normalized();
    }
  }
  set.acceleration_energy.resize(rows);
  for (int j = 0; j < rows; ++j) set.acceleration_energy[j] = rng.uniform(-b_scale, b_scale);
  return set;
}

int linkDepth(const Model<double>& model, LinkIndex link) {
  int depth = 0;
  for (BodyIndex b = model.bodyOfLink(link); b != kRootBody; b = model.parent(b)) ++depth;
  return depth;
}

std::vector<Scenario> constraintScenarios(const Model<double>& model, bool tree) {
  std::vector<Scenario> out;
  // Links that are bodies' own frames, and the deepest of them.
  LinkIndex deepest;
  for (LinkIndex l(1); l < model.linkCount(); ++l)
    if (model.bodyOfLink(l) != kRootBody && (!deepest.isValid() || linkDepth(model, l) > linkDepth(model, deepest)))
      deepest = l;
  LinkIndex tool;
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    if (model.linkName(l).rfind("tool_", 0) == 0 && model.bodyOfLink(l) != kRootBody) {
      tool = l;
      break;
    }
  // An intermediate link: about half way up from the deepest link.
  LinkIndex middle = deepest;
  for (int steps = linkDepth(model, deepest) / 2; steps > 0 && middle > 0; --steps) {
    const BodyIndex body = model.parent(model.bodyOfLink(middle));
    if (body == kRootBody) break;
    middle = model.linkOfBody(body);
  }
  if (!tree) {
    out.push_back({"tip", {deepest}});
    if (tool.isValid()) out.push_back({"tool", {tool}});
    out.push_back({"intermediate", {middle}});
    std::vector<LinkIndex> several = {deepest, middle};
    if (tool.isValid()) several.push_back(tool);
    out.push_back({"several", several});
    return out;
  }
  // Trees: tips on different branches (different children of their common ancestors).
  std::vector<LinkIndex> tips;
  for (LinkIndex t : model.tipLinks())
    if (model.bodyOfLink(t) != kRootBody && linkDepth(model, t) >= 2) tips.push_back(t);
  std::sort(tips.begin(), tips.end(), [&](LinkIndex a, LinkIndex b) { return linkDepth(model, a) > linkDepth(model, b); });
  std::vector<LinkIndex> branches;
  for (LinkIndex t : tips) {
    bool distinct = true;
    for (LinkIndex o : branches)
      if (model.isAncestorBody(model.bodyOfLink(t), model.bodyOfLink(o)) ||
          model.isAncestorBody(model.bodyOfLink(o), model.bodyOfLink(t)))
        distinct = false;
    if (distinct) branches.push_back(t);
    if (branches.size() == 3) break;
  }
  out.push_back({"branches", branches});
  std::vector<LinkIndex> with_middle = branches;
  with_middle.push_back(middle);
  out.push_back({"branches+intermediate", with_middle});
  if (tool.isValid()) out.push_back({"branches+tool", {branches.front(), tool}});
  return out;
}

bool randomFeasibleTask(const Model<double>& model, Random& rng, const Scenario& scenario, int first_frame,
                        Problem& problem, Oracle& oracle, double max_condition, int attempts) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    problem = randomState(model, rng, 4);
    int combination = first_frame + attempt;
    for (std::size_t k = 0; k < scenario.links.size(); ++k, ++combination) {
      const LinkIndex link = scenario.links[k];
      const int depth = linkDepth(model, link);
      if (depth == 0) continue;
      // Several sets share the joints above them: give each a share of the rows.
      const int sets = static_cast<int>(scenario.links.size());
      const int most = std::max(1, std::min(6, depth) / (sets > 1 ? sets - 1 : 1));
      const int rows = 1 + static_cast<int>(rng.uniform(0.0, 1.0) * most) % most;
      const bool orthonormal = rng.uniform(0.0, 1.0) < 0.5;
      problem.constraints.push_back(
          randomConstraintSet(rng, link, rows, frameOf(combination), kindOf(combination), orthonormal));
    }
    oracle = kktOracle(model, problem);
    const int m = constraintRowCount(problem.constraints);
    if (m > 0 && oracle.rank == m && oracle.condition <= max_condition) return true;
  }
  return false;
}

std::vector<RobotCase> randomChains() {
  return {robotCase("chain5", 5, false, 101, 0.25, 0.5, 1), robotCase("chain8", 8, false, 102, 0.25, 0.0, 1),
          robotCase("chain12_rotors", 12, false, 103, 0.25, 0.6, 1), robotCase("chain20", 20, false, 104, 0.25, 0.3, 1),
          robotCase("chain30", 30, false, 105, 0.25, 0.3, 1)};
}

std::vector<RobotCase> randomTrees() {
  return {robotCase("tree10", 10, true, 201, 0.2, 0.3, 2), robotCase("tree16_rotors", 16, true, 202, 0.2, 0.6, 3),
          robotCase("tree30", 30, true, 203, 0.2, 0.3, 3)};
}

// --- the KUKA LWR ---------------------------------------------------------------------------------------

Model<double> kukaLwr(bool kdl_inertias, bool rotor) {
  // KDL: f_tip_i = DH_Craig1989(0, α_i, d_i, 0) = RotX(α_i)·TransZ(d_i), f_tip_7 = identity. Our joint
  // i + 1 sits at f_tip_i of link i; KDL writes the literal 1.5707963, not π/2.
  const double h = 1.5707963;
  const double alpha[6] = {h, -h, -h, h, h, -h};
  const double d[6] = {0.0, 0.4, 0.0, 0.39, 0.0, 0.0};
  const double rotor_inertia[7] = {3.19, 3.05, 1.98, 2.05, 0.787, 0.391, 0.394};
  const Eigen::Vector3d com[7] = {{0, 0, 0},         {0, -0.3120511, -0.0038871}, {0, -0.0015515, 0},
                                  {0, 0.5216809, 0}, {0, 0.0119891, 0},          {0, 0.0080787, 0},
                                  {0, 0, 0}};
  // KDL's table (Ixx, Iyy, Izz, Ixy, Ixz, Iyz), non-physical; and valid cylinders (Ixx, Iyy, Izz).
  const double kdl[7][6] = {{0, 0, 0.0115343, 0, 0, 0},
                            {-0.5471572, -0.0000302, -0.5423253, 0, 0, 0.0018828},
                            {0.0063507, 0, 0.0107804, 0, 0, -0.0005147},
                            {-1.0436952, 0, -1.0392780, 0, 0, 0.0005324},
                            {0.0036654, 0, 0.0060429, 0, 0, 0.0004226},
                            {0.0010431, 0, 0.0036376, 0, 0, 0.0000101},
                            {0.000001, 0, 0.0001203, 0, 0, 0}};
  const double cylinder[7][3] = {{0.008466666666666667, 0.008466666666666667, 0.0036},
                                 {0.0168, 0.0036, 0.0168},
                                 {0.00555, 0.00555, 0.0036},
                                 {0.01625, 0.0025, 0.01625},
                                 {0.005, 0.005, 0.0025},
                                 {0.002916666666666667, 0.0025, 0.002916666666666667},
                                 {0.002916666666666667, 0.002916666666666667, 0.0025}};
  ModelBuilder<double> builder;
  builder.addLink("base");
  for (int i = 0; i < 7; ++i) {
    Eigen::Matrix3d ic;
    if (kdl_inertias) {
      const double* t = kdl[i];
      ic << t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2];
    } else {
      ic = Eigen::Vector3d(cylinder[i][0], cylinder[i][1], cylinder[i][2]).asDiagonal();
    }
    const std::string name = "link_" + std::to_string(i + 1);
    builder.addLink(name, RigidBodyInertia<double>(2.0, com[i], ic));
    Transform<double> origin;
    if (i > 0) {
      const double a = alpha[i - 1], di = d[i - 1];
      origin = Transform<double>(rotationX(a), Eigen::Vector3d(0.0, -std::sin(a) * di, std::cos(a) * di));
    }
    builder.addJoint("joint_" + std::to_string(i + 1), JointType::Continuous, i == 0 ? "base" : "link_" + std::to_string(i),
                     name, origin, Eigen::Vector3d::UnitZ(), rotor ? rotor_inertia[i] : 0.0);
  }
  BuildOptions options;
  options.require_physical_inertia = !kdl_inertias;
  return builder.build(options);
}

Model<double> kukaLwrFromUrdfOrBuilt() {
#ifdef VERESHCHAGIN_HAVE_URDF
  return loadUrdfFile(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/kuka_lwr.urdf");
#else
  const Model<double> arm = kukaLwr(false, false);
  ModelBuilder<double> builder;
  for (const auto& l : arm.linkDescriptions()) builder.addLink(l);
  for (const auto& j : arm.jointDescriptions()) builder.addJoint(j);
  builder.addLink("tool0");
  builder.addJoint("joint_tool0", JointType::Fixed, "link_7", "tool0", Transform<double>());
  return builder.build();
#endif
}

Model<double> torsoFromUrdfOrRandomTree() {
#ifdef VERESHCHAGIN_HAVE_URDF
  return loadUrdfFile(std::string(VERESHCHAGIN_SOURCE_DIR) + "/robots/torso_two_arms.urdf");
#else
  const RobotCase robot = randomTrees()[1];
  return randomModel<double>(robot.options, robot.seed);
#endif
}

std::vector<std::string> torsoConstraintLinks(const Model<double>& model) {
  if (model.hasLink("left_tool0")) return {"left_tool0", "right_tool0", "chest", "left_tool0"};
  const LinkIndex last(model.linkCount() - 1);
  return {model.linkName(last), model.linkName(LinkIndex(last / 2)), model.linkName(LinkIndex(1)), model.linkName(last)};
}

std::vector<Motion<double>> allLinkAccelerations(const Model<double>& model, const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  Workspace<double> ws(model);
  EXPECT_TRUE(isOk(forwardKinematics(model, ws, q, qd, qdd)));
  std::vector<Motion<double>> out;
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    for (ReferenceFrame f : kFrames)
      for (AccelerationKind k : kKinds) out.push_back(linkAcceleration(model, ws, l, f, k));
  return out;
}

Eigen::VectorXd inverseDynamics(const Model<double>& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity,
                                const LinkWrenches<double>& wrenches) {
  Workspace<double> ws(model);
  Eigen::VectorXd tau(model.dof());
  EXPECT_TRUE(isOk(rnea(model, ws, q, qd, qdd, gravity, wrenches, tau)));
  return tau;
}

Eigen::VectorXd rowResiduals(const Model<double>& model, const Problem& problem, const Eigen::VectorXd& qdd) {
  Workspace<double> ws(model);
  EXPECT_TRUE(isOk(forwardKinematics(model, ws, problem.q, problem.qd, qdd)));
  Eigen::VectorXd r(constraintRowCount(problem.constraints));
  int row = 0;
  for (const auto& set : problem.constraints) {
    const Motion<double> a = linkAcceleration(model, ws, set.link, set.frame, set.kind);
    for (int j = 0; j < set.directions.cols(); ++j, ++row)
      r[row] = set.directions.col(j).dot(a.toVector()) - set.acceleration_energy[j];
  }
  return r;
}

// --- the comparison ---------------------------------------------------------------------------------------

namespace {

Eigen::MatrixXd stack(const std::vector<Motion<double>>& motions) {
  Eigen::MatrixXd m(6, static_cast<Eigen::Index>(motions.size()));
  for (std::size_t k = 0; k < motions.size(); ++k) m.col(static_cast<Eigen::Index>(k)) = motions[k].toVector();
  return m;
}

}  // namespace

Errors checkAgainstOracle(const Model<double>& model, const Problem& p, const Oracle& o, const SolverOutput& out,
                          double tol, double identity_tol) {
  Errors e;
  e.qdd = relativeError(out.qdd, o.qdd);
  e.nu = relativeError(out.nu, o.nu);
  e.tau_constraint = relativeError(out.tau_constraint, o.tau_constraint);
  e.accelerations = relativeError(stack(out.accelerations), stack(allLinkAccelerations(model, p.q, p.qd, o.qdd)));
  e.coupling = relativeError(out.coupling, o.coupling);
  e.unmet = relativeError(out.unmet, o.residual);
  EXPECT_MATRIX_NEAR(out.qdd, o.qdd, tol);
  EXPECT_MATRIX_NEAR(out.nu, o.nu, tol);
  EXPECT_MATRIX_NEAR(out.tau_constraint, o.tau_constraint, tol);
  EXPECT_LE(e.accelerations, tol) << "link accelerations differ from forward kinematics of the oracle's q̈";
  // L depends only on q: it is as accurate as M⁻¹, whatever the conditioning of L.
  EXPECT_MATRIX_NEAR(out.coupling, o.coupling, 1e-9);
  EXPECT_MATRIX_NEAR(out.unmet, o.residual, tol);

  // Identities of the solver's own output (no oracle involved).
  const Eigen::VectorXd tau_realised = inverseDynamics(model, p.q, p.qd, out.qdd, p.gravity, p.wrenches);
  e.rnea = relativeError(tau_realised - p.tau, out.tau_constraint);
  EXPECT_MATRIX_NEAR(tau_realised - p.tau, out.tau_constraint, identity_tol) << "RNEA(q̈) − τ ≠ tauConstraint";
  LinkWrenches<double> with_constraints = p.wrenches;
  int offset = 0;
  double wrench_error = 0.0;
  for (std::size_t k = 0; k < p.constraints.size(); ++k) {
    const auto& set = p.constraints[k];
    const Eigen::Index rows = set.directions.cols();
    const Vector6<double> expected = -(set.directions * out.nu.segment(offset, rows));
    wrench_error = std::max(wrench_error, relativeError(out.wrenches[k].toVector(), expected));
    EXPECT_MATRIX_NEAR(out.wrenches[k].toVector(), expected, 1e-14) << "constraintWrench(" << k << ") ≠ −A ν";
    with_constraints.push_back(LinkWrench<double>{set.link, set.frame, out.wrenches[k]});
    offset += static_cast<int>(rows);
  }
  // RNEA with the constraint wrenches added: cancellation of terms of the size of the wrenches.
  const Eigen::VectorXd tau_with = inverseDynamics(model, p.q, p.qd, out.qdd, p.gravity, with_constraints);
  double wrench_scale = std::max(1.0, p.tau.cwiseAbs().maxCoeff());
  for (const auto& f : out.wrenches) wrench_scale = std::max(wrench_scale, f.toVector().cwiseAbs().maxCoeff());
  const double rnea_with_error = (tau_with - p.tau).cwiseAbs().maxCoeff() / wrench_scale;
  EXPECT_LE(rnea_with_error, identity_tol) << "RNEA with the constraint wrenches does not give τ:\n"
                                          << (tau_with - p.tau).transpose();
  wrench_error = std::max(wrench_error, rnea_with_error);
  e.wrenches = wrench_error;
  const Eigen::VectorXd residual = rowResiduals(model, p, out.qdd);
  e.unmet = std::max(e.unmet, relativeError(out.unmet, residual));
  EXPECT_MATRIX_NEAR(out.unmet, residual, identity_tol) << "unmet() ≠ Aᵀa − b recomputed by forward kinematics";
  return e;
}

Eigen::MatrixXd constraintJacobian(const Model<double>& model, const Eigen::VectorXd& q,
                                   const AccelerationConstraints<double>& sets) {
  Workspace<double> ws(model);
  EXPECT_TRUE(isOk(forwardKinematics(model, ws, q)));
  Eigen::MatrixXd jc(constraintRowCount(sets), model.nv());
  Eigen::MatrixXd j(6, model.nv());
  int row = 0;
  for (const auto& s : sets) {
    EXPECT_TRUE(isOk(linkJacobian(model, ws, s.link, s.frame, j)));
    jc.middleRows(row, s.directions.cols()) = s.directions.transpose() * j;
    row += static_cast<int>(s.directions.cols());
  }
  return jc;
}

int referenceRank(const Eigen::MatrixXd& jc) {
  Eigen::MatrixXd normalised = jc;
  for (int r = 0; r < jc.rows(); ++r) {
    const double n = jc.row(r).norm();
    normalised.row(r) = n > 1e-12 ? Eigen::MatrixXd(jc.row(r) / n) : Eigen::MatrixXd::Zero(1, jc.cols());
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(normalised);
  const Eigen::VectorXd s = svd.singularValues();
  if (s.size() == 0 || s[0] == 0.0) return 0;
  int rank = 0;
  for (int k = 0; k < s.size(); ++k) {
    const double ratio = s[k] / s[0];
    if (ratio > 1e-10 && ratio < 1e-4) return -1;
    rank += ratio >= 1e-4 ? 1 : 0;
  }
  return rank;
}

void recordErrors(const std::string& key, const Errors& e, double condition, bool all) {
  recordError(key + ": qdd", e.qdd, condition);
  recordError(key + ": nu", e.nu, condition);
  recordError(key + ": tau_constraint", e.tau_constraint, condition);
  if (all) recordError(key + ": link accelerations", e.accelerations, condition);
  recordError(key + ": unmet", e.unmet, condition);
  if (!all) return;
  recordError(key + ": L", e.coupling, condition);
  recordError(key + ": identities (RNEA, wrenches)", std::max(e.rnea, e.wrenches), condition);
}

}  // namespace vereshchagin::test
