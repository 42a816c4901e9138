#pragma once
// Shared helpers of the solver, policy and diagnostics tests: the dense KKT oracle, random tasks, the
// KUKA LWR models, and a type-erased solver (AnySolver) through which every test runs the three
// policies. The oracle and the generators are compiled once (solver_test_support.cpp); the solver
// itself comes from the precompiled instantiations (vereshchagin/precompiled.hpp), and AnySolver's
// implementation is in solver_instantiations.cpp.

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "support/random.hpp"
#include "support/robot_cases.hpp"
#include "support/status_assertions.hpp"
#include "vereshchagin/precompiled.hpp"

namespace vereshchagin::test {

enum class PolicyKind { Svd, LdltRankOne, Rrqr };
std::string policyName(PolicyKind kind);
/// How GoogleTest prints a parameter (test names in ctest read "GetParam() = Svd").
void PrintTo(PolicyKind kind, std::ostream* os);
/// The three policies, for INSTANTIATE_TEST_SUITE_P(…, ::testing::ValuesIn(allPolicies()), PolicyParamName()).
const std::vector<PolicyKind>& allPolicies();
struct PolicyParamName {
  std::string operator()(const ::testing::TestParamInfo<PolicyKind>& info) const { return policyName(info.param); }
};

inline Eigen::Vector3d standardGravity() { return Eigen::Vector3d(0.0, 0.0, -9.81); }

/// One instant of a hybrid-dynamics problem.
struct Problem {
  Eigen::VectorXd q, qd, tau;
  Eigen::Vector3d gravity = standardGravity();
  LinkWrenches<double> wrenches;
  AccelerationConstraints<double> constraints;
};

/// The dense ground truth of Gauss's principle (docs/solver.md): [M, Jcᵀ; Jc, 0] [q̈; ν] = [τ − C; b − Aᵀ(J̇q̇ of each row's kind
/// and frame)], solved by CompleteOrthogonalDecomposition (minimum-norm least squares).
struct Oracle {
  Eigen::VectorXd qdd, nu, tau_constraint;
  Eigen::MatrixXd mass;      ///< M (CRBA)
  Eigen::MatrixXd jc;        ///< Jc = Aᵀ J, rows in the user's order
  Eigen::MatrixXd coupling;  ///< L = Jc M⁻¹ Jcᵀ
  Eigen::VectorXd residual;  ///< Jc q̈ + Aᵀ J̇q̇ − b: the unmet part of each row
  int rank = 0;              ///< numerical rank of the unit-scaled L (relative 1e-11)
  double condition = 1.0;    ///< largest / smallest kept eigenvalue of the unit-scaled L
};

Oracle kktOracle(const Model<double>& model, const Problem& problem);

/// Jc = AᵀJ at q (6 × nv Jacobians), every set's rows in order.
Eigen::MatrixXd constraintJacobian(const Model<double>& model, const Eigen::VectorXd& q,
                                   const AccelerationConstraints<double>& sets);
/// Ground-truth rank of Jc with its rows normalised (so that a row's units do not matter): −1 when a
/// singular-value ratio lies in the grey zone (1e-10, 1e-4) where no threshold can be called right.
int referenceRank(const Eigen::MatrixXd& jc);

/// max |a − e| / max(1, max |e|, max |a|): the rule of support/matrix_compare.hpp.
double relativeError(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected);

/// The tolerance for results of a task whose unit-scaled L has this condition number.
inline double conditionedTolerance(double condition, double base = 1e-10) {
  return base * (condition > 1.0 ? condition : 1.0);
}

/// Worst errors by category, printed when the program ends (a global gtest environment).
void recordError(const std::string& category, double error, double condition = 1.0);

// --- random data -------------------------------------------------------------------------------------

/// Random q, q̇, τ (prismatic coordinates kept small) and `wrench_count` wrenches on random links,
/// cycling through the three frames.
Problem randomState(const Model<double>& model, Random& rng, int wrench_count);

/// One constraint set on `link` with `rows` directions: orthonormal columns of a random 6×6
/// orthogonal matrix, or random unit columns; b uniform in [−b_scale, b_scale].
AccelerationConstraint<double> randomConstraintSet(Random& rng, LinkIndex link, int rows, ReferenceFrame frame,
                                                   AccelerationKind kind, bool orthonormal, double b_scale = 3.0);

/// Number of movable joints between the root and the link.
int linkDepth(const Model<double>& model, LinkIndex link);

/// The frame/kind combinations, cycled by index (all six are used by every scenario).
ReferenceFrame frameOf(int index);
AccelerationKind kindOf(int index);

/// Links whose constraints a scenario uses.
struct Scenario {
  std::string name;
  std::vector<LinkIndex> links;
};

/// For a random chain: the tip, a tool rigidly attached to it (if any), an intermediate link, and
/// several of them together. For a tree: sets on different branches, with and without an intermediate link.
std::vector<Scenario> constraintScenarios(const Model<double>& model, bool tree);

/// A random feasible task on the scenario's links: rows per set drawn from [1, min(6, depth)] and
/// redrawn until L is full rank with scaled condition ≤ max_condition. Returns false if no draw
/// within `attempts` qualified.
bool randomFeasibleTask(const Model<double>& model, Random& rng, const Scenario& scenario, int first_frame,
                        Problem& problem, Oracle& oracle, double max_condition = 1e8, int attempts = 40);

/// The robots of the random tests (support/robot_cases.hpp).
std::vector<RobotCase> randomChains();
std::vector<RobotCase> randomTrees();

// --- the KUKA LWR --------------------------------------------------------------------------------------

/// KDL's kukaLWR kinematics (orocos_kdl models/kukaLWR_DHnew.cpp) without the 0.31 m base segment: root "base",
/// links link_1 … link_7 (link frame = KDL's joint frame), joints joint_1 … joint_7 about z.
/// kdl_inertias: KDL's exact (non-physical) inertia table, built with require_physical_inertia =
/// false; otherwise solid cylinders of 2 kg at KDL's centres of mass (the values of
/// robots/kuka_lwr.urdf). rotor: KDL solvertest's rotor inertias d.
Model<double> kukaLwr(bool kdl_inertias, bool rotor);

/// robots/kuka_lwr.urdf through the URDF loader when it is built, else kukaLwr(false, false) with a
/// fixed massless tool0 at link_7 (the same kinematics and inertias).
Model<double> kukaLwrFromUrdfOrBuilt();

/// robots/torso_two_arms.urdf when the loader is built, else a random tree with tools; and the links a
/// test on it constrains (the two tools and the chest, or three links of the random tree).
Model<double> torsoFromUrdfOrRandomTree();
std::vector<std::string> torsoConstraintLinks(const Model<double>& model);

/// Every link's accelerations in the three frames, both kinds, from q̈ by forward kinematics.
std::vector<Motion<double>> allLinkAccelerations(const Model<double>& model, const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

/// RNEA(q, q̇, q̈, wrenches).
Eigen::VectorXd inverseDynamics(const Model<double>& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity,
                                const LinkWrenches<double>& wrenches);

/// directions · a − b per row, recomputed from q̈ by forward kinematics (independent of the solver).
Eigen::VectorXd rowResiduals(const Model<double>& model, const Problem& problem, const Eigen::VectorXd& qdd);

// --- comparing a solver with the oracle ---------------------------------------------------------------

/// Worst relative errors of one solve against the oracle.
struct Errors {
  double qdd = 0, nu = 0, tau_constraint = 0, accelerations = 0, coupling = 0, unmet = 0, rnea = 0, wrenches = 0;
  double worst() const;
};

/// recordError for one solve's errors under "<key>: qdd", "<key>: nu", ...: q̈, ν, τ_c and unmet, and
/// with `all` also the link accelerations, L and the identities (RNEA, wrenches).
void recordErrors(const std::string& key, const Errors& e, double condition, bool all);


/// HybridDynamics<double, Policy> behind virtual functions (see the file comment). Every member
/// forwards to the solver or its policy; compute() allocates nothing and never throws.
class AnySolver {
 public:
  virtual ~AnySolver() = default;
  virtual Status compute(const ConstVectorRef<double>& q, const ConstVectorRef<double>& qd,
                              const ConstVectorRef<double>& tau, const Eigen::Vector3d& gravity,
                              const LinkWrenches<double>& wrenches,
                              const AccelerationConstraints<double>& constraints) noexcept = 0;
  Status compute(const Problem& p) noexcept {
    return compute(p.q, p.qd, p.tau, p.gravity, p.wrenches, p.constraints);
  }
  virtual PolicyKind kind() const = 0;
  virtual Status info() const = 0;
  virtual int constraintRows() const = 0;
  virtual const Model<double>& model() const = 0;
  virtual const Eigen::VectorXd& jointAccelerations() const = 0;
  virtual const Eigen::VectorXd& constraintForces() const = 0;
  virtual const Eigen::VectorXd& tauConstraint() const = 0;
  virtual const Eigen::VectorXd& unmet() const = 0;
  virtual const Eigen::VectorXd& jointArticulatedInertias() const = 0;
  virtual Force<double> constraintWrench(int set) const = 0;
  virtual Motion<double> linkAcceleration(LinkIndex link, ReferenceFrame frame, AccelerationKind kind) const = 0;
  virtual Eigen::MatrixXd couplingMatrix() const = 0;
  virtual const Workspace<double>& workspace() const = 0;
  /// singularityReport(solver, constraints) (allocates).
  virtual SingularityReport<double> report(const AccelerationConstraints<double>& constraints) const = 0;
  virtual const Eigen::MatrixXd& couplingTerms() const = 0;
  virtual int internalToUserColumn(int c) const = 0;
  // The policy:
  virtual int rank() const = 0;
  virtual CouplingStatus status() const = 0;  ///< the policy's info()
  virtual Eigen::MatrixXd lostCombinations() const = 0;  ///< internal column order
  virtual void setThresholds(const CouplingThresholds<double>& t) = 0;
  virtual CouplingThresholds<double> thresholds() const = 0;
  /// The policy's own estimate of λ̃_min/λ̃_max: Svd its eigenvalues, LdltRankOne its scaled pivots,
  /// Rrqr its |r_kk|.
  virtual double smallestOverLargestEstimate() const = 0;
};

std::unique_ptr<AnySolver> makeSolver(PolicyKind kind, const Model<double>& model, int constraint_rows);

/// Everything a solver returns, in plain matrices.
struct SolverOutput {
  Eigen::VectorXd qdd, nu, tau_constraint, unmet, articulated_inertias;
  Eigen::MatrixXd coupling;
  std::vector<Force<double>> wrenches;        ///< constraintWrench(k) per set
  std::vector<Motion<double>> accelerations;  ///< as allLinkAccelerations
  int rank = 0;
  CouplingStatus status = CouplingStatus::FullRank;
};
SolverOutput outputOf(const AnySolver& solver, int sets);

/// Solves `problem` with a fresh solver of this policy; fails the test if compute() does not succeed.
SolverOutput solveWith(PolicyKind kind, const Model<double>& model, const Problem& problem);

/// Compares a solve with the oracle (q̈, ν, tauConstraint, every link acceleration, L, unmet) with
/// relative tolerance `tol`, and checks the identities that need no oracle at `identity_tol`:
/// RNEA(q̈) − τ = tauConstraint, constraintWrench(k) = −A_k ν_k, RNEA with the constraint wrenches
/// added reproduces τ, and unmet equals the residuals recomputed by forward kinematics.
Errors checkAgainstOracle(const Model<double>& model, const Problem& problem, const Oracle& oracle,
                          const SolverOutput& out, double tol, double identity_tol = 1e-10);

}  // namespace vereshchagin::test
