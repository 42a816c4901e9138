#pragma once
// Reproducible random test data for every test suite.
//
// All numbers are drawn in double from std::mt19937 (whose output sequence the C++ standard fixes
// exactly) with our own uniform and normal maps (the standard distributions are implementation
// defined), so a given seed gives the same data on every compiler. Suites that test several scalar
// types draw in double and cast, so the float and the double variant of a test see the same numbers.

#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace vereshchagin::test {

class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}

  /// Uniform in [lo, hi).
  double uniform(double lo = -1.0, double hi = 1.0) {
    const double u = static_cast<double>(engine_()) / 4294967296.0;  // engine_() < 2^32
    return lo + (hi - lo) * u;
  }

  /// Standard normal (Box–Muller).
  double normal() {
    const double kTwoPi = 6.283185307179586476925286766559;
    const double u1 = 1.0 - uniform(0.0, 1.0);  // in (0, 1]
    const double u2 = uniform(0.0, 1.0);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }

  /// Fixed-size matrix with entries uniform in [lo, hi).
  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix(double lo = -1.0, double hi = 1.0) {
    Eigen::Matrix<double, Rows, Cols> m;
    fill(m, lo, hi);
    return m;
  }
  /// Dynamic-size matrix with entries uniform in [lo, hi).
  Eigen::MatrixXd matrix(Eigen::Index rows, Eigen::Index cols, double lo = -1.0, double hi = 1.0) {
    Eigen::MatrixXd m(rows, cols);
    fill(m, lo, hi);
    return m;
  }
  Eigen::Vector3d vector3(double lo = -1.0, double hi = 1.0) { return matrix<3, 1>(lo, hi); }

  /// Uniformly distributed direction.
  Eigen::Vector3d unitVector() {
    Eigen::Vector3d v;
    do {
      v << normal(), normal(), normal();
    } while (v.norm() < 1e-6);
    return v.normalized();
  }

  /// Unit quaternion (w, x, y, z), uniformly distributed on the 3-sphere.
  Eigen::Vector4d unitQuaternion() {
    Eigen::Vector4d q;
    do {
      q << normal(), normal(), normal(), normal();
    } while (q.norm() < 1e-6);
    return q.normalized();
  }

  /// Rotation matrix, uniformly distributed on SO(3). Built with Rodrigues' formula from a uniform
  /// unit quaternion, without any code of the library under test.
  Eigen::Matrix3d rotation() {
    const Eigen::Vector4d q = unitQuaternion();
    const double w = q(0);
    const Eigen::Vector3d u = q.tail<3>();
    Eigen::Matrix3d ux;
    ux << 0.0, -u.z(), u.y(), u.z(), 0.0, -u.x(), -u.y(), u.x(), 0.0;
    // R = (w² − uᵀu) 1 + 2 u uᵀ + 2 w [u]×
    return (w * w - u.squaredNorm()) * Eigen::Matrix3d::Identity() + 2.0 * u * u.transpose() + 2.0 * w * ux;
  }

  /// Symmetric positive-definite n×n matrix with eigenvalues uniform in [min_eigenvalue, max_eigenvalue].
  Eigen::MatrixXd symmetricPositiveDefinite(Eigen::Index n, double min_eigenvalue = 0.1,
                                            double max_eigenvalue = 10.0) {
    Eigen::MatrixXd q = matrix(n, n);
    // Orthonormalise by Gram–Schmidt (a random matrix is full rank with probability 1).
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index k = 0; k < j; ++k) q.col(j) -= q.col(k).dot(q.col(j)) * q.col(k);
      q.col(j).normalize();
    }
    Eigen::VectorXd d(n);
    for (Eigen::Index i = 0; i < n; ++i) d(i) = uniform(min_eigenvalue, max_eigenvalue);
    Eigen::MatrixXd s = q * d.asDiagonal() * q.transpose();
    return 0.5 * (s + s.transpose());
  }

  std::mt19937& engine() { return engine_; }

 private:
  template <typename Derived>
  void fill(Eigen::MatrixBase<Derived>& m, double lo, double hi) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) = uniform(lo, hi);
  }

  std::mt19937 engine_;
};

}  // namespace vereshchagin::test
