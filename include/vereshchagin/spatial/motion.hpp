#pragma once
// Motion vectors: twists and spatial accelerations, [linear; angular] = [v; ω] at every 6-vector
// boundary. The linear part is the velocity of the body point at the reference point of the frame
// the vector is written in (Plücker coordinates), not the velocity of some other point.

#include "vereshchagin/spatial/spatial_vector.hpp"

namespace vereshchagin {

template <typename Scalar>
class Motion : public SpatialVector<Motion<Scalar>, Scalar> {
  using Base = SpatialVector<Motion<Scalar>, Scalar>;

 public:
  /// Zero motion.
  Motion() = default;
  Motion(const Vector3<Scalar>& linear, const Vector3<Scalar>& angular) : Base(linear, angular) {}

  /// The motion cross product this × m (Featherstone's crm(this) m): the rate of change of m
  /// when it is carried along by a frame moving with this velocity.
  Motion cross(const Motion& m) const {
    return Motion(this->angular().cross(m.linear()) + this->linear().cross(m.angular()),
                  this->angular().cross(m.angular()));
  }

  template <typename NewScalar>
  Motion<NewScalar> cast() const {
    return Motion<NewScalar>(this->linear().template cast<NewScalar>(), this->angular().template cast<NewScalar>());
  }
};

}  // namespace vereshchagin
