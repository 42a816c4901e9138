#pragma once
// Random spatial quantities for tests, on top of support/random.hpp. Drawn in double and cast to
// Scalar, so every scalar type sees the same data for the same seed.

#include "support/random.hpp"
#include "vereshchagin/spatial/spatial.hpp"

namespace vereshchagin::test {

template <typename Scalar>
Motion<Scalar> randomMotion(Random& rng, double scale = 1.0) {
  const Eigen::Vector3d linear = rng.vector3(-scale, scale);
  const Eigen::Vector3d angular = rng.vector3(-scale, scale);
  return Motion<Scalar>(linear.cast<Scalar>(), angular.cast<Scalar>());
}

template <typename Scalar>
Force<Scalar> randomForce(Random& rng, double scale = 1.0) {
  const Eigen::Vector3d linear = rng.vector3(-scale, scale);
  const Eigen::Vector3d angular = rng.vector3(-scale, scale);
  return Force<Scalar>(linear.cast<Scalar>(), angular.cast<Scalar>());
}

/// A uniformly random rotation and a translation with entries in [−max_translation, max_translation].
template <typename Scalar>
Transform<Scalar> randomTransform(Random& rng, double max_translation = 1.0) {
  const Eigen::Matrix3d r = rng.rotation();
  const Eigen::Vector3d p = rng.vector3(-max_translation, max_translation);
  return Transform<Scalar>(r.cast<Scalar>(), p.cast<Scalar>());
}

/// A physically valid rigid body: mass in [min_mass, max_mass], centre of mass in [−max_com, max_com]³,
/// rotational inertia R diag(...) Rᵀ of a real mass distribution. Its principal moments are
/// (s2 + s3, s1 + s3, s1 + s2) for second moments s_i > 0, so they satisfy the triangle inequality
/// strictly.
template <typename Scalar>
RigidBodyInertia<Scalar> randomRigidBodyInertia(Random& rng, double min_mass = 0.5, double max_mass = 5.0,
                                                double max_com = 0.5) {
  const double mass = rng.uniform(min_mass, max_mass);
  const Eigen::Vector3d com = rng.vector3(-max_com, max_com);
  const Eigen::Vector3d s = mass * rng.vector3(0.005, 0.1);  // ∫ x_i² dm
  const Eigen::Vector3d moments(s(1) + s(2), s(0) + s(2), s(0) + s(1));
  const Eigen::Matrix3d r = rng.rotation();
  Eigen::Matrix3d inertia = r * moments.asDiagonal() * r.transpose();
  inertia = 0.5 * (inertia + inertia.transpose()).eval();
  return RigidBodyInertia<Scalar>(Scalar(mass), com.cast<Scalar>(), inertia.cast<Scalar>());
}

/// A general symmetric positive-definite 6×6 articulated-body inertia (not of rigid-body form).
template <typename Scalar>
ArticulatedBodyInertia<Scalar> randomArticulatedBodyInertia(Random& rng, double min_eigenvalue = 0.05,
                                                            double max_eigenvalue = 5.0) {
  const Eigen::MatrixXd m = rng.symmetricPositiveDefinite(6, min_eigenvalue, max_eigenvalue);
  return ArticulatedBodyInertia<Scalar>(Matrix6<Scalar>(m.cast<Scalar>()));
}

}  // namespace vereshchagin::test
