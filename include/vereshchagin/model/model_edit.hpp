#pragma once
// New models made from an existing one: the chain between two links, the subtree below a link, or the
// same model with other rotor inertias. The source model is never modified; every function is linear
// in the number of links.

#include "vereshchagin/model/model_builder.hpp"

namespace vereshchagin {

namespace detail {

/// The model of the kept links (a connected set containing its own root) and the joints between them.
template <typename Scalar>
Model<Scalar> buildFromLinks(const Model<Scalar>& model, const std::vector<bool>& keep_link, const BuildOptions& options) {
  ModelBuilder<Scalar> builder;
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    if (keep_link[l]) builder.addLink(model.linkDescriptions()[l]);
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    if (keep_link[l] && model.parentLink(l).isValid() && keep_link[model.parentLink(l)])
      builder.addJoint(model.joint(model.jointOfLink(l)));
  return builder.build(options);
}

}  // namespace detail

/// The chain from `root` to `tip` (root must be `tip` or one of its ancestors). Links off the path
/// are not part of the result, as with KDL's getChain.
template <typename Scalar>
Model<Scalar> extractChain(const Model<Scalar>& model, const std::string& root, const std::string& tip,
                           const BuildOptions& options = BuildOptions()) {
  const LinkIndex r = model.linkIndex(root), t = model.linkIndex(tip);
  if (!model.isAncestorLink(r, t))
    throw ModelError("no chain from link '" + root + "' to link '" + tip + "': '" + root +
                     "' is not an ancestor of '" + tip + "'");
  std::vector<bool> keep(model.linkCount(), false);
  for (LinkIndex l = t; l != r; l = model.parentLink(l)) keep[l] = true;
  keep[r] = true;
  return detail::buildFromLinks(model, keep, options);
}

/// Everything below `root`, with `root` as the new root link.
template <typename Scalar>
Model<Scalar> extractSubtree(const Model<Scalar>& model, const std::string& root,
                             const BuildOptions& options = BuildOptions()) {
  const LinkIndex r = model.linkIndex(root);
  std::vector<bool> keep(model.linkCount(), false);
  for (LinkIndex l = r; l < model.subtreeLinkEnd(r); ++l) keep[l] = true;  // model order is depth-first
  return detail::buildFromLinks(model, keep, options);
}

/// The same model with rotor inertia d[b] on the joint of body b (body order, the order of q).
template <typename Scalar, typename Vector>
Model<Scalar> withRotorInertias(const Model<Scalar>& model, const Vector& d, const BuildOptions& options = BuildOptions()) {
  if (static_cast<int>(d.size()) != model.dof())
    throw ModelError("rotor inertias: expected " + std::to_string(model.dof()) + " values, got " +
                     std::to_string(d.size()));
  std::vector<JointDescription<Scalar>> joints = model.jointDescriptions();
  for (BodyIndex b(0); b < model.dof(); ++b) {
    JointDescription<Scalar>& joint = joints[model.jointOfBody(b)];
    // A joint of several DoF has several bodies: a value on any of them would be lost (each assignment
    // overwrote the one before, and only the last was checked), so every one must be zero.
    if (jointVelocitySize(joint.type) > 1) {
      if (Scalar(d[b]) != Scalar(0))
        throw ModelError("rotor inertias: entry " + std::to_string(b.value()) + " belongs to joint '" + joint.name +
                         "', a " + jointTypeName(joint.type) + " joint: a rotor inertia applies to one-DoF joints only");
      continue;
    }
    joint.rotor_inertia = Scalar(d[b]);
  }
  ModelBuilder<Scalar> builder;
  for (const auto& l : model.linkDescriptions()) builder.addLink(l);
  for (const auto& j : joints) builder.addJoint(j);
  return builder.build(options);
}

}  // namespace vereshchagin
