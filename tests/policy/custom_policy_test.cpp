// The policy contract is enough to write a policy of one's own: DenseLdlt below is a fourth policy,
// written only from docs/solver.md ("Writing a policy") — L accumulated densely, unit-scaled and
// factored by Eigen's pivoted LDLT at the base. It runs in HybridDynamics and in the singularity
// report unchanged, agrees with the dense KKT oracle and with Svd on feasible tasks, finds the KUKA
// LWR's three lost directions at q = 0, and allocates nothing in compute(). The member traits of
// policy_contract.hpp reject a policy that lacks a member, one member at a time.

#include <gtest/gtest.h>

#include "support/matrix_compare.hpp"
#include "support/no_allocation.hpp"
#include "support/solver_test_support.hpp"

namespace vereshchagin {
namespace {

/// L = Σ σ w wᵀ accumulated densely; at the base L̃ = S⁻¹ L S⁻¹ = Pᵀ F D Fᵀ P by Eigen's LDLT. The
/// pivots |D| decide the rank (like Rrqr's |r_kk|, estimates of the eigenvalues); a lost pivot j gives
/// the lost combination S⁻¹ Pᵀ F⁻ᵀ e_j.
template <typename ScalarT>
class DenseLdlt : public CouplingPolicyBase<DenseLdlt<ScalarT>, ScalarT, Eigen::Dynamic> {
  using Base = CouplingPolicyBase<DenseLdlt<ScalarT>, ScalarT, Eigen::Dynamic>;
  friend Base;

 public:
  using typename Base::Matrix;
  using typename Base::Scalar;
  using typename Base::TermVector;
  using typename Base::Vector;
  static constexpr bool kKeepsDenseL = true;  // dense_ is L: the projected solve needs no reconstruction

  void resize(int m) {
    this->resizeBase(m);
    scaled_.setZero(m, m);
    ldlt_.compute(Matrix::Identity(m, m));
    pivots_.setZero(m);
    tmp_.setZero(m);
  }
  void setZero() {
    this->setZeroBase();
    this->dense_.setZero();
  }
  void rankUpdate(const TermVector& w, const Scalar& sigma, int begin) {
    this->addToDiagonal(w, sigma, begin);
    this->dense_.block(begin, begin, w.size(), w.size()).noalias() += (sigma * w) * w.transpose();
  }
  void compute() {
    this->computeScaling();
    scaled_ = this->scale_.cwiseInverse().asDiagonal() * this->dense_ * this->scale_.cwiseInverse().asDiagonal();
    ldlt_.compute(scaled_);
    pivots_ = ldlt_.vectorD().cwiseAbs();
    this->classify(pivots_);
    const Scalar largest = this->m_ > 0 ? pivots_.maxCoeff() : Scalar(0);
    int k = 0;
    for (int j = 0; j < this->m_; ++j) {
      if (largest > Scalar(0) && pivots_[j] > this->thresholds_.lost * largest) continue;
      auto x = this->null_.col(k++);
      x.setZero();
      x[j] = Scalar(1);
      ldlt_.matrixU().solveInPlace(x);  // Fᵀ x = e_j
      x = ldlt_.transpositionsP().transpose() * x;
      x = x.cwiseQuotient(this->scale_);
    }
    this->finishLost(k);
  }

 private:
  void solveFullRank(const Vector& r, Vector& nu) {
    tmp_ = r.cwiseQuotient(this->scale_);
    nu = ldlt_.solve(tmp_);
    nu.array() /= this->scale_.array();
  }
  void reconstruct(Matrix& l) const { l = this->dense_; }

  Matrix scaled_;
  Eigen::LDLT<Matrix> ldlt_;
  Vector pivots_, tmp_;
};

static_assert(detail::IsCouplingPolicy<DenseLdlt<double>>::value, "DenseLdlt meets the contract");
static_assert(detail::IsCouplingPolicy<Svd<double>>::value && detail::IsCouplingPolicy<LdltRankOne<double>>::value &&
                  detail::IsCouplingPolicy<Rrqr<double, 6>>::value,
              "the library's policies meet the contract");

// A policy that lacks one member of the contract is told which.
struct MissingRankUpdate {
  using Scalar = double;
  static constexpr int MaxRows = Eigen::Dynamic;
  using Vector = Eigen::VectorXd;
  using Matrix = Eigen::MatrixXd;
  void resize(int);
  void setZero();
  void compute();
  void solve(const Vector&, Vector&);
  int rank() const;
  CouplingStatus info() const;
  Eigen::MatrixXd lostCombinations() const;
  const Vector& scaling() const;
  const CouplingThresholds<double>& thresholds() const;
  void setThresholds(const CouplingThresholds<double>&);
  void reconstructedMatrix(Matrix&) const;
};
struct MissingScaling : MissingRankUpdate {
  void rankUpdate(const Eigen::Ref<const Eigen::VectorXd>&, double, int);
  void scaling() const = delete;
};
struct NoTypes {};
static_assert(!detail::PolicyHasRankUpdate<MissingRankUpdate>::value && detail::PolicyHasCompute<MissingRankUpdate>::value,
              "the trait names the missing member");
static_assert(!detail::IsCouplingPolicy<MissingRankUpdate>::value, "an incomplete policy is rejected");
static_assert(detail::PolicyHasRankUpdate<MissingScaling>::value && !detail::PolicyHasScaling<MissingScaling>::value,
              "the report's members are part of the contract");
static_assert(!detail::PolicyHasTypes<NoTypes>::value && !detail::IsCouplingPolicy<NoTypes>::value, "types are required");

using test::Oracle;
using test::Problem;

TEST(CustomPolicy, MeetsTheOracleAndAgreesWithSvdOnFeasibleTasks) {
  double worst = 0.0;
  int solved = 0;
  for (const auto& robot : {test::randomChains()[1], test::randomTrees()[1]}) {
    SCOPED_TRACE(robot.name);
    const Model<double> model = randomModel<double>(robot.options, robot.seed);
    test::Random rng(robot.seed + 7000);
    for (const auto& scenario : test::constraintScenarios(model, robot.options.tree)) {
      SCOPED_TRACE(scenario.name);
      Problem p;
      Oracle o;
      ASSERT_TRUE(test::randomFeasibleTask(model, rng, scenario, solved, p, o, 1e6));
      const int m = constraintRowCount(p.constraints);
      HybridDynamics<double, DenseLdlt<double>> solver(model, m);
      ASSERT_TRUE(test::isOk(solver.compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints)));
      EXPECT_EQ(solver.policy().rank(), m);
      const double tol = test::conditionedTolerance(o.condition);
      EXPECT_MATRIX_NEAR(solver.jointAccelerations(), o.qdd, tol);
      EXPECT_MATRIX_NEAR(solver.constraintForces(), o.nu, tol);
      EXPECT_MATRIX_NEAR(solver.tauConstraint(), o.tau_constraint, tol);
      const test::SolverOutput svd = test::solveWith(test::PolicyKind::Svd, model, p);
      EXPECT_MATRIX_NEAR(solver.jointAccelerations(), svd.qdd, tol);
      worst = std::max(worst, test::relativeError(solver.jointAccelerations(), o.qdd));
      ++solved;
    }
  }
  EXPECT_GE(solved, 6);
  test::recordError("DenseLdlt (custom policy): qdd against the oracle", worst);
}

TEST(CustomPolicy, FindsTheStretchedLwrsLostDirectionsAndReportsThem) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  AccelerationConstraint<double> set;
  set.link = model.linkIndex("link_7");
  set.frame = ReferenceFrame::BaseAligned;
  set.directions = Matrix6X<double>::Identity(6, 6);
  set.acceleration_energy = VectorX<double>::Zero(6);
  const AccelerationConstraints<double> task{set};
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7), qd = Eigen::VectorXd::Zero(7), tau = Eigen::VectorXd::Zero(7);
  HybridDynamics<double, DenseLdlt<double>> solver(model, 6);
  ASSERT_TRUE(test::isOk(solver.compute(q, qd, tau, test::standardGravity(), {}, task)));
  EXPECT_EQ(solver.policy().rank(), 3);
  EXPECT_EQ(solver.policy().info(), CouplingStatus::Singular);
  const SingularityReport<double> report = singularityReport(solver, task);
  EXPECT_EQ(report.rank, 3);
  ASSERT_EQ(report.lost_by_set.size(), 1u);
  EXPECT_EQ(report.lost_by_set[0].words, "linear y, linear z, angular x");
  EXPECT_FALSE(report.singular_values_from_policy);  // recomputed: DenseLdlt has no scaledEigenvalues()
  // The lost combinations are null vectors of L, and q̈ equals Svd's (the minimum-norm answer).
  const Eigen::MatrixXd l = solver.couplingMatrix();
  EXPECT_MATRIX_NEAR(Eigen::MatrixXd(l * report.lost_combinations), Eigen::MatrixXd::Zero(6, 3), 1e-12);
  Problem p;
  p.q = q;
  p.qd = qd;
  p.tau = tau;
  p.constraints = task;
  const test::SolverOutput svd = test::solveWith(test::PolicyKind::Svd, model, p);
  EXPECT_MATRIX_NEAR(solver.jointAccelerations(), svd.qdd, 1e-10);
  EXPECT_MATRIX_NEAR(solver.constraintForces(), svd.nu, 1e-10);
}

TEST(CustomPolicy, ComputeAllocatesNothing) {
  const Model<double> model = test::kukaLwrFromUrdfOrBuilt();
  AccelerationConstraint<double> set;
  set.link = model.linkIndex("link_7");
  set.frame = ReferenceFrame::Link;
  set.directions = Matrix6X<double>::Identity(6, 6);
  set.acceleration_energy = VectorX<double>::Ones(6);
  const AccelerationConstraints<double> task{set};
  HybridDynamics<double, DenseLdlt<double>> solver(model, 6);
  for (double s : {1.0, 0.0}) {  // regular, then stretched (the projected solve)
    const Eigen::VectorXd q = s * Eigen::VectorXd::LinSpaced(7, 0.3, 1.1), qd = Eigen::VectorXd::Constant(7, 0.2);
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
    ASSERT_TRUE(test::isOk(solver.compute(q, qd, tau, test::standardGravity(), {}, task)));
    test::NoAllocationGuard guard;
    const Status status = solver.compute(q, qd, tau, test::standardGravity(), {}, task);
    EXPECT_EQ(guard.stop(), 0u);
    EXPECT_TRUE(test::isOk(status));
    EXPECT_EQ(solver.policy().rank(), s > 0 ? 6 : 3);
  }
}

}  // namespace
}  // namespace vereshchagin
