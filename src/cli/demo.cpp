// `vereshchagin demo` (the KUKA LWR walked into its stretched singularity, then a two-armed torso — a
// tree — with both grippers constrained and one arm walked into a singular pose, then the stretched
// KUKA on a fixed, a planar and a floating base) and
// `vereshchagin spatial` (a worked Plücker-transform example; also the demo of a build without URDF
// support).

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "cli_error.hpp"
#include "commands.hpp"
#include "text_util.hpp"
#include "vereshchagin/precompiled.hpp"  // the solver for double comes from vereshchagin::precompiled
#ifdef VERESHCHAGIN_HAVE_URDF
#include "vereshchagin/io/urdf.hpp"
#endif

namespace vereshchagin::cli {

namespace {

void printRow(const char* label, const VectorX<double>& v) {
  std::string s = format("    %-16s", label);
  for (Eigen::Index i = 0; i < v.size(); ++i) s += format(" % 10.4g", v[i] == 0.0 ? 0.0 : v[i]);
  std::printf("%s\n", s.c_str());
}

#ifdef VERESHCHAGIN_HAVE_URDF
/// robots/<name> relative to the working directory, else in the source tree, else installed.
std::string findRobot(const std::string& name) {
  const std::string candidates[] = {"robots/" + name, std::string(VERESHCHAGIN_SOURCE_ROBOTS) + "/" + name,
                                    std::string(VERESHCHAGIN_INSTALLED_ROBOTS) + "/" + name};
  for (const auto& path : candidates)
    if (std::FILE* f = std::fopen(path.c_str(), "r")) {
      std::fclose(f);
      return path;
    }
  return "robots/" + name;
}

Model<double> loadDemoRobot(const std::string& path, RootJoint base = RootJoint::Fixed) {
  try {
    return loadUrdfFile(path, base);
  } catch (const ModelError& e) {
    throw InputError(e.what());
  }
}

AccelerationConstraint<double> holdStill(LinkIndex link, int first_row, int rows) {
  AccelerationConstraint<double> set;
  set.link = link;
  set.frame = ReferenceFrame::BaseAligned;
  set.kind = AccelerationKind::Spatial;
  set.directions = Matrix6X<double>::Identity(6, 6).middleCols(first_row, rows);
  set.acceleration_energy = VectorX<double>::Zero(rows);
  return set;
}

/// "angular x" for the lost directions of constraint set `set`, "none" when it lost nothing.
std::string lostOnSet(const SingularityReport<double>& report, int set) {
  for (const auto& lost : report.lost_by_set)
    if (lost.constraint == set) return lost.words;
  return "none";
}

// The KUKA LWR holds its tool still (six constraints, b = 0) while the arm is walked from a regular
// pose into the stretched singularity q = 0: the solver reports the rank dropping from 6 to 3 and
// which directions of the task are lost, while q̈, ν and the torques stay finite.
int kukaDemo() {
  const std::string path = findRobot("kuka_lwr.urdf");
  const Model<double> model = loadDemoRobot(path);
  const int n = model.dof();
  const AccelerationConstraints<double> task{holdStill(model.linkIndex("link_7"), 0, 6)};
  HybridDynamics<double, Svd<double>> solver(model, 6);
  const Vector3<double> gravity(0, 0, -9.81);
  VectorX<double> q0(n), qd = VectorX<double>::Zero(n), tau = VectorX<double>::Zero(n);
  q0 << 0.4, 0.9, 0.3, -1.2, 0.5, 0.8, 0.2;

  std::printf("KUKA LWR (%s), %d joints. Task: hold link_7 still, all six directions\n", path.c_str(), n);
  std::printf("(frame base_aligned, b = 0, q_dot = 0, tau = 0: the constraints carry the arm).\n");
  std::printf("The arm is walked from a regular pose q = s * q0 into the stretched singularity q = 0.\n");
  const double steps[] = {1.0, 0.5, 0.1, 1e-2, 1e-3, 1e-5, 0.0};
  for (double s : steps) {
    const VectorX<double> q = s * q0;
    if (!solver.compute(q, qd, tau, gravity, {}, task).ok()) throw std::logic_error("the solver rejected the demo task");
    const SingularityReport<double> report = singularityReport(solver, task);
    std::printf("\n  s = %-6g rank %d of 6, %s, condition number %.3g\n", s, report.rank,
                couplingStatusName(report.status), report.condition_number);
    std::printf("    lost directions: %s\n", lostOnSet(report, 0).c_str());
    printRow("nu", solver.constraintForces());
    printRow("tau_constraint", solver.tauConstraint());
    printRow("qdd", solver.jointAccelerations());
    printRow("unmet", solver.unmet());
  }
  std::printf("\nAt q = 0 the arm is a vertical line: the tool cannot move along it, nor sideways in the\n"
              "plane of joints 2/4/6, nor turn about the horizontal axis those joints share. Those rows\n"
              "are dropped (never enforced with huge torques); the rest are met exactly.\n"
              "(Condition number: largest / smallest kept singular value of the unit-scaled coupling matrix.)\n");
  return 0;
}

// The two-armed torso (a tree: the waist carries both arms) with a constraint set on each gripper:
// the left one keeps its orientation, the right one holds its position. The left arm is walked into a
// pose where its waist, shoulder, upper-arm and wrist axes all lie in the chest's y-z plane (shoulder
// at -90 deg, wrist axis turned parallel to the shoulder axis): the report names the left gripper's set
// and the one direction it lost, turning about x, while the right gripper's set keeps all its rows.
int torsoDemo() {
  const std::string path = findRobot("torso_two_arms.urdf");
  const Model<double> model = loadDemoRobot(path);
  const int n = model.dof();
  const AccelerationConstraints<double> task{holdStill(model.linkIndex("left_tool0"), 3, 3),
                                             holdStill(model.linkIndex("right_tool0"), 0, 3)};
  HybridDynamics<double, Svd<double>> solver(model, 6);
  const Vector3<double> gravity(0, 0, -9.81);
  const double pi = 3.14159265358979323846;
  // Joints: waist, left shoulder, upper arm, forearm (prismatic), wrist, then the right arm's four.
  // The upper-arm joint sits behind a 0.1 rad roll and turns about x, so at atan2(0.8, 0.6) - 0.1 it
  // has turned the wrist axis onto the shoulder axis (0, 0.6, 0.8).
  VectorX<double> singular(n), regular(n), qd = VectorX<double>::Zero(n), tau = VectorX<double>::Zero(n);
  singular << 0.0, -pi / 2, std::atan2(0.8, 0.6) - 0.1, 0.05, 0.4, -0.3, 0.4, 0.08, -0.2;
  regular << 0.0, 0.3, -0.4, 0.1, 0.3, -0.3, 0.4, 0.08, -0.2;

  std::printf("\n\nTwo-armed torso (%s), a tree of %d joints: waist, then two 4-joint arms.\n", path.c_str(), n);
  std::printf("Task: two constraint sets, one on each branch tip (frame base_aligned, b = 0, q_dot = 0, tau = 0):\n");
  std::printf("  [0] left_tool0   keep the gripper's orientation (angular x, y, z)\n");
  std::printf("  [1] right_tool0  hold the gripper in place (linear x, y, z)\n");
  std::printf("The left arm is walked from a regular pose (s = 1) into a singular one (s = 0); the rest stays.\n");
  const double steps[] = {1.0, 0.1, 1e-3, 1e-5, 0.0};
  for (double s : steps) {
    const VectorX<double> q = singular + s * (regular - singular);
    if (!solver.compute(q, qd, tau, gravity, {}, task).ok()) throw std::logic_error("the solver rejected the demo task");
    const SingularityReport<double> report = singularityReport(solver, task);
    std::printf("\n  s = %-6g rank %d of 6, %s, condition number %.3g\n", s, report.rank,
                couplingStatusName(report.status), report.condition_number);
    for (int k = 0; k < 2; ++k)
      std::printf("    [%d] %-12s lost: %s\n", k, model.linkName(task[k].link).c_str(), lostOnSet(report, k).c_str());
    std::printf("    max |nu| %.4g, max |tau_constraint| %.4g, max |unmet| %.3g\n",
                solver.constraintForces().cwiseAbs().maxCoeff(), solver.tauConstraint().cwiseAbs().maxCoeff(),
                solver.unmet().cwiseAbs().maxCoeff());
  }
  std::printf("\nNear s = 0 turning the left gripper about x is still enforced, at a cost in nu growing like 1/s.\n"
              "At s = 0 the waist, left shoulder, upper-arm and wrist axes all lie in the chest's y-z plane and\n"
              "no joint can turn the gripper about x: that row of set [0] is dropped (not enforced; at rest it is\n"
              "met anyway, see unmet), its other two rows and all of set [1] are enforced. The report names the\n"
              "set (by its link) and the lost direction in the set's frame.\n");
  return 0;
}

// The stretched KUKA (q = 0, six constraints on link_7) on a fixed, a planar and a floating base
// (model/root_joint.hpp): the base's own freedoms give back the directions the arm alone has lost.
int baseDemo() {
  const std::string path = findRobot("kuka_lwr.urdf");
  std::printf("\n\nThe stretched KUKA LWR (q = 0, arm vertical) holding link_7 still in all six directions,\n"
              "on three bases: what each base gives back of what the arm alone has lost.\n");
  const Vector3<double> gravity(0, 0, -9.81);
  const char* why[] = {
      "the arm alone: along itself (linear z), across the plane its joints 2/4/6 swing in (linear y), and\n"
      "    turning about x",
      "the base slides in x and y and turns about z: sideways (linear y) comes back; along the vertical arm\n"
      "    (linear z) and turning about x still need a motion no joint has",
      "a free-flying base can move the whole robot in every direction: nothing is lost"};
  int k = 0;
  for (RootJoint base : {RootJoint::Fixed, RootJoint::Planar, RootJoint::FreeFlyer}) {
    const Model<double> model = loadDemoRobot(path, base);
    const AccelerationConstraints<double> task{holdStill(model.linkIndex("link_7"), 0, 6)};
    HybridDynamics<double, Svd<double>> solver(model, 6);
    const VectorX<double> q = neutralConfiguration(model);
    const VectorX<double> zero = VectorX<double>::Zero(model.nv());
    if (!solver.compute(q, zero, zero, gravity, {}, task).ok()) throw std::logic_error("the solver rejected the demo task");
    const SingularityReport<double> report = singularityReport(solver, task);
    std::printf("\n  %-8s base: %d DoF (nq = %d), rank %d of 6, %s\n", rootJointName(base), model.nv(), model.nq(),
                report.rank, couplingStatusName(report.status));
    std::printf("    lost directions: %s\n", lostOnSet(report, 0).c_str());
    std::printf("    (%s)\n", why[k++]);
    std::printf("    max |nu| %.4g, max |qdd| %.4g, max |unmet| %.3g\n", solver.constraintForces().cwiseAbs().maxCoeff(),
                solver.jointAccelerations().cwiseAbs().maxCoeff(), solver.unmet().cwiseAbs().maxCoeff());
  }
  std::printf("\nThe diagnostics say where the lost directions went: the workspace singularity of the arm is\n"
              "a singularity of the arm on its base, and a mobile base removes the part of it that it can move.\n");
  return 0;
}
#endif

}  // namespace

int spatialCommand() {
  const double pi = 3.14159265358979323846;
  const Transform<double> x_ab(rotationZ(pi / 2), Vector3<double>(1.0, 0.0, 0.5));
  const Motion<double> twist_b(Vector3<double>(0.2, 0.0, 0.0), Vector3<double>(0.0, 0.0, 1.0));
  const Force<double> wrench_b(Vector3<double>(0.0, 10.0, 0.0), Vector3<double>(0.0, 0.0, 2.0));
  std::printf("Frame B is frame A rotated 90 deg about z, origin (1, 0, 0.5) in A.\n");
  printRow("twist in B", twist_b.toVector());
  printRow("twist in A", (x_ab * twist_b).toVector());
  printRow("wrench in B", wrench_b.toVector());
  printRow("wrench in A", (x_ab * wrench_b).toVector());
  std::printf("    power: %.6f W in B, %.6f W in A\n", dot(twist_b, wrench_b), dot(x_ab * twist_b, x_ab * wrench_b));
  return 0;
}

int demoCommand() {
  std::printf("vereshchagin %s demo\n\n", VERESHCHAGIN_VERSION_STRING);
#ifdef VERESHCHAGIN_HAVE_URDF
  int status = kukaDemo();
  if (status == 0) status = torsoDemo();
  return status != 0 ? status : baseDemo();
#else
  std::printf("(built without URDF support: showing the spatial algebra instead)\n");
  return spatialCommand();
#endif
}

}  // namespace vereshchagin::cli
