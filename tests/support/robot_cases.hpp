#pragma once
// The random robots the algorithm and solver tests run on: a name (so that test names and ctest entries
// stay readable), the generator's options and a seed. Each test program keeps its own table of cases.

#include <cstdint>
#include <ostream>
#include <string>

#include "vereshchagin/model/model_builder.hpp"
#include "vereshchagin/model/random_model.hpp"

namespace vereshchagin::test {

struct RobotCase {
  std::string name;
  RandomModelOptions options;
  std::uint32_t seed;
};

/// gtest prints the case by name.
inline void PrintTo(const RobotCase& c, std::ostream* os) { *os << c.name; }

/// A case with the options the tables vary; 15 % of the joints fixed in every case.
inline RobotCase robotCase(const std::string& name, int links, bool tree, std::uint32_t seed,
                           double prismatic_fraction, double rotor_inertia_fraction, int tool_frames) {
  RandomModelOptions o;
  o.links = links;
  o.tree = tree;
  o.prismatic_fraction = prismatic_fraction;
  o.fixed_fraction = 0.15;
  o.rotor_inertia_fraction = rotor_inertia_fraction;
  o.tool_frames = tool_frames;
  return RobotCase{name, o, seed};
}

/// A random tree (or chain): 20 % prismatic joints, `fixed_fraction` fixed, rotor inertias on
/// `rotor_fraction` of the joints, a tool frame. With multi_dof, joint_2 becomes spherical and joint_4
/// planar (about its random axis), without rotor inertia: the floating-base tests' robots.
inline Model<double> randomMultiDofTree(int links, std::uint32_t seed, double rotor_fraction, bool multi_dof,
                                                  bool tree = true, double fixed_fraction = 0.15) {
  RandomModelOptions o;
  o.links = links;
  o.tree = tree;
  o.prismatic_fraction = 0.2;
  o.fixed_fraction = fixed_fraction;
  o.rotor_inertia_fraction = rotor_fraction;
  o.tool_frames = 1;
  const Model<double> model = randomModel<double>(o, seed);
  if (!multi_dof) return model;
  ModelBuilder<double> b;
  for (const auto& l : model.linkDescriptions()) b.addLink(l);
  for (auto j : model.jointDescriptions()) {
    if (j.name == "joint_2") j.type = JointType::Spherical;
    if (j.name == "joint_4") j.type = JointType::Planar;
    if (j.name == "joint_2" || j.name == "joint_4") j.rotor_inertia = 0.0;
    b.addJoint(j);
  }
  return b.build();
}

}  // namespace vereshchagin::test
