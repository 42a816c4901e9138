// The three precompiled solvers behind SolverBase: HybridDynamics(model, rows, policy="svd" | "ldlt" |
// "rrqr") picks one of these compile-time instantiations by its string. The virtual call costs a few
// nanoseconds against a solve of microseconds.

#include <type_traits>

#include "common.hpp"

namespace vereshchagin::python {

namespace {

template <typename Policy>
class SolverImpl final : public SolverBase {
 public:
  SolverImpl(const Model<double>& model, int rows, const CouplingThresholds<double>& thresholds) : solver_(model, rows) {
    solver_.policy().setThresholds(thresholds);
  }
  // A new solver, not a copy: a copied HybridDynamics loses the capacity its constructor reserved for the
  // constraint-set bookkeeping (std::vector copies keep sizes, not capacities), so its first compute
  // would allocate.
  std::unique_ptr<SolverBase> clone() const override {
    return std::make_unique<SolverImpl>(solver_.model(), solver_.constraintRows(), solver_.policy().thresholds());
  }

  Status compute(const ConstVectorRef<double>& q, const ConstVectorRef<double>& qd, const ConstVectorRef<double>& tau,
                 const Vector3<double>& gravity, const LinkWrenches<double>& wrenches,
                 const AccelerationConstraints<double>& constraints) noexcept override {
    return solver_.compute(q, qd, tau, gravity, wrenches, constraints);
  }
  const VectorX<double>& qdd() const override { return solver_.jointAccelerations(); }
  const VectorX<double>& nu() const override { return solver_.constraintForces(); }
  const VectorX<double>& tauConstraint() const override { return solver_.tauConstraint(); }
  const VectorX<double>& unmet() const override { return solver_.unmet(); }
  Force<double> constraintWrench(int set) const override { return solver_.constraintWrench(set); }
  Motion<double> linkAcceleration(LinkIndex link, ReferenceFrame frame, AccelerationKind kind) const override {
    return solver_.linkAcceleration(link, frame, kind);
  }
  const Workspace<double>& workspace() const override { return solver_.workspace(); }
  int rank() const override { return solver_.constraintRows() == 0 ? 0 : solver_.policy().rank(); }
  CouplingStatus couplingStatus() const override {
    return solver_.constraintRows() == 0 ? CouplingStatus::FullRank : solver_.policy().info();
  }
  SingularityReport<double> report(const AccelerationConstraints<double>& constraints) const override {
    return singularityReport(solver_, constraints);
  }
  CouplingThresholds<double> thresholds() const override { return solver_.policy().thresholds(); }
  int rows() const override { return solver_.constraintRows(); }
  bool hasWarmStart() const override { return kHasWarmStart; }
  void setWarmStart(bool on) override {
    if constexpr (kHasWarmStart) solver_.policy().setWarmStart(on);
  }
  bool warmStart() const override {
    if constexpr (kHasWarmStart) return solver_.policy().warmStart();
    return false;
  }

 private:
  static constexpr bool kHasWarmStart = std::is_same_v<Policy, Svd<double>>;
  HybridDynamics<double, Policy> solver_;
};

}  // namespace

std::unique_ptr<SolverBase> makeSolver(PolicyKind policy, const Model<double>& model, int rows,
                                       const CouplingThresholds<double>& thresholds) {
  switch (policy) {
    case PolicyKind::Svd: return std::make_unique<SolverImpl<Svd<double>>>(model, rows, thresholds);
    case PolicyKind::Ldlt: return std::make_unique<SolverImpl<LdltRankOne<double>>>(model, rows, thresholds);
    case PolicyKind::Rrqr: return std::make_unique<SolverImpl<Rrqr<double>>>(model, rows, thresholds);
  }
  return nullptr;
}

}  // namespace vereshchagin::python
