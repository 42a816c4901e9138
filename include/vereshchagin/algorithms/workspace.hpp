#pragma once
// Per-call results and scratch space of the classical algorithms (Pinocchio's Model/Data split):
// sized once from a model, then reused by every call without allocating. One workspace per thread.

#include <vector>

#include "vereshchagin/model/model.hpp"
#include "vereshchagin/spatial/articulated_body_inertia.hpp"

namespace vereshchagin {

namespace detail {
template <typename Scalar>
struct ConstVectorRefOf {
  using type = Eigen::Ref<const VectorX<Scalar>>;
};
}  // namespace detail

/// Read-only joint-space vector argument: accepts VectorX, Maps and contiguous blocks without copying.
/// (Written through a nested type so that Scalar is deduced from the model, never from the vector.)
template <typename Scalar>
using ConstVectorRef = typename detail::ConstVectorRefOf<Scalar>::type;

template <typename Scalar>
struct Workspace {
  explicit Workspace(const Model<Scalar>& model)
      : dof(model.dof()),
        x_parent(dof), x_base(dof), v(dof), a(dof), c(dof), f(dof), f_ext(dof),
        inertia_composite(dof), inertia_articulated(dof), bias_articulated(dof), u_force(dof),
        d(VectorX<Scalar>::Zero(dof)), u(VectorX<Scalar>::Zero(dof)) {}

  int dof;
  // Written by forwardKinematics (and by every algorithm that needs them):
  std::vector<Transform<Scalar>> x_parent;  ///< pose of body i in its parent body's frame at q
  std::vector<Transform<Scalar>> x_base;    ///< pose of body i in the root frame at q
  std::vector<Motion<Scalar>> v;            ///< body velocity, body coordinates
  std::vector<Motion<Scalar>> a;            ///< true body acceleration (no gravity), body coordinates
  std::vector<Motion<Scalar>> c;            ///< velocity-product acceleration v × S q̇, body coordinates
  // Scratch of RNEA, CRBA and ABA:
  std::vector<Force<Scalar>> f;                                ///< RNEA: body force transmitted by the joint
  std::vector<Force<Scalar>> f_ext;                            ///< external wrenches, body coordinates
  std::vector<RigidBodyInertia<Scalar>> inertia_composite;     ///< CRBA: composite inertia of the subtree
  std::vector<ArticulatedBodyInertia<Scalar>> inertia_articulated;  ///< ABA: I^A
  std::vector<Force<Scalar>> bias_articulated;                 ///< ABA: p^A
  std::vector<Force<Scalar>> u_force;                          ///< ABA: U = I^A S
  VectorX<Scalar> d;                                           ///< ABA: D = Sᵀ I^A S + rotor inertia
  VectorX<Scalar> u;                                           ///< ABA: u = τ − Sᵀ p^A
};

}  // namespace vereshchagin
