#pragma once
// A task file (docs/task-format.md, "The task file") after it has been read and checked, and the
// result of solving it. Plain data: no JSON here (task_io.cpp reads and writes the JSON;
// text_report.cpp prints the same result for people).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vereshchagin/model/reference_frame.hpp"
#include "vereshchagin/model/root_joint.hpp"
#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin::cli {

enum class PolicyKind { Svd, Ldlt, Rrqr };

inline const char* policyKindName(PolicyKind p) {
  switch (p) {
    case PolicyKind::Svd: return "svd";
    case PolicyKind::Ldlt: return "ldlt";
    case PolicyKind::Rrqr: return "rrqr";
  }
  return "?";
}

inline std::optional<PolicyKind> policyKindFromName(const std::string& name) {
  if (name == "svd") return PolicyKind::Svd;
  if (name == "ldlt") return PolicyKind::Ldlt;
  if (name == "rrqr") return PolicyKind::Rrqr;
  return std::nullopt;
}

/// An entry of "external_wrenches".
struct TaskWrench {
  std::string link;
  ReferenceFrame frame = ReferenceFrame::Base;
  Vector6<double> wrench = Vector6<double>::Zero();
};

/// An entry of "constraints".
struct TaskConstraint {
  std::string link;
  ReferenceFrame frame = ReferenceFrame::Base;
  AccelerationKind kind = AccelerationKind::Spatial;
  Matrix6X<double> directions;          ///< 6 × m_k, every column non-zero
  VectorX<double> acceleration_energy;  ///< m_k
};

/// A task file whose structure, types, fixed lengths (3, 6, m_k), numbers and names of frames and
/// policies are checked. Joint-array lengths and link names need the robot: solve.cpp checks them.
struct Task {
  std::string source;  ///< the file name as given (used in every message)
  std::optional<std::string> root, tip;
  std::optional<RootJoint> base;  ///< "base": the joint between the world and the model's root link
  Vector3<double> gravity = Vector3<double>(0.0, 0.0, -9.81);
  std::optional<std::vector<double>> q, qd, tau, rotor_inertia;
  std::vector<TaskWrench> external_wrenches;
  std::vector<TaskConstraint> constraints;
  std::optional<PolicyKind> policy;
};

/// What `solve` found, in the names and order of the result format.
struct SolveResult {
  // The problem, for the text report.
  std::string urdf_path, task_path;
  std::string root, tip;  ///< tip empty: the whole tree below root
  std::string base = "fixed";
  std::vector<double> q, qd, tau;
  std::vector<std::string> configuration_names;  ///< the entries of q (nq of them)
  std::vector<std::string> movable_joints;       ///< one per entry of rank_by_joint
  std::vector<TaskConstraint> constraints;

  std::vector<std::string> joints;  ///< the velocity coordinates (q̇, q̈, τ), nv of them
  std::string policy;
  VectorX<double> qdd, tau_constraint, tau_command, nu;

  struct LinkWrenchOut {
    std::string link, frame;
    Vector6<double> wrench;
  };
  std::vector<LinkWrenchOut> constraint_wrenches;
  std::vector<std::pair<std::string, Vector6<double>>> link_accelerations;  ///< model order

  struct LostDirection {
    int direction = 0, constraint = 0;
    std::string link, frame;
    Vector6<double> wrench;
    std::string in_words;  ///< axisName(wrench): "linear z", or empty when not axis-aligned
  };
  struct LostOnConstraint {  ///< SingularityReport::lost_by_set, with names
    int constraint = 0;
    std::string link, frame;
    std::string words;  ///< the span of the lost wrenches on that link: axis names, else the basis vectors
    bool axis_aligned = false;  ///< words are axis names
    MatrixX<double> basis;      ///< orthonormal basis of that span (6 × k)
  };
  struct Singularity {
    int constraints = 0, rank = 0;
    std::string status = "full_rank";
    VectorX<double> singular_values;
    bool singular_values_from_policy = false;
    double condition_number = 1.0;
    MatrixX<double> lost_combinations;  ///< m × (m − rank)
    std::vector<LostDirection> lost_directions;
    std::vector<LostOnConstraint> lost_in_words;
    VectorX<double> unmet;
    std::vector<int> rank_by_joint;
    VectorX<double> inverse_effective_masses;
    double threshold_lost = 0.0, threshold_near_singular = 0.0;
  } singularity;
};

}  // namespace vereshchagin::cli
