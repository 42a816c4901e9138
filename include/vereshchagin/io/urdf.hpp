#pragma once
// URDF loading (component vereshchagin::urdf, compiled in src/io/urdf.cpp; link vereshchagin::urdf).
// This header does not include urdfdom: only the loader's translation unit sees the parser.
//
//   vereshchagin::UrdfOptions options;
//   options.rotor_inertia = {{"joint_a1", 3.19}, {"joint_a2", 3.05}};
//   const vereshchagin::Model<double> model = vereshchagin::loadUrdfFile("robots/kuka_lwr.urdf", options);
//
// How URDF maps onto the model (frames, inertias, fixed joints, joint order, what is ignored or
// rejected, error messages): docs/model.md.

#include <map>
#include <string>

#include "vereshchagin/model/model.hpp"
#include "vereshchagin/model/model_builder.hpp"
#include "vereshchagin/model/model_error.hpp"
#include "vereshchagin/model/root_joint.hpp"

namespace vereshchagin {

/// Thrown by the URDF loader. what() is "<source>: <message>", where <source> is the file path given
/// to loadUrdfFile or "<string>" for loadUrdfString, and <message> names the offending link or joint
/// whenever there is one.
class UrdfError : public ModelError {
 public:
  UrdfError(const std::string& source, const std::string& message)
      : ModelError(source + ": " + message), source_(source), message_(message) {}
  /// The file path, or "<string>".
  const std::string& source() const { return source_; }
  /// The message without the source prefix.
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::string message_;
};

struct UrdfOptions {
  /// Passed to ModelBuilder::build (e.g. require_physical_inertia = false for KDL's LWR numbers).
  BuildOptions build;
  /// Rotor (armature) inertia by movable joint name [kg m² for revolute/continuous, kg for prismatic].
  /// URDF has no field for it. A name that is not a joint of the file, or that names a fixed joint,
  /// is an error naming that joint.
  std::map<std::string, double> rotor_inertia;
  /// The joint between the world and the URDF's root link (model/root_joint.hpp): fixed by default.
  RootJoint root_joint = RootJoint::Fixed;
};

/// Loads a URDF file. Throws UrdfError ("<path>: ...") when the file cannot be read, is not valid
/// URDF, uses an unsupported feature (mimic joints, a floating joint below the root link) or fails
/// model validation.
Model<double> loadUrdfFile(const std::string& path, const UrdfOptions& options = UrdfOptions());

/// loadUrdfFile with the root joint chosen: loadUrdfFile(path, RootJoint::FreeFlyer).
inline Model<double> loadUrdfFile(const std::string& path, RootJoint root, UrdfOptions options = UrdfOptions()) {
  options.root_joint = root;
  return loadUrdfFile(path, options);
}

/// Loads a URDF document held in memory. Errors as loadUrdfFile, with the source "<string>".
Model<double> loadUrdfString(const std::string& xml, const UrdfOptions& options = UrdfOptions());

}  // namespace vereshchagin
