// `vereshchagin info ROBOT.urdf`: what the loader made of a URDF file.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli_error.hpp"
#include "commands.hpp"
#include "robot.hpp"
#include "text_util.hpp"
#include "vereshchagin/model/model.hpp"

namespace vereshchagin::cli {

namespace {

std::string limit(double x) { return std::isfinite(x) ? format("%.6g", x) : "-"; }

/// Lines without trailing blanks.
class Listing {
 public:
  void line(std::string s = std::string()) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    out_ += s + "\n";
  }
  const std::string& text() const { return out_; }

 private:
  std::string out_;
};

std::string axisText(const Model<double>& model, JointIndex j) {
  const JointDescription<double>& jd = model.joint(j);
  if (!isMovable(jd.type) || jd.type == JointType::Floating || jd.type == JointType::Spherical) return "-";
  const Vector3<double>& a = jd.axis;
  return format("[%.4g %.4g %.4g]", a[0] == 0.0 ? 0.0 : a[0], a[1] == 0.0 ? 0.0 : a[1], a[2] == 0.0 ? 0.0 : a[2]);
}

void summary(Listing& out, const Model<double>& model, const std::string& urdf_path) {
  std::string tips;
  for (LinkIndex l : model.tipLinks()) tips += (tips.empty() ? "" : ", ") + model.linkName(l);
  double moving = 0.0;
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    if (model.bodyOfLink(l) != kRootBody) moving += model.linkInertia(l).mass();
  out.line("robot        " + urdf_path);
  out.line("root link    " + model.rootLinkName());
  out.line("tip links    " + tips);
  out.line(format("DoF          %d", model.dof()));
  if (model.hasMultiDofJoints())
    out.line(format("nq, nv       %d, %d (q has quaternions or multi-DoF joints; qd, qdd and tau have nv)", model.nq(),
                    model.nv()));
  out.line(format("total mass   %.6g kg (moving: %.6g kg)", model.totalMass(), moving));
  out.line();
}

void linkTable(Listing& out, const Model<double>& model) {
  std::size_t link_width = 4, joint_width = 5;
  for (LinkIndex l(0); l < model.linkCount(); ++l) link_width = std::max(link_width, model.linkName(l).size());
  for (JointIndex j(0); j < model.jointCount(); ++j) joint_width = std::max(joint_width, model.joint(j).name.size());
  out.line(format("links (%d, model order; 'body' is the moving body a link belongs to: the link whose joint moves it)",
                  model.linkCount()));
  out.line("  " + pad("link", link_width + 2) + format("%12s  ", "mass [kg]") + pad("parent joint", joint_width + 4) + "body");
  for (LinkIndex l(0); l < model.linkCount(); ++l) {
    const JointIndex parent_joint = model.jointOfLink(l);
    const BodyIndex body = model.bodyOfLink(l);
    const std::string body_text =
        body == kRootBody ? std::string("root (fixed)") : format("%d ", body.value()) + model.linkName(model.linkOfBody(body));
    out.line("  " + pad(model.linkName(l), link_width + 2) + format("%12.6g  ", model.linkInertia(l).mass()) +
             pad(parent_joint.isValid() ? model.joint(parent_joint).name : "-", joint_width + 4) + body_text);
  }
  out.line();
}

/// The joint's place in q (and in q̇ after a slash when the two differ), "-" for a fixed joint.
std::string coordinateText(const Model<double>& model, JointIndex j) {
  const JointDescription<double>& jd = model.joint(j);
  if (!isMovable(jd.type)) return "-";
  if (!model.hasMultiDofJoints()) return format("%d", model.bodyOfJoint(j).value());
  return format("%d/%d", model.configurationIndexOfJoint(j), model.bodyOfJoint(j).value());
}

void jointTable(Listing& out, const Model<double>& model) {
  std::size_t q_width = 2, joint_width = 5, relation_width = 15, axis_width = 4;
  for (JointIndex j(0); j < model.jointCount(); ++j) {
    const JointDescription<double>& jd = model.joint(j);
    q_width = std::max(q_width, coordinateText(model, j).size());
    joint_width = std::max(joint_width, jd.name.size());
    relation_width = std::max(relation_width, jd.parent.size() + jd.child.size() + 4);
    axis_width = std::max(axis_width, axisText(model, j).size());
  }
  out.line(format("joints (%d, model order; q = position in q, qd, tau and every joint array", model.jointCount()) +
           std::string(model.hasMultiDofJoints() ? "; q/v = where the joint's entries start in q and in qd, qdd, tau)"
                                                 : ")"));
  out.line("  " + pad("q", q_width + 2) + pad("joint", joint_width + 2) + pad("type", 12) +
           pad("parent -> child", relation_width + 2) + pad("axis", axis_width + 2) +
           format("%11s %11s %11s %11s", "lower", "upper", "velocity", "effort"));
  for (JointIndex j(0); j < model.jointCount(); ++j) {
    const JointDescription<double>& jd = model.joint(j);
    std::string limits;
    if (isMovable(jd.type))
      limits = format("%11s %11s %11s %11s", limit(jd.limits.lower).c_str(), limit(jd.limits.upper).c_str(),
                      limit(jd.limits.velocity).c_str(), limit(jd.limits.effort).c_str());
    out.line("  " + pad(coordinateText(model, j), q_width + 2) + pad(jd.name, joint_width + 2) +
             pad(jointTypeName(jd.type), 12) + pad(jd.parent + " -> " + jd.child, relation_width + 2) +
             pad(axisText(model, j), axis_width + 2) + limits);
  }
}

}  // namespace

int infoCommand(const std::string& urdf_path, bool allow_nonphysical_inertia, RootJoint base) {
  const Model<double> model = loadRobot(urdf_path, allow_nonphysical_inertia, base);
  Listing out;
  summary(out, model, urdf_path);
  linkTable(out, model);
  jointTable(out, model);
  std::fwrite(out.text().data(), 1, out.text().size(), stdout);
  return outputStatus();
}

}  // namespace vereshchagin::cli
