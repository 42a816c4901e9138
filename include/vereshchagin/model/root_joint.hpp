#pragma once
// The joint between the world and a model's root link, chosen when the model is loaded (URDF cannot
// say it): fixed (the default), a free-flyer (legged robots, humanoids, anything in flight) or a planar
// joint in the world's xy plane (a mobile base on the floor).
//
//   Model<double> robot = withRootJoint(arm, RootJoint::Planar);   // or loadUrdfFile(path, RootJoint::Planar)
//
// The new root link is a massless "world"; the new joint is "root_joint", at the identity: at the
// neutral configuration every link is where the fixed-base model has it.

#include <optional>
#include <string>

#include "vereshchagin/model/model_builder.hpp"

namespace vereshchagin {

enum class RootJoint { Fixed, FreeFlyer, Planar };

/// "fixed", "floating", "planar": the words of the CLI task's "base" key.
inline const char* rootJointName(RootJoint root) {
  switch (root) {
    case RootJoint::Fixed: return "fixed";
    case RootJoint::FreeFlyer: return "floating";
    case RootJoint::Planar: return "planar";
  }
  return "?";
}

/// The root joint named by one of those words; none for any other string.
inline std::optional<RootJoint> rootJointFromName(const std::string& name) {
  for (RootJoint r : {RootJoint::Fixed, RootJoint::FreeFlyer, RootJoint::Planar})
    if (name == rootJointName(r)) return r;
  return std::nullopt;
}

/// The name of the link and of the joint that withRootJoint adds.
inline const char* rootWorldLinkName() { return "world"; }
inline const char* rootJointNameInModel() { return "root_joint"; }

/// The model with its root link attached to a new massless link "world" by a joint "root_joint" of the
/// given kind (RootJoint::Fixed returns the model unchanged). Throws ModelError when the model already
/// has a link "world" or a joint "root_joint", for a value that is none of RootJoint's, and where the
/// mass matrix would be singular at every q (below).
template <typename Scalar>
Model<Scalar> withRootJoint(const Model<Scalar>& model, RootJoint root, const BuildOptions& options = BuildOptions()) {
  if (root == RootJoint::Fixed) return model;
  if (root != RootJoint::FreeFlyer && root != RootJoint::Planar)
    throw ModelError("unknown root joint " + std::to_string(static_cast<int>(root)) +
                     " (not one of RootJoint's values: Fixed, FreeFlyer, Planar)");
  const std::string world = rootWorldLinkName(), joint = rootJointNameInModel();
  if (model.hasLink(world))
    throw ModelError(std::string("a ") + rootJointName(root) + " root joint needs a new root link '" + world +
                     "', but the model already has a link of that name (its root link is '" + model.rootLinkName() +
                     "'); load it with a fixed base, or rename that link");
  // What is rigid with the root link: a root joint would move that alone.
  Scalar root_mass(0);
  for (LinkIndex l(0); l < model.linkCount(); ++l)
    if (model.bodyOfLink(l) == kRootBody) root_mass += model.linkDescriptions()[l].inertia.mass();
  // The movable joints that hang from the root: with a massless root, a free-flyer on top of a single
  // one (robots/kuka_lwr_kdl.urdf, whose link_0 has no inertial) can undo its motion and leave every
  // link with mass where it was. Other singular arrangements (two coaxial joints on the root, a planar
  // base over a joint about z) depend on the axes and are not detected (docs/model.md, "The root joint").
  const JointDescription<Scalar>* only_root_joint = nullptr;
  int root_joint_count = 0;
  for (const auto& j : model.jointDescriptions()) {
    if (j.name == joint)
      throw ModelError(std::string("a ") + rootJointName(root) + " root joint is named '" + joint +
                       "', but the model already has a joint of that name");
    if (!isMovable(j.type) || model.bodyOfLink(model.linkIndex(j.parent)) != kRootBody) continue;
    only_root_joint = &j;
    ++root_joint_count;
    // Two bases in a row, with nothing of mass between them, repeat degrees of freedom: the mass
    // matrix would be singular at every q.
    if ((j.type == JointType::Floating || j.type == JointType::Planar) && root_mass == Scalar(0))
      throw ModelError(std::string("a ") + rootJointName(root) + " root joint would repeat the degrees of freedom of joint '" +
                       j.name + "', a " + jointTypeName(j.type) + " joint below the massless root link '" + j.parent +
                       "'; the model already has a moving base");
  }
  if (root == RootJoint::FreeFlyer && root_mass == Scalar(0) && root_joint_count == 1)
    throw ModelError(std::string("a floating root joint would repeat the motion of joint '") + only_root_joint->name +
                     "', the only movable joint of the massless root link '" + model.rootLinkName() +
                     "': the mass matrix would be singular at every q; give the root link an inertia, or keep the base fixed");
  ModelBuilder<Scalar> builder;
  builder.addLink(world);
  for (const auto& l : model.linkDescriptions()) builder.addLink(l);
  builder.addJoint(joint, root == RootJoint::FreeFlyer ? JointType::Floating : JointType::Planar, world,
                   model.rootLinkName(), Transform<Scalar>(), Vector3<Scalar>::UnitZ());
  for (const auto& j : model.jointDescriptions()) builder.addJoint(j);
  return builder.build(options);
}

}  // namespace vereshchagin
