#pragma once
// The random robots the algorithm and solver tests run on: a name (so that test names and ctest entries
// stay readable), the generator's options and a seed. Each test program keeps its own table of cases.

#include <cstdint>
#include <ostream>
#include <string>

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

}  // namespace vereshchagin::test
