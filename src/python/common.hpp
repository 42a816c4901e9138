#pragma once
// Shared by the translation units of the Python module `vereshchagin` (docs/python.md): the model as
// Python sees it, argument conversion with the command-line program's wording, and the solver
// behind a small virtual interface so that the policy can be chosen by a string at run time.
//
// Errors: ValueError for wrong shapes, non-finite numbers, bad frames, kinds and policies; KeyError
// for unknown links and joints. Messages are "<field>: <what is wrong>", the words of
// `vereshchagin solve` (docs/task-format.md), with the Python argument's name as the field.

#include <atomic>
#include <cstddef>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "vereshchagin/io/urdf.hpp"
#include "vereshchagin/precompiled.hpp"  // the solvers, algorithms and reports for double come precompiled

namespace vereshchagin::python {

namespace py = pybind11;

/// A C-contiguous float64 array (converted from lists and other dtypes when needed, else not copied).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// --- errors -------------------------------------------------------------------------------------

[[noreturn]] void throwValue(const std::string& message);
[[noreturn]] void throwKey(const std::string& message);
/// "nan", "inf" or "-inf" (what the message shows for a non-finite entry).
std::string numberText(double x);

// --- the model ------------------------------------------------------------------------------------

/// A Model<double> with what Python needs around it: where it came from (for messages) and, for
/// chains and subtrees, the links of the model it was cut from (to say "not part of" rather than
/// "unknown"). Immutable after construction except the scratch workspace, used under the GIL.
struct PyModel {
  PyModel(Model<double> m, std::string source_, bool physical_)
      : model(std::move(m)), ws(model), source(std::move(source_)), physical(physical_) {}

  Model<double> model;
  Workspace<double> ws;   ///< scratch of fk, jacobian, rnea, crba, aba (the GIL serialises them)
  std::string source;     ///< the URDF path, or "<string>"
  bool physical;          ///< built with require_physical_inertia
  std::string description;                       ///< "the chain 'a' -> 'b'", "the tree below 'a'", or empty
  std::shared_ptr<const std::set<std::string>> parent_links;  ///< links of the model this was cut from

  BuildOptions buildOptions() const {
    BuildOptions b;
    b.require_physical_inertia = physical;
    return b;
  }
};
using ModelPtr = std::shared_ptr<PyModel>;

/// obj as a Python int when it is an index: an int, or another integer with __index__ (numpy's int64),
/// but not True/False or numpy's bool. A null object otherwise.
py::object asIndex(py::handle obj);
/// A link given as a name or an index; KeyError "<field>: unknown link 'x' (not in <source>)".
LinkIndex resolveLink(const PyModel& m, py::handle link, const std::string& field);
ReferenceFrame frameFromName(const std::string& name, const std::string& field);
AccelerationKind kindFromName(const std::string& name, const std::string& field);

/// obj as a C-contiguous float64 array, or a null handle when numpy cannot convert it; TypeError
/// "<field>: expected real numbers, ..." for complex, boolean and string arrays.
DoubleArray realArray(py::handle obj, const std::string& field);
/// A Python number (int or float, not bool, complex or str) as a double: TypeError naming `field`
/// for anything else, ValueError for an int too large for a double.
double numberArg(py::handle obj, const std::string& field);

/// A 1-D array of exactly n numbers ("<field>: expected 7 numbers, got 5 (...)"); finiteness is left
/// to the algorithms, whose Status names the entry. `what` is the parenthesis after the count.
DoubleArray vectorArg(py::handle obj, const char* field, Eigen::Index n, const char* what);

/// What q's and qd's lengths are, for vectorArg's messages (the words depend on whether nq = nv).
inline const char* configurationWhat(const Model<double>& m) {
  return m.hasMultiDofJoints() ? "one per configuration coordinate of the model: Model.configuration_names"
                               : "one per movable joint of the model";
}
inline const char* velocityWhat(const Model<double>& m) {
  return m.hasMultiDofJoints() ? "one per velocity coordinate of the model: Model.joint_names"
                               : "one per movable joint of the model";
}
inline Eigen::Map<const VectorX<double>> mapVector(const DoubleArray& a) {
  return Eigen::Map<const VectorX<double>>(a.data(), a.size());
}
/// Gravity as 3 finite numbers.
Vector3<double> gravityArg(py::handle obj);

/// A Status of an algorithm as the exception the command-line program's wording gives it. `prefix`
/// names the state of a batch ("state 17: "), `arrays` the names of q, qd, qdd/tau in this call.
struct ArgNames {
  const char* q = "q";
  const char* qd = "qd";
  const char* qdd = "qdd";
  const char* tau = "tau";
  int state = -1;  ///< a batch's row: non-finite entries are then "Q[17, 3]"
};
struct StatusContext {
  const PyModel* model = nullptr;
  ArgNames names;
  const double* q = nullptr;  ///< the inputs, to show a non-finite value
  const double* qd = nullptr;
  const double* qdd = nullptr;
  const double* tau = nullptr;
  Vector3<double> gravity = Vector3<double>::Zero();
};
[[noreturn]] void throwStatus(const Status& s, const StatusContext& c);

// --- constraints and wrenches -----------------------------------------------------------------------

/// Constraint(link, frame, kind, directions, acceleration_energy): checked when made, immutable.
struct PyConstraint {
  py::object link;  ///< str or int, as given
  ReferenceFrame frame = ReferenceFrame::Base;
  AccelerationKind kind = AccelerationKind::Spatial;
  Matrix6X<double> directions;
  VectorX<double> acceleration_energy;
};

/// Wrench(link, frame, wrench): a wrench the environment applies on a link.
struct PyWrench {
  py::object link;
  ReferenceFrame frame = ReferenceFrame::Link;
  Vector6<double> wrench = Vector6<double>::Zero();
};

/// The constraints and wrenches of the last call, resolved against the model. A call with the same
/// Python objects (they are immutable) reuses them: nothing is converted or allocated again.
class ResolvedInputs {
 public:
  /// `constraints`: a Constraint or a sequence of them; `wrenches`: None, a Wrench or a sequence.
  void update(const PyModel& model, py::handle constraints, py::handle wrenches);
  const AccelerationConstraints<double>& constraints() const { return constraints_; }
  const LinkWrenches<double>& wrenches() const { return wrenches_; }
  int rows() const { return rows_; }

 private:
  static bool same(const std::vector<py::object>& cached, py::handle given);
  std::vector<py::object> constraint_objects_, wrench_objects_;
  AccelerationConstraints<double> constraints_;
  LinkWrenches<double> wrenches_;
  int rows_ = 0;
  bool valid_ = false;
};

// --- the solver behind a virtual interface -----------------------------------------------------------

enum class PolicyKind { Svd, Ldlt, Rrqr };
const char* policyName(PolicyKind p);

class SolverBase {
 public:
  virtual ~SolverBase() = default;
  /// A fresh solver for the same model, rows and thresholds (no state of this one carried over).
  virtual std::unique_ptr<SolverBase> clone() const = 0;
  virtual Status compute(const ConstVectorRef<double>& q, const ConstVectorRef<double>& qd,
                         const ConstVectorRef<double>& tau, const Vector3<double>& gravity,
                         const LinkWrenches<double>& wrenches, const AccelerationConstraints<double>& constraints) noexcept = 0;
  virtual const VectorX<double>& qdd() const = 0;
  virtual const VectorX<double>& nu() const = 0;
  virtual const VectorX<double>& tauConstraint() const = 0;
  virtual const VectorX<double>& unmet() const = 0;
  virtual Force<double> constraintWrench(int set) const = 0;
  virtual Motion<double> linkAcceleration(LinkIndex link, ReferenceFrame frame, AccelerationKind kind) const = 0;
  virtual const Workspace<double>& workspace() const = 0;
  /// After a successful compute (0 and FullRank without constraints).
  virtual int rank() const = 0;
  virtual CouplingStatus couplingStatus() const = 0;
  virtual SingularityReport<double> report(const AccelerationConstraints<double>& constraints) const = 0;
  virtual CouplingThresholds<double> thresholds() const = 0;
  virtual int rows() const = 0;
  /// Svd's warm start (policy/svd.hpp); a policy without one has it off.
  virtual bool hasWarmStart() const = 0;
  virtual void setWarmStart(bool on) = 0;  ///< only where hasWarmStart()
  virtual bool warmStart() const = 0;
};

/// One of the precompiled HybridDynamics<double, Policy> (solver_policies.cpp).
std::unique_ptr<SolverBase> makeSolver(PolicyKind policy, const Model<double>& model, int rows,
                                       const CouplingThresholds<double>& thresholds);

// --- the allocation probe (tests/python: the allocation counter preloaded into the interpreter) ------

/// The counter of tests/support/no_allocation.cpp when the test preloads it, else null.
using AllocationCounter = std::size_t (*)() noexcept;
extern AllocationCounter g_allocation_counter;
extern std::atomic<std::size_t> g_compute_allocations, g_compute_calls;

/// solver.compute(...), with the heap allocations made inside it counted when the probe is loaded.
inline Status countedCompute(SolverBase& solver, const ConstVectorRef<double>& q, const ConstVectorRef<double>& qd,
                             const ConstVectorRef<double>& tau, const Vector3<double>& gravity,
                             const LinkWrenches<double>& wrenches, const AccelerationConstraints<double>& constraints) {
  if (g_allocation_counter == nullptr) return solver.compute(q, qd, tau, gravity, wrenches, constraints);
  const std::size_t before = g_allocation_counter();
  const Status s = solver.compute(q, qd, tau, gravity, wrenches, constraints);
  g_compute_allocations.fetch_add(g_allocation_counter() - before, std::memory_order_relaxed);
  g_compute_calls.fetch_add(1, std::memory_order_relaxed);
  return s;
}

// --- the parts of the module (one translation unit each, so that they compile in parallel) -----------

void bindModel(py::module_& m);
void bindConstraints(py::module_& m);
void bindSolver(py::module_& m);
void bindDebug(py::module_& m);

}  // namespace vereshchagin::python
