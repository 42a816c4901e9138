#pragma once
// The configuration manifold: q has nq entries (quaternions for free-flyers and spherical joints), a
// velocity nv (model/model.hpp). integrate moves q along a constant velocity for a time dt, exactly:
// a free-flyer along the screw of its body twist (the exponential of SE(3)), a spherical joint about
// its body angular velocity (SO(3)); every other coordinate adds v dt. difference is its inverse:
// integrate(q0, difference(q0, q1), 1) = q1. Quaternions come out of unit norm.
//
// The Status overloads write into a caller's vector and allocate nothing; the value overloads
// allocate and throw std::invalid_argument with describe(status). Both check q as every algorithm
// does (nq finite entries, quaternions of unit norm within kQuaternionNormTolerance).

#include <cmath>
#include <random>
#include <stdexcept>

#include "vereshchagin/algorithms/kinematics.hpp"

namespace vereshchagin {

namespace detail {

// The small-angle branches below are chosen by testing θ² (s² in quaternionLog), and sqrt is never
// taken of 0: for Scalar = AutoDiffScalar its derivative there is 0·∞ = NaN. In double, θ² < 1e-8 ⟺
// sqrt(θ²) < 1e-4 and s² < 1e-16 ⟺ sqrt(s²) < 1e-8 hold exactly (each literal is the smallest double
// whose rounded square root reaches the threshold), and each branch does the arithmetic it did when θ
// was tested, so double results are unchanged bit for bit. if/else rather than `c ? a : b`: under
// AutoDiff the two sides are different expression types.

/// The quaternion (w, x, y, z) of a rotation by the vector φ (angle |φ| about φ / |φ|).
template <typename Scalar>
Eigen::Matrix<Scalar, 4, 1> quaternionExp(const Vector3<Scalar>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Scalar t2 = phi.squaredNorm();
  Scalar w, half_sinc;  // cos(θ/2) and sin(θ/2)/θ
  if (t2 < Scalar(1e-8)) {
    // θ < 1e-4: sin(θ/2)/θ by its Taylor series (relative error below 1e-16). θ = 0 apart, without
    // sqrt: the series in θ², exactly 1 and 0.5 in double as below; the θ² terms give both AutoDiff
    // derivatives (zero) of φ's size, which quaternionProduct needs.
    if (t2 == Scalar(0)) {
      w = Scalar(1) - t2 / Scalar(8);
      half_sinc = Scalar(0.5) - t2 / Scalar(48);
    } else {
      const Scalar theta = sqrt(t2);
      w = cos(theta / 2);
      half_sinc = Scalar(0.5) - theta * theta / Scalar(48);
    }
  } else {
    const Scalar theta = sqrt(t2);
    w = cos(theta / 2);
    half_sinc = sin(theta / 2) / theta;
  }
  Eigen::Matrix<Scalar, 4, 1> q;
  q << w, half_sinc * phi;
  return q;
}

/// The rotation vector φ of the unit quaternion (w, x, y, z), |φ| ≤ π (the shorter way round).
template <typename Scalar>
Vector3<Scalar> quaternionLog(Eigen::Matrix<Scalar, 4, 1> q) {
  using std::atan2;
  using std::sqrt;
  if (q[0] < Scalar(0)) q = -q;
  const Vector3<Scalar> xyz = q.template tail<3>();
  const Scalar s2 = xyz.squaredNorm();
  // θ / sin(θ/2), with s = sin(θ/2) = |xyz|; → 2 (1 + θ²/24) near 0, here 2 / cos(θ/2) for s < 1e-8.
  Scalar scale;
  if (s2 < Scalar(1e-16)) {
    scale = Scalar(2) / q[0];
  } else {
    const Scalar s = sqrt(s2);
    const Scalar theta = 2 * atan2(s, q[0]);
    scale = theta / s;
  }
  return scale * xyz;
}

/// Hamilton product of quaternions (w, x, y, z).
template <typename Scalar>
Eigen::Matrix<Scalar, 4, 1> quaternionProduct(const Eigen::Matrix<Scalar, 4, 1>& a, const Eigen::Matrix<Scalar, 4, 1>& b) {
  Eigen::Matrix<Scalar, 4, 1> r;
  r << a[0] * b[0] - a.template tail<3>().dot(b.template tail<3>()),
      a[0] * b.template tail<3>() + b[0] * a.template tail<3>() + a.template tail<3>().cross(b.template tail<3>());
  return r;
}

// In the series, 1/6 and 1/12 are written Scalar(1.0 / 6) rather than Scalar(1) / Scalar(6) (the same
// double): under AutoDiff a quotient of two constants is an expression with an empty derivative vector,
// which cannot be added to one with derivatives (Eigen asserts aLhs.rows() == aRhs.rows()).

/// V(φ) = 1 + (1 − cos θ)/θ² [φ]× + (θ − sin θ)/θ³ [φ]×²: the exponential of the twist (ρ, φ) is
/// (exp[φ]×, V(φ) ρ). 1 − cos θ is formed as 2 sin²(θ/2): as a difference it loses all but θ²/ε of
/// its digits, and [φ]× is only of size θ, so V would err by up to ε/θ (2.4e-13 measured just above
/// θ = 1e-4 in double, all of the term in float). θ − sin θ cancels as well, but [φ]×² is of size θ²:
/// its error stays ε.
template <typename Scalar>
Matrix3<Scalar> se3LeftJacobian(const Vector3<Scalar>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Scalar t2 = phi.squaredNorm();
  Scalar a, b;
  if (t2 < Scalar(1e-8)) {  // θ < 1e-4
    a = Scalar(0.5) - t2 / Scalar(24);
    b = Scalar(1.0 / 6) - t2 / Scalar(120);
  } else {
    const Scalar t = sqrt(t2);
    const Scalar half_sinc = sin(t / 2) / t;
    a = Scalar(2) * half_sinc * half_sinc;
    b = (t - sin(t)) / (t2 * t);
  }
  const Matrix3<Scalar> k = skew(phi);
  return Matrix3<Scalar>::Identity() + a * k + b * k * k;
}

/// V(φ)⁻¹ = 1 − ½[φ]× + (1 − (θ/2) cot(θ/2))/θ² [φ]×².
template <typename Scalar>
Matrix3<Scalar> se3LeftJacobianInverse(const Vector3<Scalar>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Scalar t2 = phi.squaredNorm();
  Scalar c;
  if (t2 < Scalar(1e-8)) {  // θ < 1e-4
    c = Scalar(1.0 / 12) + t2 / Scalar(720);
  } else {
    const Scalar t = sqrt(t2);
    c = (Scalar(1) - (t / 2) * cos(t / 2) / sin(t / 2)) / t2;
  }
  const Matrix3<Scalar> k = skew(phi);
  return Matrix3<Scalar>::Identity() - Scalar(0.5) * k + c * k * k;
}

template <typename Scalar>
void throwIfFailed(const Status& s, const char* function) {
  if (!s.ok()) throw std::invalid_argument(std::string(function) + ": " + describe(s));
}

}  // namespace detail

/// q_out = q ⊕ v dt (q and q_out nq, v nv); q_out may not alias q. Allocates nothing.
template <typename Scalar>
Status integrate(const Model<Scalar>& model, const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                 const Scalar& dt, VectorRef<Scalar> q_out) {
  Status s = detail::checkConfigurationVector(model, q);
  if (s.ok()) s = detail::checkJointVector(v, model.nv(), InputError::VelocitySize, InputError::NonFiniteVelocity);
  if (s.ok() && !detail::isFiniteScalar(dt)) s = Status::failure(InputError::NonFiniteTimeStep);
  if (s.ok()) s = detail::checkOutputSize(q_out.size(), 1, model.nq(), 1);
  if (!s.ok()) return s;
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const int k = model.configurationIndexOfBody(i);
    switch (model.bodyPlacement(i)) {
      case BodyPlacement::OneDof: q_out[k] = q[k] + v[i] * dt; break;
      case BodyPlacement::FreeFlyer: {
        const Eigen::Matrix<Scalar, 4, 1> quat = q.template segment<4>(k + 3);
        const Vector3<Scalar> rho = v.template segment<3>(i.value()) * dt;
        const Vector3<Scalar> phi = v.template segment<3>(i.value() + 3) * dt;
        const Matrix3<Scalar> r = rotationFromQuaternion(quat[0], quat[1], quat[2], quat[3]);
        q_out.template segment<3>(k) = q.template segment<3>(k) + r * (detail::se3LeftJacobian(phi) * rho);
        q_out.template segment<4>(k + 3) = detail::quaternionProduct(quat, detail::quaternionExp(phi)).normalized();
        break;
      }
      case BodyPlacement::Spherical: {
        const Eigen::Matrix<Scalar, 4, 1> quat = q.template segment<4>(k);
        const Vector3<Scalar> phi = v.template segment<3>(i.value()) * dt;
        q_out.template segment<4>(k) = detail::quaternionProduct(quat, detail::quaternionExp(phi)).normalized();
        break;
      }
      case BodyPlacement::SameAsParent: break;
    }
  }
  if (!detail::allEntriesFinite(q_out)) return Status::failure(InputError::NonFiniteResult);
  return s;
}

/// v = q1 ⊖ q0 (nv): the constant velocity that integrate carries from q0 to q1 in unit time (the
/// shorter rotation for quaternions). Allocates nothing.
template <typename Scalar>
Status difference(const Model<Scalar>& model, const ConstVectorRef<Scalar>& q0, const ConstVectorRef<Scalar>& q1,
                  VectorRef<Scalar> v) {
  Status s = detail::checkConfigurationVector(model, q0);
  if (s.ok()) s = detail::checkConfigurationVector(model, q1);
  if (s.ok()) s = detail::checkOutputSize(v.size(), 1, model.nv(), 1);
  if (!s.ok()) return s;
  auto unit = [](const Eigen::Matrix<Scalar, 4, 1>& quat) { return Eigen::Matrix<Scalar, 4, 1>(quat.normalized()); };
  auto conjugate = [](Eigen::Matrix<Scalar, 4, 1> quat) {
    quat.template tail<3>() = -quat.template tail<3>();
    return quat;
  };
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const int k = model.configurationIndexOfBody(i);
    switch (model.bodyPlacement(i)) {
      case BodyPlacement::OneDof: v[i] = q1[k] - q0[k]; break;
      case BodyPlacement::FreeFlyer: {
        const Eigen::Matrix<Scalar, 4, 1> a = unit(q0.template segment<4>(k + 3)), b = unit(q1.template segment<4>(k + 3));
        const Vector3<Scalar> phi = detail::quaternionLog(detail::quaternionProduct(conjugate(a), b));
        const Matrix3<Scalar> r0 = rotationFromQuaternion(a[0], a[1], a[2], a[3]);
        const Vector3<Scalar> p = r0.transpose() * (q1.template segment<3>(k) - q0.template segment<3>(k));
        v.template segment<3>(i.value()) = detail::se3LeftJacobianInverse(phi) * p;
        v.template segment<3>(i.value() + 3) = phi;
        break;
      }
      case BodyPlacement::Spherical: {
        const Eigen::Matrix<Scalar, 4, 1> a = unit(q0.template segment<4>(k)), b = unit(q1.template segment<4>(k));
        v.template segment<3>(i.value()) = detail::quaternionLog(detail::quaternionProduct(conjugate(a), b));
        break;
      }
      case BodyPlacement::SameAsParent: break;
    }
  }
  if (!detail::allEntriesFinite(v)) return Status::failure(InputError::NonFiniteResult);
  return s;
}

/// integrate, returning q ⊕ v dt; throws std::invalid_argument naming the wrong argument.
template <typename Scalar>
VectorX<Scalar> integrate(const Model<Scalar>& model, const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                          const Scalar& dt) {
  VectorX<Scalar> out(model.nq());
  detail::throwIfFailed<Scalar>(integrate(model, q, v, dt, out), "integrate");
  return out;
}

/// difference, returning q1 ⊖ q0; throws std::invalid_argument naming the wrong argument.
template <typename Scalar>
VectorX<Scalar> difference(const Model<Scalar>& model, const ConstVectorRef<Scalar>& q0, const ConstVectorRef<Scalar>& q1) {
  VectorX<Scalar> v(model.nv());
  detail::throwIfFailed<Scalar>(difference(model, q0, q1, v), "difference");
  return v;
}

/// q = 0 with every quaternion the identity (1, 0, 0, 0): the configuration the model was described in.
template <typename Scalar>
VectorX<Scalar> neutralConfiguration(const Model<Scalar>& model) {
  VectorX<Scalar> q = VectorX<Scalar>::Zero(model.nq());
  for (BodyIndex i(0); i < model.dof(); ++i)
    if (model.quaternionIndexOfBody(i) >= 0) q[model.quaternionIndexOfBody(i)] = Scalar(1);
  return q;
}

/// A random configuration: one-DoF coordinates uniform within their limits where both are finite,
/// else in [−π, π] (rotations) or [−1, 1] (translations, and a free-flyer's or planar joint's
/// position); quaternions uniform on the unit sphere.
template <typename Scalar, typename Generator>
VectorX<Scalar> randomConfiguration(const Model<Scalar>& model, Generator& rng) {
  using std::isfinite;
  const Scalar pi = Scalar(3.14159265358979323846);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  VectorX<Scalar> q = neutralConfiguration(model);
  auto random_quaternion = [&](int at) {
    Eigen::Matrix<Scalar, 4, 1> quat;
    do {
      for (int c = 0; c < 4; ++c) quat[c] = Scalar(normal(rng));
    } while (!(quat.norm() > Scalar(1e-3)));
    q.template segment<4>(at) = quat.normalized();
  };
  for (BodyIndex i(0); i < model.dof(); ++i) {
    const int k = model.configurationIndexOfBody(i);
    switch (model.bodyPlacement(i)) {
      case BodyPlacement::OneDof: {
        const JointDescription<Scalar>& j = model.joint(model.jointOfBody(i));
        const bool rotation = !isPrismaticKind(model.bodyJointKind(i));
        const Scalar lo = j.limits.lower, hi = j.limits.upper;
        const bool limited = j.type != JointType::Planar && isfinite(lo) && isfinite(hi) && lo < hi;
        // Halved before they are combined: hi − lo overflows for limits such as ±1e308.
        const Scalar half = limited ? hi / 2 - lo / 2 : (rotation ? pi : Scalar(1));
        const Scalar mid = limited ? lo / 2 + hi / 2 : Scalar(0);
        q[k] = mid + half * Scalar(unit(rng));
        break;
      }
      case BodyPlacement::FreeFlyer:
        for (int c = 0; c < 3; ++c) q[k + c] = Scalar(unit(rng));
        random_quaternion(k + 3);
        break;
      case BodyPlacement::Spherical: random_quaternion(k); break;
      case BodyPlacement::SameAsParent: break;
    }
  }
  return q;
}

}  // namespace vereshchagin
