// Uses the installed headers: one transform applied to a twist, checked against its inverse.
#include <cstdio>

#include <vereshchagin/vereshchagin.hpp>

int main() {
  using namespace vereshchagin;
  const Transform<double> x_ab(rotationZ(0.3), Vector3<double>(1.0, 2.0, 3.0));
  const Motion<double> v_b(Vector3<double>(1.0, 0.0, 0.0), Vector3<double>(0.0, 1.0, 0.0));
  const double error = (x_ab.applyInverse(x_ab * v_b).toVector() - v_b.toVector()).norm();
  std::printf("consumer: vereshchagin %s, round-trip error %.1e\n", VERESHCHAGIN_VERSION_STRING, error);
  return error < 1e-12 ? 0 : 1;
}
