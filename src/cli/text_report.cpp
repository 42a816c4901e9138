// `solve --format text`: the result file's content as a report for people.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "text_util.hpp"

namespace vereshchagin::cli {

namespace {

std::string row(const VectorX<double>& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += num(v[i]);
  return s;
}
std::string row(const Vector6<double>& v) { return row(VectorX<double>(v)); }

/// "[1 0 0 0 0 0]" for short, exact-looking vectors such as constraint directions.
std::string compact(const Vector6<double>& v) {
  std::string s = "[";
  for (int k = 0; k < 6; ++k) s += format("%s%.4g", k ? " " : "", v[k] == 0.0 ? 0.0 : v[k]);
  return s + "]";
}

std::string statusLine(const SolveResult::Singularity& s) {
  if (s.constraints == 0) return "rank 0 of 0: no constraints, this is plain forward dynamics (ABA)";
  const std::string head = format("rank %d of %d: %s", s.rank, s.constraints, s.status.c_str());
  if (s.status == "full_rank") return head + " - every row is enforced and well conditioned";
  if (s.status == "near_singular")
    return head + format(" - every row is enforced, but some only just (below %.3g of the largest scaled singular value "
                         "or row mobility): expect large forces",
                         s.threshold_near_singular);
  const int lost = s.constraints - s.rank;
  return head + format(" - %d of %d rows are lost: dropped, never enforced; the rest are met, and \"unmet\" shows by how "
                       "much each row is missed",
                       lost, s.constraints);
}

}  // namespace

std::string resultToText(const SolveResult& r) {
  std::string out;
  auto line = [&out](const std::string& s = std::string()) { out += s + "\n"; };
  const SolveResult::Singularity& s = r.singularity;
  const std::size_t n = r.joints.size();
  std::size_t name_width = 8;
  for (const auto& j : r.joints) name_width = std::max(name_width, j.size() + 2);
  for (const auto& l : r.link_accelerations) name_width = std::max(name_width, l.first.size() + 2);

  line("vereshchagin solve: " + r.task_path + " on " + r.urdf_path);
  line("  model        " + (r.tip.empty() ? "the tree below " + r.root : "the chain " + r.root + " -> " + r.tip) +
       format(" (%zu movable joints, %zu links)", n, r.link_accelerations.size()));
  line("  policy       " + r.policy);
  line(format("  constraints  %d rows in %zu set%s", s.constraints, r.constraints.size(), r.constraints.size() == 1 ? "" : "s"));
  line();

  line("Joints (model order)");
  line("  " + pad("joint", name_width) + format(" %12s %12s %12s %12s %12s %12s", "q", "qd", "tau", "qdd", "tau_constr.", "tau_command"));
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    line("  " + pad(r.joints[i], name_width) + num(r.q[i]) + num(r.qd[i]) + num(r.tau[i]) + num(r.qdd[k]) +
         num(r.tau_constraint[k]) + num(r.tau_command[k]));
  }
  line("  tau_constr. = tau_constraint: the torques the constraints need on top of tau (tau_command = tau + it)");
  line();

  if (!r.constraints.empty()) {
    line("Constraints (rows: direction . a = b; nu = force magnitude; unmet = direction . a - b after solving)");
    Eigen::Index offset = 0;
    for (std::size_t k = 0; k < r.constraints.size(); ++k) {
      const TaskConstraint& c = r.constraints[k];
      line(format("  [%zu] %s, frame %s, %s acceleration", k, r.constraint_wrenches[k].link.c_str(),
                  r.constraint_wrenches[k].frame.c_str(), accelerationKindName(c.kind)));
      line(format("      %-4s %-30s %12s %12s %12s", "row", "direction [f; n]", "b", "nu", "unmet"));
      for (Eigen::Index j = 0; j < c.directions.cols(); ++j, ++offset)
        line(format("      %-4d ", static_cast<int>(j)) + pad(compact(c.directions.col(j)), 30) + num(c.acceleration_energy[j]) +
             num(r.nu[offset]) + num(s.unmet[offset]));
      line("      wrench on the link [fx fy fz nx ny nz]:" + row(r.constraint_wrenches[k].wrench));
    }
    line();
  }

  line("Link accelerations (true spatial accelerations, base frame: [vx vy vz wx wy wz])");
  for (const auto& [link, a] : r.link_accelerations) line("  " + pad(link, name_width) + row(a));
  line();

  line("Singularity");
  line("  " + statusLine(s));
  if (s.constraints > 0) {
    const std::size_t w = 26;
    line(pad("  thresholds", w) + format("lost %.3g, near singular %.3g (relative to the largest scaled singular value)",
                                         s.threshold_lost, s.threshold_near_singular));
    line(pad("  singular values", w - 1) + row(s.singular_values));
    line(pad("", w) + "(of the unit-scaled coupling matrix S^-1 L S^-1, descending; " +
         (s.singular_values_from_policy ? "from the policy)" : "recomputed: this policy does not reveal them)"));
    line(pad("  condition number", w) + format("%.6g (largest / smallest kept singular value)", s.condition_number));
    line(pad("  inverse effective masses", w - 1) + row(s.inverse_effective_masses));
    line(pad("", w) + "(eigenvalues of L: the kinetic-energy-metric index, not Yoshikawa's; mixed units)");
  }
  if (!s.lost_in_words.empty()) {
    line("  lost directions, per constrained link:");
    for (const auto& w : s.lost_in_words)
      line(format("    [%d] %s (%s): ", w.constraint, w.link.c_str(), w.frame.c_str()) + w.words);
    line(format("  lost combinations (%ld, rows of all constraints in file order) and the wrenches they put on the links:",
                static_cast<long>(s.lost_combinations.cols())));
    for (Eigen::Index j = 0; j < s.lost_combinations.cols(); ++j) {
      line(format("    #%ld", static_cast<long>(j)) + row(VectorX<double>(s.lost_combinations.col(j))));
      for (const auto& d : s.lost_directions)
        if (d.direction == j)
          line(format("        on [%d] %s (%s):", d.constraint, d.link.c_str(), d.frame.c_str()) + row(d.wrench) +
               (d.in_words.empty() ? "" : "  = " + d.in_words));
    }
  }
  if (n > 0 && s.constraints > 0) {
    line("  rank by joint (coupling-matrix rank once the inward sweep has passed the joint)");
    for (std::size_t i = 0; i < n; ++i)
      line("    " + pad(r.joints[i], name_width) + format(" %d", s.rank_by_joint[i]));
  }
  return out;
}

}  // namespace vereshchagin::cli
