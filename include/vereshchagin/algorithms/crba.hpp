#pragma once
// Composite-rigid-body algorithm (Featherstone, RBDA §6.2): the joint-space mass matrix.

#include "vereshchagin/algorithms/kinematics.hpp"

namespace vereshchagin {

/// Writes the symmetric dof×dof mass matrix M(q), rotor inertias on the diagonal, and the poses of
/// forwardKinematics(q). Allocates nothing.
template <typename Scalar>
Status crba(const Model<Scalar>& model, Workspace<Scalar>& ws, const ConstVectorRef<Scalar>& q, MatrixRef<Scalar> mass) {
  Status s = detail::checkConfiguration(model, ws, q);
  if (s.ok()) s = detail::checkOutputSize(mass.rows(), mass.cols(), model.dof(), model.dof());
  if (!s.ok()) return s;
  detail::positionSweep(model, ws, q);
  mass.setZero();
  for (BodyIndex i(0); i < model.dof(); ++i) ws.inertia_composite[i] = model.bodyInertia(i);
  for (BodyIndex i(model.dof() - 1); i >= 0; --i) {
    const BodyIndex p = model.parent(i);
    if (p != kRootBody) ws.inertia_composite[p] += ws.inertia_composite[i].transformed(ws.x_parent[i]);
  }
  for (BodyIndex i(0); i < model.dof(); ++i) {
    Force<Scalar> f = ws.inertia_composite[i] * model.motionSubspace(i);
    mass(i, i) = dot(model.motionSubspace(i), f) + model.rotorInertia(i);
    for (BodyIndex j = i; model.parent(j) != kRootBody;) {
      f = ws.x_parent[j] * f;
      j = model.parent(j);
      mass(i, j) = mass(j, i) = dot(model.motionSubspace(j), f);
    }
  }
  for (Eigen::Index c = 0; c < mass.cols(); ++c)
    if (!detail::allEntriesFinite(mass.col(c))) return Status::failure(InputError::NonFiniteResult);
  return s;
}

}  // namespace vereshchagin
