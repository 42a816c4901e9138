// AnySolver's implementation for the three policies (see solver_test_support.hpp). The solvers are the
// precompiled ones (vereshchagin/precompiled.hpp).

#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace test {
namespace {

double estimate(const Svd<double>& p) { return p.scaledEigenvalues().minCoeff() / p.scaledEigenvalues().maxCoeff(); }
double estimate(const LdltRankOne<double>& p) { return p.scaledPivots().minCoeff() / p.scaledPivots().maxCoeff(); }
double estimate(const Rrqr<double>& p) { return p.pivotMagnitudes().minCoeff() / p.pivotMagnitudes().maxCoeff(); }

template <typename Policy>
class SolverImpl final : public AnySolver {
 public:
  SolverImpl(PolicyKind kind, const Model<double>& model, int rows) : kind_(kind), solver_(model, rows) {}

  Status compute(const ConstVectorRef<double>& q, const ConstVectorRef<double>& qd,
                      const ConstVectorRef<double>& tau, const Eigen::Vector3d& gravity,
                      const LinkWrenches<double>& wrenches,
                      const AccelerationConstraints<double>& constraints) noexcept override {
    static_assert(noexcept(solver_.compute(q, qd, tau, gravity, wrenches, constraints)),
                  "HybridDynamics::compute must be noexcept");
    return solver_.compute(q, qd, tau, gravity, wrenches, constraints);
  }
  PolicyKind kind() const override { return kind_; }
  Status info() const override { return solver_.info(); }
  int constraintRows() const override { return solver_.constraintRows(); }
  const Model<double>& model() const override { return solver_.model(); }
  const Eigen::VectorXd& jointAccelerations() const override { return solver_.jointAccelerations(); }
  const Eigen::VectorXd& constraintForces() const override { return solver_.constraintForces(); }
  const Eigen::VectorXd& tauConstraint() const override { return solver_.tauConstraint(); }
  const Eigen::VectorXd& unmet() const override { return solver_.unmet(); }
  const Eigen::VectorXd& jointArticulatedInertias() const override { return solver_.jointArticulatedInertias(); }
  Force<double> constraintWrench(int set) const override { return solver_.constraintWrench(set); }
  Motion<double> linkAcceleration(LinkIndex link, ReferenceFrame frame, AccelerationKind kind) const override {
    return solver_.linkAcceleration(link, frame, kind);
  }
  Eigen::MatrixXd couplingMatrix() const override { return solver_.couplingMatrix(); }
  const Workspace<double>& workspace() const override { return solver_.workspace(); }
  SingularityReport<double> report(const AccelerationConstraints<double>& constraints) const override {
    return singularityReport(solver_, constraints);
  }
  const Eigen::MatrixXd& couplingTerms() const override { return solver_.couplingTerms(); }
  int internalToUserColumn(int c) const override { return solver_.internalToUserColumn(c); }
  int rank() const override { return solver_.constraintRows() > 0 ? solver_.policy().rank() : 0; }
  CouplingStatus status() const override {
    return solver_.constraintRows() > 0 ? solver_.policy().info() : CouplingStatus::FullRank;
  }
  Eigen::MatrixXd lostCombinations() const override {
    return solver_.constraintRows() > 0 ? Eigen::MatrixXd(solver_.policy().lostCombinations()) : Eigen::MatrixXd(0, 0);
  }
  void setThresholds(const CouplingThresholds<double>& t) override { solver_.policy().setThresholds(t); }
  CouplingThresholds<double> thresholds() const override { return solver_.policy().thresholds(); }
  double smallestOverLargestEstimate() const override { return estimate(solver_.policy()); }

 private:
  PolicyKind kind_;
  HybridDynamics<double, Policy> solver_;
};

}  // namespace

std::string policyName(PolicyKind kind) {
  switch (kind) {
    case PolicyKind::Svd: return "Svd";
    case PolicyKind::LdltRankOne: return "LdltRankOne";
    case PolicyKind::Rrqr: return "Rrqr";
  }
  return "?";
}

void PrintTo(PolicyKind kind, std::ostream* os) { *os << policyName(kind); }

const std::vector<PolicyKind>& allPolicies() {
  static const std::vector<PolicyKind> all = {PolicyKind::Svd, PolicyKind::LdltRankOne, PolicyKind::Rrqr};
  return all;
}

std::unique_ptr<AnySolver> makeSolver(PolicyKind kind, const Model<double>& model, int rows) {
  switch (kind) {
    case PolicyKind::Svd: return std::make_unique<SolverImpl<Svd<double>>>(kind, model, rows);
    case PolicyKind::LdltRankOne: return std::make_unique<SolverImpl<LdltRankOne<double>>>(kind, model, rows);
    case PolicyKind::Rrqr: return std::make_unique<SolverImpl<Rrqr<double>>>(kind, model, rows);
  }
  return nullptr;
}

SolverOutput outputOf(const AnySolver& solver, int sets) {
  SolverOutput out;
  out.qdd = solver.jointAccelerations();
  out.nu = solver.constraintForces();
  out.tau_constraint = solver.tauConstraint();
  out.unmet = solver.unmet();
  out.articulated_inertias = solver.jointArticulatedInertias();
  out.coupling = solver.constraintRows() > 0 ? solver.couplingMatrix() : Eigen::MatrixXd(0, 0);
  for (int k = 0; k < sets; ++k) out.wrenches.push_back(solver.constraintWrench(k));
  const Model<double>& model = solver.model();
  const ReferenceFrame frames[] = {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned};
  const AccelerationKind kinds[] = {AccelerationKind::Spatial, AccelerationKind::Classical};
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    for (ReferenceFrame f : frames)
      for (AccelerationKind k : kinds) out.accelerations.push_back(solver.linkAcceleration(l, f, k));
  out.rank = solver.rank();
  out.status = solver.status();
  return out;
}

SolverOutput solveWith(PolicyKind kind, const Model<double>& model, const Problem& problem) {
  const auto solver = makeSolver(kind, model, constraintRowCount(problem.constraints));
  EXPECT_TRUE(isOk(solver->compute(problem))) << policyName(kind);
  return outputOf(*solver, static_cast<int>(problem.constraints.size()));
}

}  // namespace test
}  // namespace vereshchagin
