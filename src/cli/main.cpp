// The `vereshchagin` command-line program.

#include <cstdio>
#include <cstring>
#include <iostream>

#include <Eigen/Core>

#include "vereshchagin/vereshchagin.hpp"

namespace {

using namespace vereshchagin;

void printVector(const char* label, const Vector6<double>& v) {
  std::printf("  %-34s [% .4f % .4f % .4f | % .4f % .4f % .4f]\n", label, v(0), v(1), v(2), v(3), v(4), v(5));
}

// Until the solver lands, the demo shows the spatial algebra every algorithm stands on: one Plücker
// transform applied to a twist and to a wrench, and the power they exchange, which no change of
// frame may alter.
int demo() {
  const double pi = 3.14159265358979323846;
  // Frame B: rotated 90° about z of A, origin at (1, 0, 0.5) in A.
  const Transform<double> x_ab(rotationZ(pi / 2), Vector3<double>(1.0, 0.0, 0.5));
  const Motion<double> twist_b(Vector3<double>(0.2, 0.0, 0.0), Vector3<double>(0.0, 0.0, 1.0));
  const Force<double> wrench_b(Vector3<double>(0.0, 10.0, 0.0), Vector3<double>(0.0, 0.0, 2.0));
  const Motion<double> twist_a = x_ab * twist_b;
  const Force<double> wrench_a = x_ab * wrench_b;

  std::printf("vereshchagin %s: spatial algebra demo ([linear | angular], SI units)\n\n", VERESHCHAGIN_VERSION_STRING);
  std::printf("Frame B is frame A rotated 90 deg about z, with its origin at (1, 0, 0.5) in A.\n");
  printVector("twist in B  (v at B's origin; w)", twist_b.toVector());
  printVector("same twist in A  (v at A's origin)", twist_a.toVector());
  printVector("wrench in B (f; moment about B)", wrench_b.toVector());
  printVector("same wrench in A (moment about A)", wrench_a.toVector());
  std::printf("  power in B: %.6f W, power in A: %.6f W (a change of frame does not change power)\n",
              dot(twist_b, wrench_b), dot(twist_a, wrench_a));
  const Motion<double> back = x_ab.applyInverse(twist_a);
  std::printf("  round trip A->B error: %.2e\n", (back.toVector() - twist_b.toVector()).norm());
  return 0;
}

int usage(std::FILE* out) {
  std::fprintf(out,
               "usage: vereshchagin demo        run the demo\n"
               "       vereshchagin --version   print the version\n"
               "       vereshchagin --help      print this help\n");
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "demo") == 0) return demo();
  if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("vereshchagin %s\n", VERESHCHAGIN_VERSION_STRING);
    return 0;
  }
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) return usage(stdout);
  if (argc >= 2) std::fprintf(stderr, "vereshchagin: unknown command '%s'\n", argv[1]);
  return usage(stderr);
}
