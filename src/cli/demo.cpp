// `vereshchagin demo` (the KUKA LWR walked into its stretched singularity) and `vereshchagin spatial`
// (a worked Plücker-transform example; also the demo of a build without URDF support).

#include <cstdio>
#include <string>

#include "cli_error.hpp"
#include "commands.hpp"
#include "text_util.hpp"
#include "vereshchagin/vereshchagin.hpp"
#ifdef VERESHCHAGIN_HAVE_URDF
#include "lost_words.hpp"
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

// The KUKA LWR holds its tool still (six constraints, b = 0) while the arm is walked from a regular
// pose into the stretched singularity q = 0: the solver reports the rank dropping from 6 to 3 and
// which directions of the task are lost, while q̈, ν and the torques stay finite.
int solverDemo() {
  const std::string path = findRobot("kuka_lwr.urdf");
  const Model<double> model = [&]() {
    try {
      return loadUrdfFile(path);
    } catch (const ModelError& e) {
      throw InputError(e.what());
    }
  }();
  const int n = model.dof();
  AccelerationConstraints<double> task(1);
  task[0].link = model.linkIndex("link_7");
  task[0].frame = Frame::LinkBaseAligned;
  task[0].kind = AccelerationKind::Spatial;
  task[0].directions = Matrix6X<double>::Identity(6, 6);
  task[0].acceleration_energy = VectorX<double>::Zero(6);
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
    if (solver.compute(q, qd, tau, gravity, {}, task) != SolveStatus::Success)
      throw std::logic_error("the solver rejected the demo task");
    const SingularityReport<double> report = singularityReport(solver, task);
    std::printf("\n  s = %-6g rank %d of 6, %s, condition number %.3g\n", s, report.rank,
                couplingStatusName(report.status), report.condition_number);
    std::printf("    lost directions: %s\n", report.rank == 6 ? "none" : basisInWords(lostWrenchBasis(report, 0)).c_str());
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
  return solverDemo();
#else
  std::printf("(built without URDF support: showing the spatial algebra instead)\n");
  return spatialCommand();
#endif
}

}  // namespace vereshchagin::cli
