#pragma once
// Random robots for tests and benchmarks: chains and trees of any size with general joint axes,
// general joint origins, physical inertias, a mix of joint types and optional rotor inertias.
//
// Deterministic: the same options and seed give the same model on every platform and compiler.
// All numbers come from std::mt19937 (whose output sequence the C++ standard fixes) through our own
// uniform map (the standard distributions are implementation defined), are drawn in double and then
// cast to Scalar, so Model<float> and Model<double> made from one seed describe the same robot.
//
//     RandomModelOptions options;
//     options.links = 12;
//     options.tree = true;
//     const Model<double> model = randomModel<double>(options, 42);
//
// Naming: the root is "link_0" (fixed to the world); link k ≥ 1 is "link_<k>", attached to its parent
// by "joint_<k>". Optional massless tool frames are "tool_<k>", attached by fixed joints
// "tool_joint_<k>" to tip links. Every link_<k> has a mass, so no movable joint ever moves no mass.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "vereshchagin/model/model_builder.hpp"

namespace vereshchagin {

struct RandomModelOptions {
  /// Number of links below the root (link_1 ... link_<links>); ≥ 0.
  int links = 7;
  /// false: a chain (the parent of link k is link k − 1). true: a tree (the parent of link k is drawn
  /// uniformly from link_0 ... link_<k−1>).
  bool tree = false;
  /// Probability that a joint is prismatic.
  double prismatic_fraction = 0.2;
  /// Probability that a joint is fixed (its link is merged into the parent body).
  double fixed_fraction = 0.1;
  /// Probability that a rotational joint is continuous rather than revolute.
  double continuous_fraction = 0.3;
  /// Probability that a movable joint gets a rotor inertia drawn from [min_rotor_inertia, max_rotor_inertia].
  double rotor_inertia_fraction = 0.0;
  double min_rotor_inertia = 0.01;  ///< kg m² (rotational) or kg (prismatic)
  double max_rotor_inertia = 0.2;
  /// Number of massless tool frames, each attached by a fixed joint to a tip link drawn at random
  /// (tips as they are before the tools are added).
  int tool_frames = 0;
  /// Link masses are drawn from [min_mass, max_mass] kg.
  double min_mass = 0.5;
  double max_mass = 5.0;
  /// Joint origins: a uniformly random rotation and a translation in a uniformly random direction
  /// with length in [min_offset, max_offset] m.
  double min_offset = 0.1;
  double max_offset = 0.5;
  /// Centre-of-mass offsets have components in [−max_com_offset, max_com_offset] m.
  double max_com_offset = 0.2;
  /// Joint axes: uniformly random unit vectors (true) or the z axis of the joint frame (false).
  bool random_axes = true;
  /// Give the root link (which the dynamics ignore) a mass too.
  bool massive_root = true;
};

namespace detail {

/// Seeded uniform draws with a platform-independent sequence (see the file comment).
class RandomDraws {
 public:
  explicit RandomDraws(std::uint32_t seed) : engine_(seed) {}

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_()) / 4294967296.0;  // engine_() < 2^32
    return lo + (hi - lo) * u;
  }
  /// Uniform in {0, ..., n − 1} (n ≥ 1).
  int index(int n) {
    const int k = static_cast<int>(uniform(0.0, static_cast<double>(n)));
    return k < n ? k : n - 1;
  }
  bool chance(double probability) { return uniform(0.0, 1.0) < probability; }

  /// Uniformly distributed direction (rejection sampling in the unit ball).
  Eigen::Vector3d unitVector() {
    for (;;) {
      const Eigen::Vector3d v(uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0));
      const double n = v.norm();
      if (n > 1e-3 && n <= 1.0) return v / n;
    }
  }
  /// Uniformly distributed rotation (a uniform unit quaternion, by rejection in the unit 4-ball).
  Eigen::Matrix3d rotation() {
    for (;;) {
      const Eigen::Vector4d q(uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0));
      const double n = q.norm();
      if (n > 1e-3 && n <= 1.0) return rotationFromQuaternion(q(0) / n, q(1) / n, q(2) / n, q(3) / n);
    }
  }
  /// A physical rigid body: mass in [min_mass, max_mass], a random centre of mass, and principal
  /// moments (s2 + s3, s1 + s3, s1 + s2) from second moments s_i = ∫ x_i² dm > 0 (so the triangle
  /// inequality holds strictly) about random principal axes.
  RigidBodyInertia<double> rigidBody(double min_mass, double max_mass, double max_com_offset) {
    const double mass = uniform(min_mass, max_mass);
    const Eigen::Vector3d com(uniform(-max_com_offset, max_com_offset), uniform(-max_com_offset, max_com_offset),
                              uniform(-max_com_offset, max_com_offset));
    const Eigen::Vector3d s(mass * uniform(0.002, 0.05), mass * uniform(0.002, 0.05), mass * uniform(0.002, 0.05));
    const Eigen::Vector3d moments(s(1) + s(2), s(0) + s(2), s(0) + s(1));
    const Eigen::Matrix3d r = rotation();
    const Eigen::Matrix3d inertia = r * moments.asDiagonal() * r.transpose();
    return RigidBodyInertia<double>(mass, com, Eigen::Matrix3d(0.5 * (inertia + inertia.transpose())));
  }

 private:
  std::mt19937 engine_;
};

inline void checkRandomModelOptions(const RandomModelOptions& o) {
  auto fraction = [](double f) { return f >= 0.0 && f <= 1.0; };
  if (o.links < 0) throw ModelError("randomModel: links must be non-negative");
  if (o.tool_frames < 0) throw ModelError("randomModel: tool_frames must be non-negative");
  if (!fraction(o.prismatic_fraction) || !fraction(o.fixed_fraction) ||
      !(o.prismatic_fraction + o.fixed_fraction <= 1.0) || !fraction(o.continuous_fraction) ||
      !fraction(o.rotor_inertia_fraction))
    throw ModelError("randomModel: fractions must lie in [0, 1] and prismatic_fraction + fixed_fraction <= 1");
  if (!(o.min_mass > 0.0 && o.min_mass <= o.max_mass)) throw ModelError("randomModel: need 0 < min_mass <= max_mass");
  if (!(o.min_offset >= 0.0 && o.min_offset <= o.max_offset))
    throw ModelError("randomModel: need 0 <= min_offset <= max_offset");
  if (!(o.min_rotor_inertia >= 0.0 && o.min_rotor_inertia <= o.max_rotor_inertia))
    throw ModelError("randomModel: need 0 <= min_rotor_inertia <= max_rotor_inertia");
  if (!(o.max_com_offset >= 0.0)) throw ModelError("randomModel: max_com_offset must be non-negative");
}

template <typename Scalar>
Transform<Scalar> castTransform(const Eigen::Matrix3d& r, const Eigen::Vector3d& p) {
  return Transform<Scalar>(r.cast<Scalar>(), p.cast<Scalar>());
}

}  // namespace detail

/// A random robot drawn from `seed` (see the file comment for the guarantees and the naming).
/// Throws ModelError for inconsistent options.
template <typename Scalar>
Model<Scalar> randomModel(const RandomModelOptions& options, std::uint32_t seed) {
  detail::checkRandomModelOptions(options);
  detail::RandomDraws draw(seed);
  ModelBuilder<Scalar> builder;
  auto linkName = [](int k) { return "link_" + std::to_string(k); };

  const RigidBodyInertia<double> root_inertia =
      options.massive_root ? draw.rigidBody(options.min_mass, options.max_mass, options.max_com_offset)
                           : RigidBodyInertia<double>();
  builder.addLink(linkName(0), root_inertia.cast<Scalar>());

  std::vector<int> child_count(static_cast<std::size_t>(options.links) + 1, 0);
  for (int k = 1; k <= options.links; ++k) {
    const int parent = options.tree ? draw.index(k) : k - 1;
    ++child_count[static_cast<std::size_t>(parent)];

    JointDescription<Scalar> joint;
    joint.name = "joint_" + std::to_string(k);
    joint.parent = linkName(parent);
    joint.child = linkName(k);
    const double u = draw.uniform(0.0, 1.0);
    if (u < options.fixed_fraction) {
      joint.type = JointType::Fixed;
    } else if (u < options.fixed_fraction + options.prismatic_fraction) {
      joint.type = JointType::Prismatic;
      joint.limits.lower = Scalar(-0.5);
      joint.limits.upper = Scalar(0.5);
    } else if (draw.chance(options.continuous_fraction)) {
      joint.type = JointType::Continuous;
    } else {
      joint.type = JointType::Revolute;
      joint.limits.lower = Scalar(-3.14159265358979323846);
      joint.limits.upper = Scalar(3.14159265358979323846);
    }
    const Eigen::Matrix3d r = draw.rotation();
    const Eigen::Vector3d p = draw.uniform(options.min_offset, options.max_offset) * draw.unitVector();
    joint.origin = detail::castTransform<Scalar>(r, p);
    const Eigen::Vector3d axis = options.random_axes ? draw.unitVector() : Eigen::Vector3d::UnitZ();
    joint.axis = axis.cast<Scalar>();
    if (isMovable(joint.type) && draw.chance(options.rotor_inertia_fraction))
      joint.rotor_inertia = Scalar(draw.uniform(options.min_rotor_inertia, options.max_rotor_inertia));

    builder.addLink(linkName(k), draw.rigidBody(options.min_mass, options.max_mass, options.max_com_offset)
                                     .cast<Scalar>());
    builder.addJoint(joint);
  }

  std::vector<int> tips;
  for (int k = 0; k <= options.links; ++k)
    if (child_count[static_cast<std::size_t>(k)] == 0) tips.push_back(k);
  for (int t = 1; t <= options.tool_frames; ++t) {
    const int tip = tips[static_cast<std::size_t>(draw.index(static_cast<int>(tips.size())))];
    const std::string tool = "tool_" + std::to_string(t);
    const Eigen::Matrix3d r = draw.rotation();
    const Eigen::Vector3d p = draw.uniform(options.min_offset, options.max_offset) * draw.unitVector();
    builder.addLink(tool);
    builder.addJoint("tool_joint_" + std::to_string(t), JointType::Fixed, linkName(tip), tool,
                     detail::castTransform<Scalar>(r, p));
  }
  return builder.build();
}

/// A joint-space vector (dimension dof) with entries uniform in [−scale, scale), from `seed`
/// (same platform-independent sequence as randomModel). Throws std::invalid_argument for dof < 0 or a
/// scale that is negative or not finite.
template <typename Scalar>
VectorX<Scalar> randomJointVector(int dof, std::uint32_t seed, double scale = 1.0) {
  if (dof < 0) throw std::invalid_argument("randomJointVector: dof must not be negative, got " + std::to_string(dof));
  if (!(scale >= 0.0 && scale <= std::numeric_limits<double>::max()))
    throw std::invalid_argument("randomJointVector: scale must be finite and not negative");
  detail::RandomDraws draw(seed);
  VectorX<Scalar> v(dof);
  for (int i = 0; i < dof; ++i) v[i] = Scalar(draw.uniform(-scale, scale));
  return v;
}

}  // namespace vereshchagin
