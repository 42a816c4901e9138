#pragma once
// Composite-rigid-body algorithm (Featherstone, RBDA §6.2): the joint-space mass matrix.

#include "vereshchagin/algorithms/kinematics.hpp"

namespace vereshchagin {

/// Writes the symmetric dof×dof mass matrix M(q), rotor inertias on the diagonal. Allocates nothing.
template <typename Scalar, typename Derived>
void crba(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q,
          Eigen::MatrixBase<Derived> const& mass_out) {
  auto& mass = const_cast<Eigen::MatrixBase<Derived>&>(mass_out);
  forwardKinematics(model, ws, q);
  mass.setZero();
  for (int i = 0; i < model.dof(); ++i) ws.inertia_composite[i] = model.bodyInertia(i);
  for (int i = model.dof() - 1; i >= 0; --i) {
    const int p = model.parent(i);
    if (p != kRootBody) ws.inertia_composite[p] += ws.inertia_composite[i].transformed(ws.x_parent[i]);
  }
  for (int i = 0; i < model.dof(); ++i) {
    Force<Scalar> f = ws.inertia_composite[i] * model.motionSubspace(i);
    mass(i, i) = dot(model.motionSubspace(i), f) + model.rotorInertia(i);
    for (int j = i; model.parent(j) != kRootBody;) {
      f = ws.x_parent[j] * f;
      j = model.parent(j);
      mass(i, j) = mass(j, i) = dot(model.motionSubspace(j), f);
    }
  }
}

}  // namespace vereshchagin
