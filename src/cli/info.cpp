// `vereshchagin info ROBOT.urdf`: what the loader made of a URDF file.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "robot.hpp"
#include "text_util.hpp"
#include "vereshchagin/model/model.hpp"

namespace vereshchagin::cli {

namespace {

std::string limit(double x) { return std::isfinite(x) ? format("%.6g", x) : "-"; }

}  // namespace

int infoCommand(const std::string& urdf_path, bool allow_nonphysical_inertia) {
  const Model<double> model = loadRobot(urdf_path, allow_nonphysical_inertia);

  std::string tips;
  for (int l : model.tipLinks()) tips += (tips.empty() ? "" : ", ") + model.linkName(l);
  std::size_t link_width = 4, joint_width = 5;
  for (int l = 0; l < model.linkCount(); ++l) link_width = std::max(link_width, model.linkName(l).size());
  for (int j = 0; j < model.jointCount(); ++j) joint_width = std::max(joint_width, model.joint(j).name.size());
  std::size_t relation_width = 15, axis_width = 4;
  auto axisText = [&model](const JointDescription<double>& jd) -> std::string {
    if (!isMovable(jd.type)) return "-";
    const Vector3<double>& a = model.jointAxis(model.bodyOfJoint(jd.name));
    return format("[%.4g %.4g %.4g]", a[0] == 0.0 ? 0.0 : a[0], a[1] == 0.0 ? 0.0 : a[1], a[2] == 0.0 ? 0.0 : a[2]);
  };
  for (int j = 0; j < model.jointCount(); ++j) {
    const JointDescription<double>& jd = model.joint(j);
    relation_width = std::max(relation_width, jd.parent.size() + jd.child.size() + 4);
    axis_width = std::max(axis_width, axisText(jd).size());
  }
  link_width += 2;
  joint_width += 2;
  relation_width += 2;
  axis_width += 2;

  std::string out;
  auto line = [&out](std::string s = std::string()) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    out += s + "\n";
  };
  line("robot        " + urdf_path);
  line("root link    " + model.rootLinkName());
  line("tip links    " + tips);
  line(format("DoF          %d", model.dof()));
  line(format("total mass   %.6g kg (moving: %.6g kg)", model.totalMass(), [&]() {
         double moving = 0.0;
         for (int l = 0; l < model.linkCount(); ++l)
           if (model.linkBody(l) != kRootBody) moving += model.linkInertia(l).mass();
         return moving;
       }()));
  line();

  line(format("links (%d, model order; 'body' is the moving body a link belongs to: the link whose joint moves it)",
              model.linkCount()));
  line("  " + pad("link", link_width) + format("%12s  ", "mass [kg]") + pad("parent joint", joint_width + 2) + "body");
  for (int l = 0; l < model.linkCount(); ++l) {
    const int parent_joint = model.parentJointOfLink(l);
    const int body = model.linkBody(l);
    const std::string body_text =
        body == kRootBody ? std::string("root (fixed)") : format("%d ", body) + model.linkName(model.bodyLink(body));
    line("  " + pad(model.linkName(l), link_width) + format("%12.6g  ", model.linkInertia(l).mass()) +
         pad(parent_joint < 0 ? "-" : model.joint(parent_joint).name, joint_width + 2) + body_text);
  }
  line();

  line(format("joints (%d, model order; q = position in q, qd, tau and every joint array)", model.jointCount()));
  line("  q   " + pad("joint", joint_width) + pad("type", 12) + pad("parent -> child", relation_width) + pad("axis", axis_width) +
       format("%11s %11s %11s %11s", "lower", "upper", "velocity", "effort"));
  for (int j = 0; j < model.jointCount(); ++j) {
    const JointDescription<double>& jd = model.joint(j);
    std::string q = "-", limits;
    if (isMovable(jd.type)) {
      q = format("%d", model.bodyOfJoint(jd.name));
      limits = format("%11s %11s %11s %11s", limit(jd.limits.lower).c_str(), limit(jd.limits.upper).c_str(),
                      limit(jd.limits.velocity).c_str(), limit(jd.limits.effort).c_str());
    }
    line("  " + pad(q, 4) + pad(jd.name, joint_width) + pad(jointTypeName(jd.type), 12) +
         pad(jd.parent + " -> " + jd.child, relation_width) + pad(axisText(jd), axis_width) + limits);
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace vereshchagin::cli
