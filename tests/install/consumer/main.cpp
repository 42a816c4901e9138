// Uses the installed headers: one transform applied to a twist, checked against its inverse. With
// the URDF component (CONSUMER_WITH_URDF) it also loads a one-joint URDF through vereshchagin::urdf.
#include <cmath>
#include <cstdio>

#include <vereshchagin/vereshchagin.hpp>
#ifdef CONSUMER_WITH_URDF
#include <vereshchagin/io/urdf.hpp>
#endif

int main() {
  using namespace vereshchagin;
  const Transform<double> x_ab(rotationZ(0.3), Vector3<double>(1.0, 2.0, 3.0));
  const Motion<double> v_b(Vector3<double>(1.0, 0.0, 0.0), Vector3<double>(0.0, 1.0, 0.0));
  const double error = (x_ab.applyInverse(x_ab * v_b).toVector() - v_b.toVector()).norm();
  std::printf("consumer: vereshchagin %s, round-trip error %.1e\n", VERESHCHAGIN_VERSION_STRING, error);
  if (!(error < 1e-12)) return 1;

#ifdef CONSUMER_WITH_URDF
  const char* xml = R"(<robot name="pendulum">
    <link name="base"/>
    <link name="arm">
      <inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    </link>
    <joint name="hinge" type="continuous">
      <parent link="base"/><child link="arm"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/>
    </joint>
  </robot>)";
  const Model<double> model = loadUrdfString(xml);  // an unexpected UrdfError ends the program (non-zero)
  Workspace<double> ws(model);
  const VectorX<double> q = VectorX<double>::Zero(1);
  const Status status = forwardKinematics(model, ws, q);
  if (!status.ok()) {
    std::printf("consumer: forwardKinematics failed: %s\n", describe(status).c_str());
    return 1;
  }
  const double height = linkPose(model, ws, model.linkIndex("arm")).translation().z();
  std::printf("consumer: URDF joint '%s', %d dof, arm at z = %.3f\n", model.jointNames()[0].c_str(), model.dof(), height);
  if (model.dof() != 1 || !(std::abs(height - 1.0) < 1e-12)) return 1;
  try {
    loadUrdfString("<robot name=\"broken\">");
    std::printf("consumer: a broken URDF was accepted\n");
    return 1;
  } catch (const UrdfError& e) {
    std::printf("consumer: expected error: %s\n", e.what());
  }
#endif
  return 0;
}
