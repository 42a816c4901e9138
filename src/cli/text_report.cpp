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

/// Appends lines to a report.
class Report {
 public:
  void line(const std::string& s = std::string()) { out_ += s + "\n"; }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

std::size_t nameWidth(const SolveResult& r) {
  std::size_t width = 8;
  for (const auto& j : r.joints) width = std::max(width, j.size() + 2);
  for (const auto& l : r.link_accelerations) width = std::max(width, l.first.size() + 2);
  return width;
}

void headerSection(Report& out, const SolveResult& r) {
  const std::size_t n = r.joints.size();
  out.line("vereshchagin solve: " + r.task_path + " on " + r.urdf_path);
  out.line("  model        " + (r.tip.empty() ? "the tree below " + r.root : "the chain " + r.root + " -> " + r.tip) +
           (r.base == "fixed" ? std::string() : " on a " + r.base + " base") +
           format(" (%zu movable joints, %zu links)", r.movable_joints.size(), r.link_accelerations.size()) +
           (r.q.size() == n ? std::string() : format(", nq = %zu, nv = %zu", r.q.size(), n)));
  out.line("  policy       " + r.policy);
  out.line(format("  constraints  %d rows in %zu set%s", r.singularity.constraints, r.constraints.size(),
                  r.constraints.size() == 1 ? "" : "s"));
  out.line();
}

void jointSection(Report& out, const SolveResult& r, std::size_t width) {
  out.line("Joints (model order)");
  out.line("  " + pad("joint", width) +
           format(" %12s %12s %12s %12s %12s %12s", "q", "qd", "tau", "qdd", "tau_constr.", "tau_command"));
  const bool q_per_joint = r.q.size() == r.joints.size();  // else q has quaternions: listed below
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out.line("  " + pad(r.joints[i], width) + (q_per_joint ? num(r.q[i]) : format(" %12s", "")) + num(r.qd[i]) +
             num(r.tau[i]) + num(r.qdd[k]) + num(r.tau_constraint[k]) + num(r.tau_command[k]));
  }
  out.line("  tau_constr. = tau_constraint: the torques the constraints need on top of tau (tau_command = tau + it)");
  if (!q_per_joint) {
    out.line("  q (" + count(static_cast<long>(r.q.size()), "number") + ", base " + r.base + "):");
    for (std::size_t i = 0; i < r.q.size(); ++i) out.line("    " + pad(r.configuration_names[i], width) + num(r.q[i]));
  }
  out.line();
}

void constraintSection(Report& out, const SolveResult& r) {
  if (r.constraints.empty()) return;
  out.line("Constraints (rows: direction . a = b; nu = force magnitude; unmet = direction . a - b after solving)");
  Eigen::Index offset = 0;
  for (std::size_t k = 0; k < r.constraints.size(); ++k) {
    const TaskConstraint& c = r.constraints[k];
    out.line(format("  [%zu] %s, frame %s, %s acceleration", k, r.constraint_wrenches[k].link.c_str(),
                    r.constraint_wrenches[k].frame.c_str(), accelerationKindName(c.kind)));
    out.line(format("      %-4s %-30s %12s %12s %12s", "row", "direction [f; n]", "b", "nu", "unmet"));
    for (Eigen::Index j = 0; j < c.directions.cols(); ++j, ++offset)
      out.line(format("      %-4d ", static_cast<int>(j)) + pad(compact(c.directions.col(j)), 30) +
               num(c.acceleration_energy[j]) + num(r.nu[offset]) + num(r.singularity.unmet[offset]));
    out.line("      wrench on the link [fx fy fz nx ny nz]:" + row(r.constraint_wrenches[k].wrench));
  }
  out.line();
}

void accelerationSection(Report& out, const SolveResult& r, std::size_t width) {
  out.line("Link accelerations (true spatial accelerations, base frame: [vx vy vz wx wy wz])");
  for (const auto& [link, a] : r.link_accelerations) out.line("  " + pad(link, width) + row(a));
  out.line();
}

void spectrumLines(Report& out, const SolveResult::Singularity& s) {
  const std::size_t w = 26;
  out.line(pad("  thresholds", w) + format("lost %.3g, near singular %.3g (relative to the largest scaled singular value)",
                                           s.threshold_lost, s.threshold_near_singular));
  out.line(pad("  singular values", w - 1) + row(s.singular_values));
  out.line(pad("", w) + "(of the unit-scaled coupling matrix S^-1 L S^-1, descending; " +
           (s.singular_values_from_policy ? "from the policy)" : "recomputed: this policy does not reveal them)"));
  out.line(pad("  condition number", w) + format("%.6g (largest / smallest kept singular value)", s.condition_number));
  out.line(pad("  inverse effective masses", w - 1) + row(s.inverse_effective_masses));
  out.line(pad("", w) + "(eigenvalues of L: the kinetic-energy-metric index, not Yoshikawa's; mixed units)");
}

void lostLines(Report& out, const SolveResult::Singularity& s) {
  if (s.lost_in_words.empty()) return;
  out.line("  lost directions, per constrained link:");
  for (const auto& w : s.lost_in_words)
    out.line(format("    [%d] %s (%s): ", w.constraint, w.link.c_str(), w.frame.c_str()) + w.words);
  out.line(format("  lost combinations (%ld, rows of all constraints in file order) and the wrenches they put on the links:",
                  static_cast<long>(s.lost_combinations.cols())));
  for (Eigen::Index j = 0; j < s.lost_combinations.cols(); ++j) {
    out.line(format("    #%ld", static_cast<long>(j)) + row(VectorX<double>(s.lost_combinations.col(j))));
    for (const auto& d : s.lost_directions)
      if (d.direction == j)
        out.line(format("        on [%d] %s (%s):", d.constraint, d.link.c_str(), d.frame.c_str()) + row(d.wrench) +
                 (d.in_words.empty() ? "" : "  = " + d.in_words));
  }
}

void singularitySection(Report& out, const SolveResult& r, std::size_t width) {
  const SolveResult::Singularity& s = r.singularity;
  out.line("Singularity");
  out.line("  " + statusLine(s));
  if (s.constraints == 0) return;
  spectrumLines(out, s);
  lostLines(out, s);
  if (r.movable_joints.empty()) return;
  out.line("  rank by joint (coupling-matrix rank once the inward sweep has passed the joint)");
  for (std::size_t i = 0; i < r.movable_joints.size(); ++i)
    out.line("    " + pad(r.movable_joints[i], width) + format(" %d", s.rank_by_joint[i]));
}

}  // namespace

std::string resultToText(const SolveResult& r) {
  Report out;
  const std::size_t width = nameWidth(r);
  headerSection(out, r);
  jointSection(out, r, width);
  constraintSection(out, r);
  accelerationSection(out, r, width);
  singularitySection(out, r, width);
  return out.take();
}

}  // namespace vereshchagin::cli
