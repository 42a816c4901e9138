#pragma once
// Loading the robot for the commands (robot.cpp).

#include <string>

#include "vereshchagin/model/model.hpp"
#include "vereshchagin/model/root_joint.hpp"

namespace vereshchagin::cli {

/// Loads a URDF file; every failure is an InputError whose message starts with the file's path.
Model<double> loadRobot(const std::string& path, bool allow_nonphysical_inertia, RootJoint base = RootJoint::Fixed);

}  // namespace vereshchagin::cli
