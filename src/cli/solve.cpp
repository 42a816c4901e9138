// `vereshchagin solve ROBOT.urdf TASK.json`: the task checked against the robot, solved with the
// chosen policy, and the result in the documented format (/work/shared/task-format.md).

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "cli_error.hpp"
#include "commands.hpp"
#include "robot.hpp"
#include "task_io.hpp"
#include "vereshchagin/diagnostics/singularity_report.hpp"
#include "vereshchagin/io/urdf.hpp"
#include "vereshchagin/model/model_edit.hpp"
#include "vereshchagin/policy/ldlt_rank_one.hpp"
#include "vereshchagin/policy/rrqr.hpp"
#include "vereshchagin/policy/svd.hpp"
#include "vereshchagin/solver/hybrid_dynamics.hpp"

namespace vereshchagin::cli {

namespace {

/// The task in the solver's terms, every name resolved against the model.
struct Problem {
  Model<double> model;
  VectorX<double> q, qd, tau;
  LinkWrenches<double> wrenches;
  AccelerationConstraints<double> constraints;
};

class Resolver {
 public:
  Resolver(const Task& task, const std::string& urdf_path, const Model<double>& full, const Model<double>& model,
           std::string description)
      : task_(task), urdf_path_(urdf_path), full_(full), model_(model), description_(std::move(description)) {}

  int link(const std::string& name, const std::string& field) const {
    if (model_.hasLink(name)) return model_.linkIndex(name);
    if (full_.hasLink(name))
      failInput(task_.source, field, "link '" + name + "' is not part of " + description_);
    failInput(task_.source, field, "unknown link '" + name + "' (not in " + urdf_path_ + ")");
  }
  VectorX<double> jointArray(const std::optional<std::vector<double>>& values, const std::string& field) const {
    const int n = model_.dof();
    if (!values) return VectorX<double>::Zero(n);
    if (static_cast<int>(values->size()) != n)
      failInput(task_.source, field,
                "expected " + std::to_string(n) + " numbers, got " + std::to_string(values->size()) +
                    " (one per movable joint of " + description_ + ")");
    return Eigen::Map<const VectorX<double>>(values->data(), n);
  }

 private:
  const Task& task_;
  const std::string& urdf_path_;
  const Model<double>& full_;
  const Model<double>& model_;
  std::string description_;
};

template <typename Policy>
void solveWith(const Problem& p, const Task& task, SolveResult& r) {
  const int m = constraintRowCount(p.constraints);
  HybridDynamics<double, Policy> solver(p.model, m);
  const Vector3<double>& g = task.gravity;
  if (solver.compute(p.q, p.qd, p.tau, g, p.wrenches, p.constraints) != SolveStatus::Success)
    throw std::logic_error("the solver rejected a task that passed the command-line checks");
  const SingularityReport<double> report = singularityReport(solver, p.constraints);
  const Model<double>& model = p.model;

  r.joints = model.jointNames();
  r.qdd = solver.jointAccelerations();
  r.tau_constraint = solver.tauConstraint();
  r.tau_command = p.tau + r.tau_constraint;
  r.nu = solver.constraintForces();
  for (int k = 0; k < static_cast<int>(p.constraints.size()); ++k)
    r.constraint_wrenches.push_back({model.linkName(p.constraints[k].link), frameName(p.constraints[k].frame),
                                     solver.constraintWrench(k).toVector()});
  for (int l = 0; l < model.linkCount(); ++l)
    r.link_accelerations.emplace_back(model.linkName(l),
                                      solver.linkAcceleration(l, Frame::Base, AccelerationKind::Spatial).toVector());

  SolveResult::Singularity& s = r.singularity;
  s.constraints = report.constraints;
  s.rank = report.rank;
  s.status = couplingStatusName(report.status);
  s.singular_values = report.singular_values;
  s.singular_values_from_policy = report.singular_values_from_policy;
  s.condition_number = report.condition_number;
  s.lost_combinations = report.lost_combinations;
  if (s.lost_combinations.rows() != m) s.lost_combinations.setZero(m, 0);
  for (const auto& d : report.lost_directions)
    s.lost_directions.push_back({d.direction, d.constraint, model.linkName(d.link), frameName(d.frame),
                                 d.wrench.toVector(), axisName(d.wrench.toVector())});
  for (const auto& lost : report.lost_by_set)
    s.lost_in_words.push_back(
        {lost.constraint, model.linkName(lost.link), frameName(lost.frame), lost.words, lost.axis_aligned, lost.wrenches});
  s.unmet = report.unmet;
  s.rank_by_joint = report.rank_by_joint;
  s.inverse_effective_masses = report.inverse_effective_masses;
  s.threshold_lost = solver.policy().thresholds().lost;
  s.threshold_near_singular = solver.policy().thresholds().near_singular;
}

/// Points command-line users at the opt-out for non-physical inertias.
std::string withInertiaHint(const std::string& message) {
  return message.find("not physical") == std::string::npos
             ? message
             : message + " (command line: --allow-nonphysical-inertia)";
}

}  // namespace

Model<double> loadRobot(const std::string& path, bool allow_nonphysical_inertia) {
  try {
    UrdfOptions options;
    options.build.require_physical_inertia = !allow_nonphysical_inertia;
    return loadUrdfFile(path, options);
  } catch (const UrdfError& e) {
    throw InputError(withInertiaHint(e.what()));  // "<path>: ..."
  } catch (const ModelError& e) {
    throw InputError(withInertiaHint(path + ": " + e.what()));
  }
}

SolveResult solveTask(const SolveOptions& options) {
  const Task task = readTaskFile(options.task_path);
  BuildOptions build;
  build.require_physical_inertia = !options.allow_nonphysical_inertia;
  const Model<double> full = loadRobot(options.urdf_path, options.allow_nonphysical_inertia);
  const std::string& source = task.source;

  // The model: the chain root -> tip, or the whole tree below root.
  const std::string root = task.root.value_or(full.rootLinkName());
  if (!full.hasLink(root)) failInput(source, "root", "unknown link '" + root + "' (not in " + options.urdf_path + ")");
  std::string description;
  Model<double> model = [&]() {
    if (task.tip) {
      if (!full.hasLink(*task.tip))
        failInput(source, "tip", "unknown link '" + *task.tip + "' (not in " + options.urdf_path + ")");
      description = "the chain '" + root + "' -> '" + *task.tip + "'";
      try {
        return extractChain(full, root, *task.tip, build);
      } catch (const ModelError& e) {
        failInput(source, "tip", e.what());
      }
    }
    description = "the tree below '" + root + "'";
    try {
      return extractSubtree(full, root, build);
    } catch (const ModelError& e) {
      failInput(source, "root", e.what());
    }
  }();

  Problem p{model, {}, {}, {}, {}, {}};
  {
    const Resolver resolve(task, options.urdf_path, full, model, description);
    p.q = resolve.jointArray(task.q, "q");
    p.qd = resolve.jointArray(task.qd, "qd");
    p.tau = resolve.jointArray(task.tau, "tau");
    if (task.rotor_inertia) {
      const VectorX<double> d = resolve.jointArray(task.rotor_inertia, "rotor_inertia");
      try {
        p.model = withRotorInertias(model, d, build);
      } catch (const ModelError& e) {
        failInput(source, "rotor_inertia", e.what());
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
  }

  SolveResult r;
  r.urdf_path = options.urdf_path;
  r.task_path = source;
  r.root = root;
  r.tip = task.tip.value_or("");
  r.q.assign(p.q.data(), p.q.data() + p.q.size());
  r.qd.assign(p.qd.data(), p.qd.data() + p.qd.size());
  r.tau.assign(p.tau.data(), p.tau.data() + p.tau.size());
  r.constraints = task.constraints;
  const PolicyKind policy = options.policy ? *options.policy : task.policy.value_or(PolicyKind::Svd);
  r.policy = policyKindName(policy);
  switch (policy) {
    case PolicyKind::Svd: solveWith<Svd<double>>(p, task, r); break;
    case PolicyKind::Ldlt: solveWith<LdltRankOne<double>>(p, task, r); break;
    case PolicyKind::Rrqr: solveWith<Rrqr<double>>(p, task, r); break;
  }
  return r;
}

int solveCommand(const SolveOptions& options) {
  const SolveResult r = solveTask(options);
  const std::string out = options.format == OutputFormat::Json ? resultToJson(r) : resultToText(r);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace vereshchagin::cli
