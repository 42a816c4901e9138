// `vereshchagin solve ROBOT.urdf TASK.json`: the task checked against the robot, solved with the
// chosen policy, and the result in the documented format (docs/task-format.md).

#include <cstdio>
#include <iostream>
#include <new>
#include <stdexcept>

#include <unistd.h>

#include "cli_error.hpp"
#include "commands.hpp"
#include "robot.hpp"
#include "task_io.hpp"
#include "text_util.hpp"
#include "vereshchagin/algorithms/configuration.hpp"
#include "vereshchagin/precompiled.hpp"  // the solvers and reports for double come from vereshchagin::precompiled

namespace vereshchagin::cli {

namespace {

/// The task in the solver's terms, every name resolved against the model.
struct Problem {
  Model<double> model;
  VectorX<double> q, qd, tau;
  LinkWrenches<double> wrenches;
  AccelerationConstraints<double> constraints;
};

/// The model the task asks for: the chain root -> tip, or the whole tree below root; `description`
/// names it for messages.
Model<double> taskModel(const Task& task, const Model<double>& full, const SolveOptions& options,
                        std::string& description) {
  BuildOptions build;
  build.require_physical_inertia = !options.allow_nonphysical_inertia;
  const std::string root = task.root.value_or(full.rootLinkName());
  if (!full.hasLink(root)) failInput(task.source, "root", "unknown link '" + root + "' (not in " + options.urdf_path + ")");
  if (task.tip) {
    if (!full.hasLink(*task.tip))
      failInput(task.source, "tip", "unknown link '" + *task.tip + "' (not in " + options.urdf_path + ")");
    description = "the chain '" + root + "' -> '" + *task.tip + "'";
    try {
      return extractChain(full, root, *task.tip, build);
    } catch (const ModelError& e) {
      failInput(task.source, "tip", e.what());
    }
  }
  description = "the tree below '" + root + "'";
  try {
    return extractSubtree(full, root, build);
  } catch (const ModelError& e) {
    failInput(task.source, "root", e.what());
  }
}

/// taskModel on the base the task asks for (model/root_joint.hpp).
Model<double> taskModelOnBase(const Task& task, const Model<double>& full, const SolveOptions& options,
                              std::string& description) {
  const Model<double> model = taskModel(task, full, options, description);
  const RootJoint base = task.base.value_or(RootJoint::Fixed);
  if (base == RootJoint::Fixed) return model;
  BuildOptions build;
  build.require_physical_inertia = !options.allow_nonphysical_inertia;
  description += std::string(" on a ") + rootJointName(base) + " base";
  try {
    return withRootJoint(model, base, build);
  } catch (const ModelError& e) {
    failInput(task.source, "base", e.what());
  }
}

/// Resolves names and joint arrays against the task's model; every failure names the field.
class Resolver {
 public:
  Resolver(const Task& task, const std::string& urdf_path, const Model<double>& full, const Model<double>& model,
           std::string description)
      : task_(task), urdf_path_(urdf_path), full_(full), model_(model), description_(std::move(description)) {}

  LinkIndex link(const std::string& name, const std::string& field) const {
    if (model_.hasLink(name)) return model_.linkIndex(name);
    if (full_.hasLink(name)) failInput(task_.source, field, "link '" + name + "' is not part of " + description_);
    failInput(task_.source, field, "unknown link '" + name + "' (not in " + urdf_path_ + ")");
  }
  /// q̇, τ or the rotor inertias: one number per velocity coordinate (nv); zeros when absent.
  VectorX<double> jointArray(const std::optional<std::vector<double>>& values, const std::string& field) const {
    const int n = model_.nv();
    if (!values) return VectorX<double>::Zero(n);
    if (static_cast<int>(values->size()) != n)
      failInput(task_.source, field,
                "expected " + count(n, "number") + ", got " + std::to_string(values->size()) + " (" +
                    (model_.hasMultiDofJoints() ? std::string("one per velocity coordinate of ")
                                                : std::string("one per movable joint of ")) +
                    description_ + ")");
    return Eigen::Map<const VectorX<double>>(values->data(), n);
  }
  /// q: nq numbers (quaternions of unit norm within kQuaternionNormTolerance); the neutral
  /// configuration when absent.
  VectorX<double> configuration(const std::optional<std::vector<double>>& values) const {
    const int n = model_.nq();
    if (!values) return neutralConfiguration(model_);
    if (static_cast<int>(values->size()) != n)
      failInput(task_.source, "q",
                "expected " + count(n, "number") + ", got " + std::to_string(values->size()) + " (" +
                    (model_.hasMultiDofJoints() ? std::string("one per configuration coordinate of ")
                                                : std::string("one per movable joint of ")) +
                    description_ + ")");
    const VectorX<double> q = Eigen::Map<const VectorX<double>>(values->data(), n);
    const Status s = checkConfiguration(model_, q);  // the numbers are finite: the task reader checked
    if (s.error == vereshchagin::InputError::NonUnitQuaternion) {
      const int k = s.row;
      std::string joint;
      for (BodyIndex b(0); b < model_.dof(); ++b)
        if (model_.quaternionIndexOfBody(b) == k) joint = model_.joint(model_.jointOfBody(b)).name;
      failInput(task_.source, "q",
                "entries " + std::to_string(k) + " to " + std::to_string(k + 3) + " (the quaternion qw, qx, qy, qz of joint '" +
                    joint + "') have norm " + format("%.9g", q.segment<4>(k).norm()) +
                    ": a unit quaternion is needed (within 1e-6; nothing is normalised beyond that)");
    }
    if (!s.ok()) failInput(task_.source, "q", describe(s));
    return q;
  }

 private:
  const Task& task_;
  const std::string& urdf_path_;
  const Model<double>& full_;
  const Model<double>& model_;
  std::string description_;
};

Problem resolveProblem(const Task& task, const SolveOptions& options, const Model<double>& full) {
  std::string description;
  Problem p{taskModelOnBase(task, full, options, description), {}, {}, {}, {}, {}};
  const Resolver resolve(task, options.urdf_path, full, p.model, description);
  p.q = resolve.configuration(task.q);
  p.qd = resolve.jointArray(task.qd, "qd");
  p.tau = resolve.jointArray(task.tau, "tau");
  if (task.rotor_inertia) {
    const VectorX<double> d = resolve.jointArray(task.rotor_inertia, "rotor_inertia");
    BuildOptions build;
    build.require_physical_inertia = !options.allow_nonphysical_inertia;
    try {
      p.model = withRotorInertias(p.model, d, build);
    } catch (const ModelError& e) {
      failInput(task.source, "rotor_inertia", e.what());
    }
  }
  for (std::size_t k = 0; k < task.external_wrenches.size(); ++k) {
    const TaskWrench& w = task.external_wrenches[k];
    p.wrenches.push_back({resolve.link(w.link, "external_wrenches[" + std::to_string(k) + "].link"), w.frame,
                          Force<double>::fromVector(w.wrench)});
  }
  for (std::size_t k = 0; k < task.constraints.size(); ++k) {
    const TaskConstraint& c = task.constraints[k];
    AccelerationConstraint<double> set;
    set.link = resolve.link(c.link, "constraints[" + std::to_string(k) + "].link");
    set.frame = c.frame;
    set.kind = c.kind;
    set.directions = c.directions;
    set.acceleration_energy = c.acceleration_energy;
    p.constraints.push_back(std::move(set));
  }
  return p;
}

/// The singularity block of the result, with names.
SolveResult::Singularity singularityOf(const SingularityReport<double>& report, const Model<double>& model,
                                       const CouplingThresholds<double>& thresholds) {
  SolveResult::Singularity s;
  s.constraints = report.constraints;
  s.rank = report.rank;
  s.status = couplingStatusName(report.status);
  s.singular_values = report.singular_values;
  s.singular_values_from_policy = report.singular_values_from_policy;
  s.condition_number = report.condition_number;
  s.lost_combinations = report.lost_combinations;
  for (const auto& d : report.lost_directions)
    s.lost_directions.push_back({d.direction, d.constraint, model.linkName(d.link), referenceFrameName(d.frame),
                                 d.wrench.toVector(), axisName(d.wrench.toVector())});
  for (const auto& lost : report.lost_by_set)
    s.lost_in_words.push_back({lost.constraint, model.linkName(lost.link), referenceFrameName(lost.frame), lost.words,
                               lost.axis_aligned, lost.wrenches});
  s.unmet = report.unmet;
  s.rank_by_joint = report.rank_by_joint;
  s.inverse_effective_masses = report.inverse_effective_masses;
  s.threshold_lost = thresholds.lost;
  s.threshold_near_singular = thresholds.near_singular;
  return s;
}

/// A solve that failed although the task passed every check: the model or the numbers are the cause.
[[noreturn]] void failSolve(const Status& status, const Problem& p, const Task& task, const std::string& urdf_path) {
  if (status.error == vereshchagin::InputError::IndefiniteMassMatrix)
    failInput(urdf_path, "",
              "the mass matrix is not positive definite at this configuration (the articulated inertia of joint '" +
                  p.model.joint(p.model.jointOfBody(BodyIndex(status.item))).name +
                  "' is not positive): the inertias are not physical");
  if (status.error == vereshchagin::InputError::NonFiniteResult)
    failInput(task.source, "", "the results are not finite numbers: the task's values are too extreme to solve");
  throw std::logic_error("the solver rejected a task that passed the command-line checks (" + describe(status) + ")");
}

template <typename Policy>
void solveWith(const Problem& p, const Task& task, const std::string& urdf_path, SolveResult& r) {
  HybridDynamics<double, Policy> solver(p.model, constraintRowCount(p.constraints));
  const Status status = solver.compute(p.q, p.qd, p.tau, task.gravity, p.wrenches, p.constraints);
  if (!status.ok()) failSolve(status, p, task, urdf_path);
  const Model<double>& model = p.model;
  r.joints = model.jointNames();
  r.configuration_names = model.configurationNames();
  r.movable_joints = model.movableJointNames();
  r.qdd = solver.jointAccelerations();
  r.tau_constraint = solver.tauConstraint();
  r.tau_command = p.tau + r.tau_constraint;
  r.nu = solver.constraintForces();
  for (int k = 0; k < static_cast<int>(p.constraints.size()); ++k)
    r.constraint_wrenches.push_back({model.linkName(p.constraints[k].link), referenceFrameName(p.constraints[k].frame),
                                     solver.constraintWrench(k).toVector()});
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    r.link_accelerations.emplace_back(
        model.linkName(l), solver.linkAcceleration(l, ReferenceFrame::Base, AccelerationKind::Spatial).toVector());
  r.singularity = singularityOf(singularityReport(solver, p.constraints), model, solver.policy().thresholds());
}

}  // namespace

SolveResult solveTask(const SolveOptions& options) {
  const Task task = readTaskFile(options.task_path);
  const Model<double> full = loadRobot(options.urdf_path, options.allow_nonphysical_inertia);
  return solveTask(task, full, options);
}

SolveResult solveTask(const Task& task, const Model<double>& full, const SolveOptions& options) {
  const Problem p = resolveProblem(task, options, full);

  SolveResult r;
  r.urdf_path = options.urdf_path;
  r.task_path = task.source;
  r.root = task.root.value_or(full.rootLinkName());
  r.tip = task.tip.value_or("");
  r.base = rootJointName(task.base.value_or(RootJoint::Fixed));
  r.q.assign(p.q.data(), p.q.data() + p.q.size());
  r.qd.assign(p.qd.data(), p.qd.data() + p.qd.size());
  r.tau.assign(p.tau.data(), p.tau.data() + p.tau.size());
  r.constraints = task.constraints;
  const PolicyKind policy = options.policy ? *options.policy : task.policy.value_or(PolicyKind::Svd);
  r.policy = policyKindName(policy);
  // The solver holds several m × m matrices (at least five, for every policy): a task whose rows need more
  // than the machine's memory is refused before anything is allocated (with memory overcommitted, the
  // allocation could succeed and filling it end in the out-of-memory killer).
  const double rows = constraintRowCount(p.constraints);
  const double needed = 5.0 * 8.0 * rows * rows;
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  if (memory > 0 && needed > memory)
    failInput(task.source, "constraints",
              format("%.0f rows in total: the solver's m x m matrices would need %.3g GB, more than this machine's %.3g GB",
                     rows, needed / 1e9, memory / 1e9));
  try {
    switch (policy) {
      case PolicyKind::Svd: solveWith<Svd<double>>(p, task, options.urdf_path, r); break;
      case PolicyKind::Ldlt: solveWith<LdltRankOne<double>>(p, task, options.urdf_path, r); break;
      case PolicyKind::Rrqr: solveWith<Rrqr<double>>(p, task, options.urdf_path, r); break;
    }
  } catch (const std::bad_alloc&) {
    // The solver holds m × m matrices: a task of 10⁵ rows needs more memory than there is.
    failInput(task.source, "constraints",
              format("%.0f rows in total: not enough memory for the solver (its coupling matrices are m x m)", rows));
  }
  return r;
}

int solveCommand(const SolveOptions& options) {
  const SolveResult r = solveTask(options);
  const std::string out = options.format == OutputFormat::Json ? resultToJson(r) : resultToText(r);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return outputStatus();
}

}  // namespace vereshchagin::cli
