#pragma once
// A link as described by the user or a URDF file: a named frame that may carry inertia.

#include <string>

#include "vereshchagin/spatial/rigid_body_inertia.hpp"

namespace vereshchagin {

template <typename Scalar>
struct LinkDescription {
  std::string name;
  /// Inertia in the link frame. The zero inertia (a URDF link without <inertial>) is a massless frame.
  RigidBodyInertia<Scalar> inertia;
};

template <typename Scalar>
bool isMassless(const RigidBodyInertia<Scalar>& inertia) {
  return inertia.mass() == Scalar(0) && inertia.inertiaAboutCom().isZero(Scalar(0));
}

}  // namespace vereshchagin
