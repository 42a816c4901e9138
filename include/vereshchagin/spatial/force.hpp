#pragma once
// Force vectors: wrenches and momenta, [linear; angular] = [f; n] at every 6-vector boundary.
// The angular part is the moment about the reference point of the frame it is written in.

#include "vereshchagin/spatial/spatial_vector.hpp"

namespace vereshchagin {

template <typename Scalar>
class Force : public SpatialVector<Force<Scalar>, Scalar> {
  using Base = SpatialVector<Force<Scalar>, Scalar>;

 public:
  /// Zero force.
  Force() = default;
  Force(const Vector3<Scalar>& linear, const Vector3<Scalar>& angular) : Base(linear, angular) {}

  template <typename NewScalar>
  Force<NewScalar> cast() const {
    return Force<NewScalar>(this->linear().template cast<NewScalar>(), this->angular().template cast<NewScalar>());
  }
};

}  // namespace vereshchagin
