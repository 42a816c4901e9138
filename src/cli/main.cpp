// The `vereshchagin` command-line program.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "vereshchagin/vereshchagin.hpp"
#ifdef VERESHCHAGIN_HAVE_URDF
#include "vereshchagin/io/urdf.hpp"
#endif

namespace {

using namespace vereshchagin;

const char* const kAxisNames[6] = {"linear x", "linear y", "linear z", "angular x", "angular y", "angular z"};

// The lost subspace in words when coordinate axes span it ("linear y, linear z, angular x"),
// otherwise its basis vectors.
std::string describeLost(const MatrixX<double>& lost) {
  if (lost.cols() == 0) return "none";
  std::string words;
  int aligned = 0;
  for (int k = 0; k < lost.rows() && k < 6; ++k) {
    if (lost.row(k).norm() > 1.0 - 1e-6) {  // e_k lies in the subspace
      words += (aligned++ ? ", " : "") + std::string(kAxisNames[k]);
    }
  }
  if (aligned == lost.cols()) return words;
  std::string vectors;
  char buf[64];
  for (int j = 0; j < lost.cols(); ++j) {
    vectors += j ? " " : "";
    vectors += "[";
    for (int k = 0; k < lost.rows(); ++k) {
      std::snprintf(buf, sizeof buf, "%s%.3f", k ? " " : "", lost(k, j));
      vectors += buf;
    }
    vectors += "]";
  }
  return vectors;
}

void printRow(const char* label, const VectorX<double>& v) {
  std::printf("    %-16s", label);
  for (int i = 0; i < v.size(); ++i) std::printf(" % 10.4g", v[i]);
  std::printf("\n");
}

int spatialDemo() {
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

#ifdef VERESHCHAGIN_HAVE_URDF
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
  const Model<double> model = loadUrdfFile(path);
  const int n = model.dof();
  const int tool = model.linkIndex("link_7");
  AccelerationConstraints<double> task(1);
  task[0].link = tool;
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
    solver.compute(q, qd, tau, gravity, {}, task);
    const Svd<double>& p = solver.policy();
    const VectorX<double>& lambda = p.scaledEigenvalues();
    const double kept_min = p.rank() > 0 ? lambda[p.rank() - 1] : 0.0;
    std::printf("\n  s = %-6g rank %d of 6, %s, condition number %.3g\n", s, p.rank(),
                couplingStatusName(p.status()), kept_min > 0 ? std::sqrt(lambda[0] / kept_min) : 0.0);
    std::printf("    lost directions: %s\n", describeLost(MatrixX<double>(p.lostDirections())).c_str());
    printRow("nu", solver.constraintForces());
    printRow("tau_constraint", solver.tauConstraint());
    printRow("qdd", solver.jointAccelerations());
    printRow("unmet", solver.unmet());
  }
  std::printf("\nAt q = 0 the arm is a vertical line: the tool cannot move along it, nor sideways in the\n"
              "plane of joints 2/4/6, nor turn about the horizontal axis those joints share. Those rows\n"
              "are dropped (never enforced with huge torques); the rest are met exactly.\n");
  return 0;
}
#endif

int demo() {
  std::printf("vereshchagin %s demo\n\n", VERESHCHAGIN_VERSION_STRING);
#ifdef VERESHCHAGIN_HAVE_URDF
  try {
    return solverDemo();
  } catch (const ModelError& e) {
    std::fprintf(stderr, "vereshchagin demo: %s\n", e.what());
    return 2;
  }
#else
  std::printf("(built without URDF support: showing the spatial algebra instead)\n");
  return spatialDemo();
#endif
}

int usage(std::FILE* out) {
  std::fprintf(out,
               "usage: vereshchagin demo        walk the KUKA LWR into a singularity and show the detection\n"
               "       vereshchagin spatial     a worked Plücker-transform example\n"
               "       vereshchagin --version   print the version\n"
               "       vereshchagin --help      print this help\n");
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "demo") == 0) return demo();
  if (argc == 2 && std::strcmp(argv[1], "spatial") == 0) return spatialDemo();
  if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("vereshchagin %s\n", VERESHCHAGIN_VERSION_STRING);
    return 0;
  }
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) return usage(stdout);
  if (argc >= 2) std::fprintf(stderr, "vereshchagin: unknown command '%s'\n", argv[1]);
  return usage(stderr);
}
