#pragma once
// Products that pair motion with force: the power pairing v·f and the dual cross product v ×* f.

#include "vereshchagin/spatial/force.hpp"
#include "vereshchagin/spatial/motion.hpp"

namespace vereshchagin {

/// The power (or work rate) of force f on motion v, both in the same frame: vᵀf.
template <typename Scalar>
Scalar dot(const Motion<Scalar>& v, const Force<Scalar>& f) {
  return v.linear().dot(f.linear()) + v.angular().dot(f.angular());
}
template <typename Scalar>
Scalar dot(const Force<Scalar>& f, const Motion<Scalar>& v) {
  return dot(v, f);
}

/// The force cross product v ×* f (Featherstone's crf(v) f = −crm(v)ᵀ f): the rate of change of
/// f when it is carried along by a frame moving with velocity v.
template <typename Scalar>
Force<Scalar> crossDual(const Motion<Scalar>& v, const Force<Scalar>& f) {
  return Force<Scalar>(v.angular().cross(f.linear()),
                       v.angular().cross(f.angular()) + v.linear().cross(f.linear()));
}

/// 6×6 matrix of m ↦ v × m, in [linear; angular] order.
template <typename Scalar>
Matrix6<Scalar> motionCrossMatrix(const Motion<Scalar>& v) {
  Matrix6<Scalar> x = Matrix6<Scalar>::Zero();
  x.template topLeftCorner<3, 3>() = skew(v.angular());
  x.template topRightCorner<3, 3>() = skew(v.linear());
  x.template bottomRightCorner<3, 3>() = skew(v.angular());
  return x;
}

/// 6×6 matrix of f ↦ v ×* f, in [linear; angular] order; equals −motionCrossMatrix(v)ᵀ.
template <typename Scalar>
Matrix6<Scalar> forceCrossMatrix(const Motion<Scalar>& v) {
  Matrix6<Scalar> x = Matrix6<Scalar>::Zero();
  x.template topLeftCorner<3, 3>() = skew(v.angular());
  x.template bottomLeftCorner<3, 3>() = skew(v.linear());
  x.template bottomRightCorner<3, 3>() = skew(v.angular());
  return x;
}

}  // namespace vereshchagin
