#pragma once
// The robot model: an immutable kinematic tree of moving bodies in topological order, plus every
// link of the description as a named frame. Build it with ModelBuilder (or the URDF loader);
// algorithms never modify it and write into a Workspace instead, so one model serves many threads.
//
// Bodies are what the dynamics see: one per movable joint, numbered in model order (depth-first
// pre-order from the root, children in the order their joints were added), which is also the joint
// order of q, q̇, q̈ and τ. A link attached by fixed joints belongs to the body of its nearest moving
// ancestor (or to the root, body −1); its inertia is merged into that body.

#include <map>
#include <string>
#include <vector>

#include "vereshchagin/model/joint.hpp"
#include "vereshchagin/model/link.hpp"
#include "vereshchagin/model/model_error.hpp"

namespace vereshchagin {

template <typename Scalar> class ModelBuilder;

/// Body index of the root link (fixed to the world).
constexpr int kRootBody = -1;

template <typename Scalar>
class Model {
 public:
  // --- bodies (one per movable joint; the index is also the joint's position in q) ---------------
  int dof() const { return static_cast<int>(parent_.size()); }
  /// Parent body, or kRootBody; parent(i) < i.
  int parent(int body) const { return parent_[body]; }
  JointType jointType(int body) const { return joint_type_[body]; }
  /// Unit joint axis in the body frame.
  const Vector3<Scalar>& jointAxis(int body) const { return joint_axis_[body]; }
  /// The joint's motion subspace S in the body frame, [linear; angular].
  const Motion<Scalar>& motionSubspace(int body) const { return motion_subspace_[body]; }
  /// Pose of the body frame in its parent body's frame at q = 0 (fixed joints in between folded in).
  const Transform<Scalar>& treePlacement(int body) const { return tree_placement_[body]; }
  /// Composite inertia of the body (all links merged into it), in the body frame.
  const RigidBodyInertia<Scalar>& bodyInertia(int body) const { return body_inertia_[body]; }
  /// The same inertia as its 6×6 matrix, formed once when the model is built (the articulated
  /// sweeps start from it on every call).
  const Matrix6<Scalar>& bodyInertiaMatrix(int body) const { return body_inertia_matrix_[body]; }
  Scalar rotorInertia(int body) const { return rotor_inertia_[body]; }
  const JointLimits<Scalar>& jointLimits(int body) const { return joints_[body_joint_[body]].limits; }
  const std::string& jointName(int body) const { return joints_[body_joint_[body]].name; }
  /// The URDF link whose frame is the body frame.
  int bodyLink(int body) const { return body_link_[body]; }
  /// Names of the movable joints in model order (the order of q).
  std::vector<std::string> jointNames() const {
    std::vector<std::string> names;
    for (int b = 0; b < dof(); ++b) names.push_back(jointName(b));
    return names;
  }
  /// The body whose joint has this name; throws ModelError for unknown or fixed joints.
  int bodyOfJoint(const std::string& joint_name) const {
    const int j = jointIndex(joint_name);
    const int b = joint_body_[j];
    if (b == kRootBody || !isMovable(joints_[j].type))
      throw ModelError("joint '" + joint_name + "' is fixed: it has no coordinate in q");
    return b;
  }

  // --- links (every link of the description, root first, in model order) ------------------------
  int linkCount() const { return static_cast<int>(links_.size()); }
  const std::string& linkName(int link) const { return links_[link].name; }
  /// The link with this name; throws ModelError naming it when unknown.
  int linkIndex(const std::string& name) const {
    auto it = link_index_.find(name);
    if (it == link_index_.end()) throw ModelError("unknown link '" + name + "'");
    return it->second;
  }
  bool hasLink(const std::string& name) const { return link_index_.count(name) != 0; }
  /// The body the link is rigidly attached to (kRootBody for links fixed to the root).
  int linkBody(int link) const { return link_body_[link]; }
  /// Pose of the link frame in its body's frame (identity for a body's own link).
  const Transform<Scalar>& linkPlacement(int link) const { return link_placement_[link]; }
  /// The link's own inertia as described, in the link frame (before merging).
  const RigidBodyInertia<Scalar>& linkInertia(int link) const { return links_[link].inertia; }
  int rootLink() const { return 0; }
  const std::string& rootLinkName() const { return links_[0].name; }
  /// Links without children.
  std::vector<int> tipLinks() const {
    std::vector<int> tips;
    for (int l = 0; l < linkCount(); ++l)
      if (child_count_[l] == 0) tips.push_back(l);
    return tips;
  }
  /// Total mass of all links.
  Scalar totalMass() const {
    Scalar m(0);
    for (const auto& l : links_) m += l.inertia.mass();
    return m;
  }

  // --- joints as described (movable and fixed), in model order ------------------------------------
  int jointCount() const { return static_cast<int>(joints_.size()); }
  const JointDescription<Scalar>& joint(int j) const { return joints_[j]; }
  int jointIndex(const std::string& name) const {
    auto it = joint_index_.find(name);
    if (it == joint_index_.end()) throw ModelError("unknown joint '" + name + "'");
    return it->second;
  }
  /// The description the model was built from (links and joints in model order), for extracting
  /// chains and subtrees.
  const std::vector<LinkDescription<Scalar>>& linkDescriptions() const { return links_; }
  const std::vector<JointDescription<Scalar>>& jointDescriptions() const { return joints_; }
  /// The joint whose child is this link (−1 for the root link).
  int parentJointOfLink(int link) const { return link_parent_joint_[link]; }
  /// The parent link (−1 for the root link); parentLink(l) < l.
  int parentLink(int link) const { return link_parent_[link]; }
  /// True if `ancestor` is `link` or lies on its path to the root.
  bool isAncestorLink(int ancestor, int link) const {
    for (int l = link; l >= 0; l = link_parent_[l])
      if (l == ancestor) return true;
    return false;
  }
  /// True if body `ancestor` is `body` or one of its ancestors (kRootBody is everyone's ancestor).
  bool isAncestorBody(int ancestor, int body) const {
    for (int b = body; b != kRootBody; b = parent_[b])
      if (b == ancestor) return true;
    return ancestor == kRootBody;
  }

 private:
  friend class ModelBuilder<Scalar>;
  Model() = default;

  std::vector<LinkDescription<Scalar>> links_;
  std::vector<JointDescription<Scalar>> joints_;
  std::map<std::string, int> link_index_, joint_index_;
  std::vector<int> link_body_, link_parent_, link_parent_joint_, child_count_;
  std::vector<Transform<Scalar>> link_placement_;
  std::vector<int> joint_body_;  // per described joint: the body it moves (or contains, if fixed)

  std::vector<int> parent_, body_joint_, body_link_;
  std::vector<JointType> joint_type_;
  std::vector<Vector3<Scalar>> joint_axis_;
  std::vector<Motion<Scalar>> motion_subspace_;
  std::vector<Transform<Scalar>> tree_placement_;
  std::vector<RigidBodyInertia<Scalar>> body_inertia_;
  std::vector<Matrix6<Scalar>> body_inertia_matrix_;
  std::vector<Scalar> rotor_inertia_;
};

}  // namespace vereshchagin
