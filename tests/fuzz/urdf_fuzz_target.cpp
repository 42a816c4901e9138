// Fuzz target: the URDF loader on arbitrary text. A document is either loaded or rejected with a
// ModelError (UrdfError) — anything else (a crash, another exception, a sanitizer report, a leak) is a
// defect. A model that loads is also run through forward kinematics and ABA at rest.

#include <cstddef>
#include <cstdint>
#include <string>

#include "vereshchagin/io/urdf.hpp"
#include "vereshchagin/precompiled.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vereshchagin;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  for (bool physical : {true, false}) {
    UrdfOptions options;
    options.build.require_physical_inertia = physical;
    options.root_joint = physical ? RootJoint::Fixed : RootJoint::FreeFlyer;
    try {
      const Model<double> model = loadUrdfString(xml, options);
      Workspace<double> ws(model);
      const VectorX<double> q = neutralConfiguration(model);
      const VectorX<double> zero = VectorX<double>::Zero(model.nv());
      VectorX<double> qdd(model.nv());
      (void)aba(model, ws, q, zero, zero, Vector3<double>(0, 0, -9.81), qdd);  // may report an indefinite M
    } catch (const ModelError&) {
      // rejected with a message: fine
    }
  }
  return 0;
}
