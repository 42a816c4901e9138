#pragma once
// The robot model: an immutable kinematic tree of moving bodies in topological order, plus every
// link and joint of the description. Build it with ModelBuilder (or the URDF loader); algorithms
// never modify it and write into a Workspace instead, so one model serves many threads.
//
// Three index spaces (model/index.hpp), each with its own type:
//   links   (LinkIndex)   every link of the description, root first, in model order;
//   joints  (JointIndex)  every joint of the description, movable and fixed, in model order;
//   bodies  (BodyIndex)   one per velocity coordinate, in model order, which is also the order of q̇,
//                         q̈ and τ: a one-DoF joint has one body, a free-flyer six, a planar or
//                         spherical joint three (model/joint_kind.hpp). A link belongs to the last
//                         body of its joint; a link attached by fixed joints belongs to the body of
//                         its nearest moving ancestor (or to the root, kRootBody); its inertia is
//                         merged into it.
// q has nq() entries, joint by joint (a free-flyer 7, a spherical joint 4: quaternions); q̇, q̈ and τ
// have nv() = dof() entries. Without multi-DoF joints nq = nv and q's entry i is body i's.
// Mappings between them are named xOfY: bodyOfLink, linkOfBody, jointOfBody, bodyOfJoint, jointOfLink.
// Model order is depth-first pre-order from the root, children in the order their joints were added.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "vereshchagin/model/index.hpp"
#include "vereshchagin/model/joint.hpp"
#include "vereshchagin/model/joint_kind.hpp"
#include "vereshchagin/model/link.hpp"
#include "vereshchagin/model/model_error.hpp"

namespace vereshchagin {

template <typename Scalar> class ModelBuilder;

template <typename Scalar>
class Model {
 public:
  // --- bodies ----------------------------------------------------------------------------------
  /// Number of bodies, which is the number of velocity coordinates (the length of q̇, q̈ and τ).
  int dof() const { return static_cast<int>(parent_.size()); }
  /// The same: the length of q̇, q̈ and τ.
  int nv() const { return dof(); }
  /// The length of q (nv plus one per quaternion).
  int nq() const { return nq_; }
  /// Parent body, or kRootBody; parent(b) < b.
  BodyIndex parent(BodyIndex body) const { return parent_[body]; }
  /// The movable joint that moves the body.
  JointIndex jointOfBody(BodyIndex body) const { return body_joint_[body]; }
  /// The link whose frame is the body frame (the child link of jointOfBody).
  LinkIndex linkOfBody(BodyIndex body) const { return body_link_[body]; }
  /// The type of the joint that moves the body (joint(jointOfBody(body)).type).
  JointType bodyJointType(BodyIndex body) const { return joint_type_[body]; }
  /// How the engine moves that joint (a coordinate axis or a general one; model/joint_kind.hpp).
  JointKind bodyJointKind(BodyIndex body) const { return joint_kind_[body]; }
  /// How the body's pose follows from q (one coordinate, a quaternion, or the same frame as its parent).
  BodyPlacement bodyPlacement(BodyIndex body) const { return body_placement_[body]; }
  /// Where the body's coordinates start in q (for a one-DoF body its q entry; for the first body of a
  /// free-flyer or spherical joint the joint's whole q; −1 for the later bodies of such a joint).
  int configurationIndexOfBody(BodyIndex body) const { return body_q_index_[body]; }
  /// Where the quaternion (qw, qx, qy, qz) of a free-flyer or spherical joint starts in q, for the
  /// joint's first body; −1 for every other body.
  int quaternionIndexOfBody(BodyIndex body) const {
    switch (body_placement_[body]) {
      case BodyPlacement::FreeFlyer: return body_q_index_[body] + quaternionOffset(JointType::Floating);
      case BodyPlacement::Spherical: return body_q_index_[body] + quaternionOffset(JointType::Spherical);
      default: return -1;
    }
  }
  /// The one non-zero entry of S (jointKindSubspaceIndex of the kind), −1 for a general axis.
  int motionSubspaceEntry(BodyIndex body) const { return subspace_entry_[body]; }
  /// The unit axis of that joint, in the body frame.
  const Vector3<Scalar>& bodyJointAxis(BodyIndex body) const { return joint_axis_[body]; }
  /// The joint's motion subspace S in the body frame, [linear; angular].
  const Motion<Scalar>& motionSubspace(BodyIndex body) const { return motion_subspace_[body]; }
  /// Pose of the body frame in its parent body's frame at q = 0 (fixed joints in between folded in).
  const Transform<Scalar>& treePlacement(BodyIndex body) const { return tree_placement_[body]; }
  /// Composite inertia of the body (all links merged into it), in the body frame.
  const RigidBodyInertia<Scalar>& bodyInertia(BodyIndex body) const { return body_inertia_[body]; }
  /// The same inertia as its 6×6 matrix in the body frame.
  Matrix6<Scalar> bodyInertiaMatrix(BodyIndex body) const { return body_inertia_[body].matrix(); }
  /// Rotor (armature) inertia of the body's joint.
  Scalar rotorInertia(BodyIndex body) const { return rotor_inertia_[body]; }
  /// Names of the velocity coordinates in body order (the order of q̇, q̈ and τ): a one-DoF joint's
  /// name, or "<joint>.<coordinate>" for a multi-DoF joint (vx vy vz wx wy wz for a free-flyer,
  /// x y theta for a planar joint, wx wy wz for a spherical one).
  std::vector<std::string> jointNames() const {
    std::vector<std::string> names;
    for (BodyIndex b(0); b < dof(); ++b) {
      const JointDescription<Scalar>& j = joint(jointOfBody(b));
      const int k = b.value() - bodyOfJoint(jointOfBody(b)).value();
      names.push_back(jointVelocitySize(j.type) == 1 ? j.name : j.name + "." + coordinateName(j.type, k, false));
    }
    return names;
  }
  /// Number of movable joints (a multi-DoF joint counts once): the length of rank_by_joint.
  int movableJointCount() const { return movable_joint_count_; }
  /// True when some joint has more than one DoF (then q, q̇ and τ are not one entry per joint, and q
  /// has quaternions when nq() > nv()).
  bool hasMultiDofJoints() const { return movable_joint_count_ != dof(); }
  /// Names of the movable joints in model order (a multi-DoF joint once).
  std::vector<std::string> movableJointNames() const {
    std::vector<std::string> names;
    for (BodyIndex b(0); b < dof(); ++b)
      if (bodyOfJoint(jointOfBody(b)) == b) names.push_back(joint(jointOfBody(b)).name);
    return names;
  }
  /// Names of the entries of q: as jointNames, with x y z qw qx qy qz for a free-flyer and qw qx qy qz
  /// for a spherical joint.
  std::vector<std::string> configurationNames() const {
    std::vector<std::string> names;
    for (JointIndex j(0); j < jointCount(); ++j) {
      const JointType t = joint(j).type;
      const int n = jointConfigurationSize(t);
      for (int k = 0; k < n; ++k) names.push_back(n == 1 ? joint(j).name : joint(j).name + "." + coordinateName(t, k, true));
    }
    return names;
  }
  /// True if body `ancestor` is `body` or one of its ancestors (kRootBody is everyone's ancestor).
  bool isAncestorBody(BodyIndex ancestor, BodyIndex body) const {
    for (BodyIndex b = body; b != kRootBody; b = parent_[b])
      if (b == ancestor) return true;
    return ancestor == kRootBody;
  }

  // --- links -----------------------------------------------------------------------------------
  int linkCount() const { return static_cast<int>(links_.size()); }
  const std::string& linkName(LinkIndex link) const { return links_[link].name; }
  /// The link with this name; throws ModelError naming it when unknown.
  LinkIndex linkIndex(const std::string& name) const {
    auto it = link_index_.find(name);
    if (it == link_index_.end()) throw ModelError("unknown link '" + name + "'");
    return it->second;
  }
  bool hasLink(const std::string& name) const { return link_index_.count(name) != 0; }
  /// The body the link is rigidly attached to (kRootBody for links fixed to the root).
  BodyIndex bodyOfLink(LinkIndex link) const { return link_body_[link]; }
  /// Pose of the link frame in its body's frame (identity for a body's own link).
  const Transform<Scalar>& linkPlacement(LinkIndex link) const { return link_placement_[link]; }
  /// The link's own inertia as described, in the link frame (before merging).
  const RigidBodyInertia<Scalar>& linkInertia(LinkIndex link) const { return links_[link].inertia; }
  LinkIndex rootLink() const { return LinkIndex(0); }
  const std::string& rootLinkName() const { return links_[0].name; }
  /// The joint whose child is this link (invalid for the root link).
  JointIndex jointOfLink(LinkIndex link) const { return link_parent_joint_[link]; }
  /// The parent link (invalid for the root link); parentLink(l) < l.
  LinkIndex parentLink(LinkIndex link) const { return link_parent_[link]; }
  /// Links without children.
  std::vector<LinkIndex> tipLinks() const {
    std::vector<LinkIndex> tips;
    for (LinkIndex l(0); l < linkCount(); ++l)
      if (child_count_[l] == 0) tips.push_back(l);
    return tips;
  }
  /// True if `ancestor` is `link` or lies on its path to the root.
  bool isAncestorLink(LinkIndex ancestor, LinkIndex link) const {
    for (LinkIndex l = link; l.isValid(); l = link_parent_[l])
      if (l == ancestor) return true;
    return false;
  }
  /// Links [l, subtreeLinkEnd(l)) are the link and everything below it (model order is depth-first).
  LinkIndex subtreeLinkEnd(LinkIndex link) const { return link_subtree_end_[link]; }
  /// Total mass of all links.
  Scalar totalMass() const {
    Scalar m(0);
    for (const auto& l : links_) m += l.inertia.mass();
    return m;
  }

  // --- joints (every described joint, movable and fixed) ------------------------------------------
  int jointCount() const { return static_cast<int>(joints_.size()); }
  /// The joint as described (axis normalised), in model order.
  const JointDescription<Scalar>& joint(JointIndex j) const { return joints_[j]; }
  /// The joint with this name; throws ModelError naming it when unknown.
  JointIndex jointIndex(const std::string& name) const {
    auto it = joint_index_.find(name);
    if (it == joint_index_.end()) throw ModelError("unknown joint '" + name + "'");
    return it->second;
  }
  /// The (first) body a movable joint moves, which is where its coordinates start in q̇; invalid for a
  /// fixed joint. Its bodies are bodyOfJoint(j) … bodyOfJoint(j) + jointVelocitySize(type) − 1.
  BodyIndex bodyOfJoint(JointIndex j) const { return joint_body_[j]; }
  /// Where a movable joint's coordinates start in q (−1 for a fixed joint); jointConfigurationSize(type) of them.
  int configurationIndexOfJoint(JointIndex j) const { return joint_q_index_[j]; }
  /// The description the model was built from (links and joints in model order), for extracting
  /// chains and subtrees.
  const std::vector<LinkDescription<Scalar>>& linkDescriptions() const { return links_; }
  const std::vector<JointDescription<Scalar>>& jointDescriptions() const { return joints_; }

  /// A hash of the topology (bodies, their parents and joint types, the link count): what a
  /// Workspace checks to know that it was sized for this model.
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  friend class ModelBuilder<Scalar>;
  static const char* coordinateName(JointType t, int k, bool configuration) {
    static const char* const free_q[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    static const char* const free_v[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    static const char* const planar[] = {"x", "y", "theta"};
    static const char* const sphere_q[] = {"qw", "qx", "qy", "qz"};
    static const char* const sphere_v[] = {"wx", "wy", "wz"};
    if (t == JointType::Floating) return configuration ? free_q[k] : free_v[k];
    if (t == JointType::Planar) return planar[k];
    return configuration ? sphere_q[k] : sphere_v[k];
  }
  Model() = default;

  std::vector<LinkDescription<Scalar>> links_;
  std::vector<JointDescription<Scalar>> joints_;
  std::map<std::string, LinkIndex> link_index_;
  std::map<std::string, JointIndex> joint_index_;
  std::vector<BodyIndex> link_body_;
  std::vector<LinkIndex> link_parent_, link_subtree_end_;
  std::vector<JointIndex> link_parent_joint_;
  std::vector<int> child_count_;
  std::vector<Transform<Scalar>> link_placement_;
  std::vector<BodyIndex> joint_body_;
  std::vector<int> joint_q_index_;
  int nq_ = 0;
  int movable_joint_count_ = 0;

  std::vector<BodyIndex> parent_;
  std::vector<JointIndex> body_joint_;
  std::vector<LinkIndex> body_link_;
  std::vector<JointType> joint_type_;
  std::vector<JointKind> joint_kind_;
  std::vector<BodyPlacement> body_placement_;
  std::vector<int> body_q_index_;
  std::vector<int> subspace_entry_;
  std::vector<Vector3<Scalar>> joint_axis_;
  std::vector<Motion<Scalar>> motion_subspace_;
  std::vector<Transform<Scalar>> tree_placement_;
  std::vector<RigidBodyInertia<Scalar>> body_inertia_;
  std::vector<Scalar> rotor_inertia_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace vereshchagin
