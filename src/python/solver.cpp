// vereshchagin.HybridDynamics: solve (one state, the GIL held: a solve takes microseconds and
// releasing the GIL would cost a good part of one), singularity_report (the command-line program's
// JSON `singularity` block as plain Python objects), solve_batch (N states, the GIL released, split
// over threads with one solver each), and the C++ timing loops of benchmarks/python. warm_start is
// Svd's, for solve only: solve_batch's solvers stay cold, so that its result does not depend on how
// the states are split.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "common.hpp"

namespace vereshchagin::python {

namespace {

double clean(double x) { return x == 0.0 ? 0.0 : x; }  // -0 as 0, as the JSON result does

PolicyKind policyFromName(const std::string& name) {
  if (name == "svd") return PolicyKind::Svd;
  if (name == "ldlt") return PolicyKind::Ldlt;
  if (name == "rrqr") return PolicyKind::Rrqr;
  throwValue("policy: unknown policy '" + name + "' (expected svd, ldlt or rrqr)");
}

CouplingThresholds<double> thresholdsArg(double lost, double near_singular, bool damped) {
  if (!(lost >= 0.0 && lost < 1.0)) throwValue("lost: expected a relative threshold in [0, 1), got " + numberText(lost));
  if (!(near_singular >= lost && near_singular < 1.0))
    throwValue("near_singular: expected a relative threshold in [lost, 1) = [" + numberText(lost) + ", 1), got " +
               numberText(near_singular));
  CouplingThresholds<double> t;
  t.lost = lost;
  t.near_singular = near_singular;
  t.damped = damped;
  return t;
}

/// The outcome of one solve, copied out of the solver into one buffer; the arrays are views of it.
/// The link accelerations are made when first asked for, from the body poses and accelerations
/// copied out of the workspace (18 numbers a body), so that a solve whose caller does not read them
/// does not pay for them.
struct Result {
  std::vector<double> data;
  ModelPtr model;
  int n = 0, m = 0, sets = 0, links = 0;
  int rank = 0;
  CouplingStatus status = CouplingStatus::FullRank;
  bool accelerations_ready = false;
  // Offsets of the fields in `data`.
  int qdd() const { return 0; }
  int tauConstraint() const { return n; }
  int tauCommand() const { return 2 * n; }
  int nu() const { return 3 * n; }
  int unmet() const { return 3 * n + m; }
  int wrenches() const { return 3 * n + 2 * m; }
  int bodies() const { return wrenches() + 6 * sets; }          ///< per body: R (9, row-major), p (3), a (6)
  int accelerations() const { return bodies() + 18 * n; }
  int size() const { return accelerations() + 6 * links; }

  void storeBodies(const Workspace<double>& ws) {
    for (int b = 0; b < n; ++b) {
      double* out = data.data() + bodies() + 18 * b;
      using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
      Eigen::Map<RowMajor3> rotation(out);
      rotation = ws.x_base[b].rotation();
      Eigen::Map<Vector3<double>>(out + 9) = ws.x_base[b].translation();
      Eigen::Map<Vector6<double>>(out + 12) = ws.a[b].toVector();
    }
  }
  /// linkAcceleration(link, Base, Spatial) as the library computes it (frameInBody's Base case, the
  /// body pose inverted, then applyInverse), so that the numbers equal the command-line program's.
  void makeAccelerations() {
    if (accelerations_ready) return;
    for (LinkIndex l(0); l < links; ++l) {
      const BodyIndex b = model->model.bodyOfLink(l);
      Vector6<double> a = Vector6<double>::Zero();
      if (b != kRootBody) {
        const double* in = data.data() + bodies() + 18 * b;
        const Transform<double> x_base(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(in),
                                       Eigen::Map<const Vector3<double>>(in + 9));
        const Transform<double> x = x_base.inverse();
        a = x.applyInverse(Motion<double>::fromVector(Eigen::Map<const Vector6<double>>(in + 12))).toVector();
      }
      Eigen::Map<Vector6<double>>(data.data() + accelerations() + 6 * l) = a;
    }
    accelerations_ready = true;
  }
};

py::array view(py::handle self, const Result& r, int offset, py::ssize_t rows, py::ssize_t cols = -1) {
  double* p = const_cast<double*>(r.data.data()) + offset;
  if (cols < 0) return py::array_t<double>({rows}, {static_cast<py::ssize_t>(sizeof(double))}, p, self);
  return py::array_t<double>({rows, cols}, {static_cast<py::ssize_t>(cols * sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                             p, self);
}

struct PySolver {
  PySolver(ModelPtr m, int rows_, PolicyKind p, const CouplingThresholds<double>& t, bool warm_start = false)
      : model(std::move(m)), policy(p) {
    try {
      solver = makeSolver(p, model->model, rows_, t);
    } catch (const ModelError& e) {
      throwValue(std::string("rows: ") + e.what());
    }
    zeros = VectorX<double>::Zero(model->model.dof());
    setWarmStart(warm_start);
  }

  void setWarmStart(bool on) {
    if (on && !solver->hasWarmStart())
      throwValue(std::string("warm_start: only policy 'svd' starts warm (this solver's policy is '") + policyName(policy) + "')");
    if (solver->hasWarmStart()) solver->setWarmStart(on);
  }

  ModelPtr model;
  PolicyKind policy;
  std::unique_ptr<SolverBase> solver;
  ResolvedInputs inputs;  ///< of the last solve (the report needs its constraints)
  bool solved = false;    ///< the last solve succeeded
  VectorX<double> zeros;  ///< qd or tau given as None
  std::vector<std::unique_ptr<SolverBase>> workers;  ///< solve_batch's, one per thread, kept for the next call
  ResolvedInputs batch_inputs;
};

// --- solve ------------------------------------------------------------------------------------------------

Result solve(PySolver& s, py::handle q_obj, py::handle qd_obj, py::handle tau_obj, py::handle gravity,
             py::handle constraints, py::handle wrenches) {
  s.solved = false;
  const PyModel& pm = *s.model;
  const int n = pm.model.dof();
  const DoubleArray q = vectorArg(q_obj, "q", pm.model.nq(), configurationWhat(pm.model));
  // (A default DoubleArray is an empty array, not a null handle: None is remembered separately.)
  const bool has_qd = !qd_obj.is_none(), has_tau = !tau_obj.is_none();
  DoubleArray qd, tau;
  if (has_qd) qd = vectorArg(qd_obj, "qd", n, velocityWhat(pm.model));
  if (has_tau) tau = vectorArg(tau_obj, "tau", n, velocityWhat(pm.model));
  const Vector3<double> g = gravityArg(gravity);
  s.inputs.update(pm, constraints, wrenches);
  const Eigen::Map<const VectorX<double>> qd_map(has_qd ? qd.data() : s.zeros.data(), n);
  const Eigen::Map<const VectorX<double>> tau_map(has_tau ? tau.data() : s.zeros.data(), n);

  SolverBase& solver = *s.solver;
  const Status status = countedCompute(solver, mapVector(q), qd_map, tau_map, g, s.inputs.wrenches(), s.inputs.constraints());
  if (!status.ok()) {
    StatusContext c;
    c.model = &pm;
    c.q = q.data();
    c.qd = qd_map.data();
    c.tau = tau_map.data();
    c.gravity = g;
    throwStatus(status, c);
  }
  Result r;
  r.n = n;
  r.m = solver.rows();
  r.sets = static_cast<int>(s.inputs.constraints().size());
  r.links = pm.model.linkCount();
  r.data.resize(static_cast<std::size_t>(r.size()));
  double* d = r.data.data();
  Eigen::Map<VectorX<double>>(d + r.qdd(), n) = solver.qdd();
  Eigen::Map<VectorX<double>>(d + r.tauConstraint(), n) = solver.tauConstraint();
  Eigen::Map<VectorX<double>>(d + r.tauCommand(), n) = tau_map + solver.tauConstraint();
  Eigen::Map<VectorX<double>>(d + r.nu(), r.m) = solver.nu();
  Eigen::Map<VectorX<double>>(d + r.unmet(), r.m) = solver.unmet();
  for (int k = 0; k < r.sets; ++k) Eigen::Map<Vector6<double>>(d + r.wrenches() + 6 * k) = solver.constraintWrench(k).toVector();
  r.storeBodies(solver.workspace());
  r.model = s.model;
  r.rank = solver.rank();
  r.status = solver.couplingStatus();
  s.solved = true;
  return r;
}

// --- the singularity report -----------------------------------------------------------------------------------

py::list list(const VectorX<double>& v) {
  py::list out;
  for (Eigen::Index k = 0; k < v.size(); ++k) out.append(clean(v[k]));
  return out;
}

py::dict singularity(const PySolver& s) {
  if (!s.solved) throwValue("singularity_report: no solution to report on (call solve first; the last solve failed or none ran)");
  const Model<double>& model = s.model->model;
  const SingularityReport<double> r = s.solver->report(s.inputs.constraints());
  const CouplingThresholds<double> t = s.solver->thresholds();
  py::dict d;  // the keys and their order of the JSON result's "singularity"
  d["constraints"] = r.constraints;
  d["rank"] = r.rank;
  d["status"] = couplingStatusName(r.status);
  d["singular_values"] = list(r.singular_values);
  d["condition_number"] = r.condition_number;
  py::list combinations;
  for (Eigen::Index k = 0; k < r.lost_combinations.cols(); ++k) combinations.append(list(r.lost_combinations.col(k)));
  d["lost_combinations"] = combinations;
  py::list lost;
  for (const auto& w : r.lost_directions) {
    py::dict e;
    e["direction"] = w.direction;
    e["constraint"] = w.constraint;
    e["link"] = model.linkName(w.link);
    e["frame"] = referenceFrameName(w.frame);
    e["wrench"] = list(w.wrench.toVector());
    e["in_words"] = axisName(w.wrench.toVector());
    lost.append(e);
  }
  d["lost_directions"] = lost;
  d["unmet"] = list(r.unmet);
  d["rank_by_joint"] = r.rank_by_joint;
  d["singular_values_source"] = r.singular_values_from_policy ? "policy" : "recomputed";
  d["inverse_effective_masses"] = list(r.inverse_effective_masses);
  py::list words;
  for (const auto& w : r.lost_by_set) {
    py::dict e;
    e["constraint"] = w.constraint;
    e["link"] = model.linkName(w.link);
    e["frame"] = referenceFrameName(w.frame);
    e["lost"] = w.words;
    e["axis_aligned"] = w.axis_aligned;
    py::list basis;
    for (Eigen::Index k = 0; k < w.wrenches.cols(); ++k) basis.append(list(w.wrenches.col(k)));
    e["basis"] = basis;
    words.append(e);
  }
  d["lost_in_words"] = words;
  py::dict thresholds;
  thresholds["lost"] = t.lost;
  thresholds["near_singular"] = t.near_singular;
  d["thresholds"] = thresholds;
  return d;
}

// --- solve_batch ---------------------------------------------------------------------------------------------

/// Q, QD or TAU: (N, n) C-contiguous float64.
DoubleArray statesArg(py::handle obj, const char* field, py::ssize_t states, int n) {
  const std::string expected = states < 0 ? "(N, " + std::to_string(n) + ")"
                                          : "(" + std::to_string(states) + ", " + std::to_string(n) + ") like Q";
  if (obj.is_none()) throwValue(std::string(field) + ": expected an array of shape " + expected + ", got None");
  DoubleArray a = realArray(obj, field);
  if (!a) throwValue(std::string(field) + ": expected an array of shape " + expected + ", got " + Py_TYPE(obj.ptr())->tp_name);
  const bool ok = a.ndim() == 2 && a.shape(1) == n && (states < 0 || a.shape(0) == states);
  if (!ok) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
    shape += a.ndim() == 1 ? ",)" : ")";
    throwValue(std::string(field) + ": expected an array of shape " + expected + " (one row per state, one column per movable joint), got shape " + shape);
  }
  return a;
}

struct BatchResult {
  py::array qdd, tau_constraint, nu, unmet, rank, status;
};

/// What one thread reports: its first failing state (its states are in order, so the first is the least).
struct Failure {
  py::ssize_t state = -1;
  Status status;
};

struct BatchIo {
  const double *q, *qd, *tau;  ///< qd, tau: null means zeros
  const double* zeros;
  double *qdd, *tau_constraint, *nu, *unmet;
  std::int32_t* rank;
  std::int8_t* status;
  int nq, n, m;  ///< nq: the length of a row of Q; n (nv): of QD, TAU and the outputs
};

void runStates(SolverBase& solver, const ResolvedInputs& in, const Vector3<double>& g, const BatchIo& io,
               py::ssize_t begin, py::ssize_t end, Failure& failure) {
  const int nq = io.nq, n = io.n, m = io.m;
  for (py::ssize_t i = begin; i < end; ++i) {
    const Eigen::Map<const VectorX<double>> q(io.q + i * nq, nq);
    const Eigen::Map<const VectorX<double>> qd(io.qd != nullptr ? io.qd + i * n : io.zeros, n);
    const Eigen::Map<const VectorX<double>> tau(io.tau != nullptr ? io.tau + i * n : io.zeros, n);
    const Status s = countedCompute(solver, q, qd, tau, g, in.wrenches(), in.constraints());
    if (!s.ok()) {
      failure.state = i;
      failure.status = s;
      return;
    }
    std::copy_n(solver.qdd().data(), n, io.qdd + i * n);
    std::copy_n(solver.tauConstraint().data(), n, io.tau_constraint + i * n);
    if (m > 0) {
      std::copy_n(solver.nu().data(), m, io.nu + i * m);
      std::copy_n(solver.unmet().data(), m, io.unmet + i * m);
    }
    io.rank[i] = solver.rank();
    io.status[i] = static_cast<std::int8_t>(solver.couplingStatus());
  }
}

int threadCount(int threads, py::ssize_t states) {
  if (threads < 0) throwValue("threads: expected a number of threads >= 1 (0: one per core), got " + std::to_string(threads));
  int t = threads == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : threads;
  return static_cast<int>(std::max<py::ssize_t>(1, std::min<py::ssize_t>(t, states)));
}

BatchResult solveBatch(PySolver& s, py::handle q_obj, py::handle qd_obj, py::handle tau_obj, py::handle gravity,
                       py::handle constraints, py::handle wrenches, int threads) {
  const PyModel& pm = *s.model;
  const int n = pm.model.dof(), nq = pm.model.nq();
  const int m = s.solver->rows();
  const DoubleArray q = statesArg(q_obj, "Q", -1, nq);
  const py::ssize_t states = q.shape(0);
  const bool has_qd = !qd_obj.is_none(), has_tau = !tau_obj.is_none();
  DoubleArray qd, tau;
  if (has_qd) qd = statesArg(qd_obj, "QD", states, n);
  if (has_tau) tau = statesArg(tau_obj, "TAU", states, n);
  const Vector3<double> g = gravityArg(gravity);
  const int t = threadCount(threads, states);
  s.batch_inputs.update(pm, constraints, wrenches);
  if (s.batch_inputs.rows() != m) {
    Status rows = Status::failure(InputError::ConstraintRowCount, -1, -1, m, s.batch_inputs.rows());
    throwStatus(rows, StatusContext{});
  }
  while (static_cast<int>(s.workers.size()) < t) s.workers.push_back(s.solver->clone());

  py::array_t<double> qdd({states, static_cast<py::ssize_t>(n)}), tau_c({states, static_cast<py::ssize_t>(n)});
  py::array_t<double> nu({states, static_cast<py::ssize_t>(m)}), unmet({states, static_cast<py::ssize_t>(m)});
  py::array_t<std::int32_t> rank(states);
  py::array_t<std::int8_t> codes(states);
  const BatchIo io{q.data(), has_qd ? qd.data() : nullptr, has_tau ? tau.data() : nullptr, s.zeros.data(),
                   qdd.mutable_data(), tau_c.mutable_data(), nu.mutable_data(), unmet.mutable_data(),
                   rank.mutable_data(), codes.mutable_data(), nq, n, m};
  std::vector<Failure> failures(static_cast<std::size_t>(t));
  {
    py::gil_scoped_release release;  // nothing below touches a Python object
    std::vector<std::thread> pool;
    auto chunk = [&](int k) {
      const py::ssize_t begin = states * k / t, end = states * (k + 1) / t;
      runStates(*s.workers[static_cast<std::size_t>(k)], s.batch_inputs, g, io, begin, end,
                failures[static_cast<std::size_t>(k)]);
    };
    try {
      for (int k = 1; k < t; ++k) pool.emplace_back(chunk, k);
    } catch (...) {
      for (auto& th : pool) th.join();
      throw;
    }
    chunk(0);
    for (auto& th : pool) th.join();
  }
  const Failure* first = nullptr;
  for (const Failure& f : failures)
    if (f.state >= 0 && (first == nullptr || f.state < first->state)) first = &f;
  if (first != nullptr) {
    StatusContext c;
    c.model = &pm;
    c.names = ArgNames{"Q", "QD", "QDD", "TAU", static_cast<int>(first->state)};
    c.q = q.data() + first->state * nq;
    c.qd = has_qd ? qd.data() + first->state * n : s.zeros.data();
    c.tau = has_tau ? tau.data() + first->state * n : s.zeros.data();
    c.gravity = g;
    throwStatus(first->status, c);
  }
  // The coupling status per state in the result file's words.
  py::module_ np = py::module_::import("numpy");
  const py::object words = np.attr("array")(py::make_tuple(couplingStatusName(CouplingStatus::FullRank),
                                                           couplingStatusName(CouplingStatus::NearSingular),
                                                           couplingStatusName(CouplingStatus::Singular)));
  return BatchResult{qdd, tau_c, nu, unmet, rank, words[codes]};
}

// --- C++ reference loops for benchmarks/python (not API) ---------------------------------------------------------

/// Seconds per compute() of a C++ loop on one state: what solve's overhead is measured against.
double cppSolveLoop(PySolver& s, py::handle q_obj, py::handle qd_obj, py::handle tau_obj, py::handle gravity,
                    py::handle constraints, int repeats) {
  const int n = s.model->model.dof();
  const DoubleArray q = vectorArg(q_obj, "q", s.model->model.nq(), ""), qd = vectorArg(qd_obj, "qd", n, ""), tau = vectorArg(tau_obj, "tau", n, "");
  const Vector3<double> g = gravityArg(gravity);
  ResolvedInputs in;
  in.update(*s.model, constraints, py::none());
  const std::unique_ptr<SolverBase> solver = s.solver->clone();
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  int failures = 0;
  for (int k = 0; k < repeats; ++k)
    failures += solver->compute(mapVector(q), mapVector(qd), mapVector(tau), g, in.wrenches(), in.constraints()).ok() ? 0 : 1;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return failures == 0 ? seconds / std::max(1, repeats) : std::numeric_limits<double>::quiet_NaN();
}

/// Seconds for a plain C++ loop over the states (compute, then q̈ copied out): solve_batch's reference.
double cppBatchLoop(PySolver& s, py::handle q_obj, py::handle qd_obj, py::handle tau_obj, py::handle gravity,
                    py::handle constraints) {
  const int n = s.model->model.dof();
  const DoubleArray q = statesArg(q_obj, "Q", -1, s.model->model.nq());
  const DoubleArray qd = statesArg(qd_obj, "QD", q.shape(0), n), tau = statesArg(tau_obj, "TAU", q.shape(0), n);
  const Vector3<double> g = gravityArg(gravity);
  ResolvedInputs in;
  in.update(*s.model, constraints, py::none());
  const std::unique_ptr<SolverBase> solver = s.solver->clone();
  std::vector<double> out(static_cast<std::size_t>(q.shape(0) * n));
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  int failures = 0;
  for (py::ssize_t i = 0; i < q.shape(0); ++i) {
    const int nq = s.model->model.nq();
    const Eigen::Map<const VectorX<double>> qi(q.data() + i * nq, nq), qdi(qd.data() + i * n, n), taui(tau.data() + i * n, n);
    failures += solver->compute(qi, qdi, taui, g, in.wrenches(), in.constraints()).ok() ? 0 : 1;
    std::copy_n(solver->qdd().data(), n, out.data() + i * n);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return failures == 0 ? seconds : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

void bindSolver(py::module_& m) {
  py::class_<Result>(m, "Result", "The outcome of HybridDynamics.solve (arrays are views of the result's own copy).")
      .def_property_readonly("qdd", [](py::object self) { const auto& r = self.cast<const Result&>(); return view(self, r, r.qdd(), r.n); },
                             "joint accelerations (dof)")
      .def_property_readonly("nu", [](py::object self) { const auto& r = self.cast<const Result&>(); return view(self, r, r.nu(), r.m); },
                             "constraint forces, one per row (minimum norm)")
      .def_property_readonly("tau_constraint",
                             [](py::object self) { const auto& r = self.cast<const Result&>(); return view(self, r, r.tauConstraint(), r.n); },
                             "the torques the constraints add: tau + tau_constraint realises qdd")
      .def_property_readonly("tau_command",
                             [](py::object self) { const auto& r = self.cast<const Result&>(); return view(self, r, r.tauCommand(), r.n); },
                             "tau + tau_constraint")
      .def_property_readonly("unmet", [](py::object self) { const auto& r = self.cast<const Result&>(); return view(self, r, r.unmet(), r.m); },
                             "directions . a - b per row after solving (zero where the task is feasible)")
      .def_property_readonly("constraint_wrenches",
                             [](py::object self) { const auto& r = self.cast<const Result&>(); return view(self, r, r.wrenches(), r.sets, 6); },
                             "per constraint set, the wrench -A nu it exerts on its link, in its frame (sets x 6)")
      .def_property_readonly("link_accelerations",
                             [](py::object self) {
                               auto& r = self.cast<Result&>();
                               r.makeAccelerations();
                               return view(self, r, r.accelerations(), r.links, 6);
                             },
                             "every link's true spatial acceleration in the base frame (link_count x 6, model order)")
      .def_readonly("rank", &Result::rank)
      .def_property_readonly("status", [](const Result& r) { return couplingStatusName(r.status); },
                             "'full_rank', 'near_singular' or 'singular'")
      .def("__repr__", [](const Result& r) {
        return "<vereshchagin.Result rank " + std::to_string(r.rank) + " of " + std::to_string(r.m) + ", " +
               couplingStatusName(r.status) + ">";
      });

  py::class_<BatchResult>(m, "BatchResult", "The outcome of HybridDynamics.solve_batch: one row per state.")
      .def_readonly("qdd", &BatchResult::qdd)
      .def_readonly("tau_constraint", &BatchResult::tau_constraint)
      .def_readonly("nu", &BatchResult::nu)
      .def_readonly("unmet", &BatchResult::unmet)
      .def_readonly("rank", &BatchResult::rank)
      .def_readonly("status", &BatchResult::status, "'full_rank', 'near_singular' or 'singular' per state")
      .def("__len__", [](const BatchResult& b) { return b.rank.shape(0); })
      .def("__repr__", [](const BatchResult& b) { return "<vereshchagin.BatchResult " + std::to_string(b.rank.shape(0)) + " states>"; });

  const py::tuple default_gravity = py::make_tuple(0.0, 0.0, -9.81);
  const CouplingThresholds<double> defaults;
  py::class_<PySolver>(m, "HybridDynamics",
                       "The Popov-Vereshchagin hybrid-dynamics solver for `model` with exactly `rows` constraint rows.")
      .def(py::init([](ModelPtr model, int rows, const std::string& policy, double lost, double near_singular, bool damped,
                       bool warm_start) {
             if (!model) throw py::type_error("model: expected a vereshchagin.Model, got None");
             return std::make_unique<PySolver>(std::move(model), rows, policyFromName(policy),
                                               thresholdsArg(lost, near_singular, damped), warm_start);
           }),
           py::arg("model"), py::arg("rows"), py::kw_only(), py::arg("policy") = "svd", py::arg("lost") = defaults.lost,
           py::arg("near_singular") = defaults.near_singular, py::arg("damped") = defaults.damped,
           py::arg("warm_start") = false,
           "policy: 'svd', 'ldlt' or 'rrqr' (the precompiled coupling policies); lost and near_singular: the relative "
           "thresholds on the unit-scaled coupling matrix; damped: damped least squares instead of exact enforcement; "
           "warm_start (svd only): each solve starts its SVD from the previous solve's (the same result to rounding, "
           "fewer sweeps along a trajectory).")
      .def("solve", &solve, py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("gravity") = default_gravity,
           py::arg("constraints") = py::list(), py::arg("wrenches") = py::none(),
           "Solves one instant (qd, tau: None for zeros). Raises ValueError/KeyError naming the bad input.")
      .def("singularity_report", &singularity,
           "The singularity report of the last solve: the command-line program's JSON 'singularity' block as a dict.")
      .def("solve_batch", &solveBatch, py::arg("Q"), py::arg("QD"), py::arg("TAU"), py::arg("gravity") = default_gravity,
           py::arg("constraints") = py::list(), py::arg("wrenches") = py::none(), py::arg("threads") = 1,
           "Solves N states (rows of Q, QD, TAU: N x dof; QD, TAU may be None for zeros) with the GIL released, split "
           "over `threads` threads (0: one per core), one solver each. Does not change what singularity_report sees.")
      .def_property_readonly("model", [](const PySolver& s) { return s.model; })
      .def_property_readonly("rows", [](const PySolver& s) { return s.solver->rows(); })
      .def_property_readonly("policy", [](const PySolver& s) { return policyName(s.policy); })
      .def_property(
          "warm_start", [](const PySolver& s) { return s.solver->warmStart(); },
          [](PySolver& s, bool on) { s.setWarmStart(on); },
          "Svd's warm start (policy 'svd' only). Setting it, on or off, forgets the previous solve.")
      .def_property_readonly("thresholds",
                             [](const PySolver& s) {
                               const CouplingThresholds<double> t = s.solver->thresholds();
                               py::dict d;
                               d["lost"] = t.lost;
                               d["near_singular"] = t.near_singular;
                               d["damped"] = t.damped;
                               return d;
                             })
      .def("__repr__",
           [](const PySolver& s) {
             return "<vereshchagin.HybridDynamics " + std::string(policyName(s.policy)) +
                    (s.solver->warmStart() ? " (warm start)" : "") + ", " + std::to_string(s.solver->rows()) + " rows, " +
                    std::to_string(s.model->model.dof()) + " dof>";
           })
      .def(py::pickle(
          [](const PySolver& s) {
            const CouplingThresholds<double> t = s.solver->thresholds();
            return py::make_tuple(s.model, s.solver->rows(), policyName(s.policy), t.lost, t.near_singular, t.damped,
                                  s.solver->warmStart());
          },
          [](const py::tuple& t) {  // 6 fields: pickled before the warm start was exposed
            if (t.size() != 6 && t.size() != 7) throwValue("HybridDynamics pickle: expected 6 or 7 fields");
            return std::make_unique<PySolver>(t[0].cast<ModelPtr>(), t[1].cast<int>(), policyFromName(t[2].cast<std::string>()),
                                              thresholdsArg(t[3].cast<double>(), t[4].cast<double>(), t[5].cast<bool>()),
                                              t.size() == 7 && t[6].cast<bool>());
          }));

  py::module_ bench = m.def_submodule("_benchmark", "C++ reference loops for benchmarks/python (not API).");
  bench.def("cpp_solve_loop", &cppSolveLoop, py::arg("solver"), py::arg("q"), py::arg("qd"), py::arg("tau"),
            py::arg("gravity"), py::arg("constraints"), py::arg("repeats"));
  bench.def("cpp_batch_loop", &cppBatchLoop, py::arg("solver"), py::arg("Q"), py::arg("QD"), py::arg("TAU"),
            py::arg("gravity"), py::arg("constraints"));
}

}  // namespace vereshchagin::python
