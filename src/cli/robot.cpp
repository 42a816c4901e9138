// Loading the robot for `solve` and `info`.

#include "robot.hpp"

#include "cli_error.hpp"
#include "vereshchagin/io/urdf.hpp"

namespace vereshchagin::cli {

namespace {

/// Points command-line users at the opt-out for non-physical inertias.
std::string withInertiaHint(const std::string& message) {
  return message.find("not physical") == std::string::npos ? message
                                                            : message + " (command line: --allow-nonphysical-inertia)";
}

}  // namespace

Model<double> loadRobot(const std::string& path, bool allow_nonphysical_inertia, RootJoint base) {
  try {
    UrdfOptions options;
    options.root_joint = base;
    options.build.require_physical_inertia = !allow_nonphysical_inertia;
    return loadUrdfFile(path, options);
  } catch (const UrdfError& e) {
    throw InputError(withInertiaHint(e.what()));  // "<path>: ..."
  } catch (const ModelError& e) {
    throw InputError(withInertiaHint(path + ": " + e.what()));
  }
}

}  // namespace vereshchagin::cli
