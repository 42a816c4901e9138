#pragma once
// Builds and validates a Model from links and joints, programmatically or from a parser.
// Every check names the offending link or joint; the model that comes out is immutable.

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "vereshchagin/model/model.hpp"

namespace vereshchagin {

struct BuildOptions {
  /// Reject links whose inertia is not a physical rigid body (positive mass, positive-definite
  /// rotational inertia obeying the triangle inequality). Set false only to load models known to be
  /// non-physical, e.g. KDL's KUKA LWR with negative inertias for cross-checks. Finiteness is still
  /// checked, and every movable joint must still move some mass (or have a rotor inertia). A
  /// non-physical model may have an indefinite mass matrix: the algorithms then report
  /// InputError::IndefiniteMassMatrix instead of dividing by a non-positive articulated inertia.
  bool require_physical_inertia = true;
};

template <typename Scalar>
class ModelBuilder {
 public:
  /// Adds a link; the zero inertia (default) makes a massless frame.
  ModelBuilder& addLink(const std::string& name, const RigidBodyInertia<Scalar>& inertia = RigidBodyInertia<Scalar>()) {
    links_.push_back(LinkDescription<Scalar>{name, inertia});
    return *this;
  }
  ModelBuilder& addLink(const LinkDescription<Scalar>& link) {
    links_.push_back(link);
    return *this;
  }
  ModelBuilder& addJoint(const JointDescription<Scalar>& joint) {
    joints_.push_back(joint);
    return *this;
  }
  /// Adds a joint from parent to child; `origin` is the child frame's pose in the parent frame at q = 0.
  ModelBuilder& addJoint(const std::string& name, JointType type, const std::string& parent, const std::string& child,
                         const Transform<Scalar>& origin, const Vector3<Scalar>& axis = Vector3<Scalar>::UnitZ(),
                         const Scalar& rotor_inertia = Scalar(0)) {
    JointDescription<Scalar> j;
    j.name = name;
    j.type = type;
    j.parent = parent;
    j.child = child;
    j.origin = origin;
    j.axis = axis;
    j.rotor_inertia = rotor_inertia;
    return addJoint(j);
  }
  /// Sets the rotor inertia of a previously added joint.
  ModelBuilder& setRotorInertia(const std::string& joint_name, const Scalar& d) {
    for (auto& j : joints_)
      if (j.name == joint_name) {
        j.rotor_inertia = d;
        return *this;
      }
    throw ModelError("setRotorInertia: unknown joint '" + joint_name + "'");
  }

  /// Validates the description and builds the model; throws ModelError naming what is wrong.
  /// Linear in the number of links (up to the name lookups), and iterative: any depth works.
  Model<Scalar> build(const BuildOptions& options = BuildOptions()) const;

 private:
  /// The tree the joints describe, in the builder's (input) numbering.
  struct Topology {
    std::map<std::string, int> link_of_name;
    std::vector<int> parent_joint;              ///< per link: the joint whose child it is, or −1
    std::vector<std::vector<int>> child_joints;  ///< per link: its child joints, in the order added
    int root = -1;
  };

  Topology checkTopology() const;
  void checkValues(const BuildOptions& options) const;
  std::vector<int> modelOrder(const Topology& topology) const;
  Model<Scalar> fill(const Topology& topology, const std::vector<int>& order) const;
  static void checkEveryJointMovesMass(const Model<Scalar>& m);
  static void addBodiesOfJoint(Model<Scalar>& m, const JointDescription<Scalar>& jd, JointIndex joint, LinkIndex link,
                               BodyIndex parent_body, const Transform<Scalar>& placement);

  std::vector<LinkDescription<Scalar>> links_;
  std::vector<JointDescription<Scalar>> joints_;
};

namespace detail {

template <typename Scalar>
bool isFinite(const Transform<Scalar>& x) {
  return x.rotation().allFinite() && x.translation().allFinite();
}
template <typename Scalar>
bool isFinite(const RigidBodyInertia<Scalar>& i) {
  using std::isfinite;
  return isfinite(i.mass()) && i.com().allFinite() && i.inertiaAboutCom().allFinite();
}

/// FNV-1a, one 64-bit word at a time: the model's topology fingerprint.
inline std::uint64_t fingerprintMix(std::uint64_t hash, std::uint64_t word) {
  for (int k = 0; k < 8; ++k) {
    hash ^= (word >> (8 * k)) & 0xffu;
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace detail

template <typename Scalar>
Model<Scalar> ModelBuilder<Scalar>::build(const BuildOptions& options) const {
  const Topology topology = checkTopology();
  checkValues(options);
  const std::vector<int> order = modelOrder(topology);
  Model<Scalar> m = fill(topology, order);
  checkEveryJointMovesMass(m);  // also for non-physical models: a joint moving nothing makes M singular
  return m;
}

// Names are non-empty and unique; every joint connects two known, distinct links; every link has at
// most one parent joint; exactly one root.
template <typename Scalar>
typename ModelBuilder<Scalar>::Topology ModelBuilder<Scalar>::checkTopology() const {
  if (links_.empty()) throw ModelError("the model has no links");
  const int n_links = static_cast<int>(links_.size());
  Topology t;
  std::map<std::string, int> joint_of_name;
  for (int l = 0; l < n_links; ++l) {
    if (links_[l].name.empty()) throw ModelError("a link has an empty name");
    if (!t.link_of_name.emplace(links_[l].name, l).second)
      throw ModelError("duplicate link name '" + links_[l].name + "'");
  }
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    if (joints_[j].name.empty()) throw ModelError("a joint has an empty name");
    if (!joint_of_name.emplace(joints_[j].name, j).second)
      throw ModelError("duplicate joint name '" + joints_[j].name + "'");
  }
  t.parent_joint.assign(links_.size(), -1);
  t.child_joints.resize(links_.size());
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    const auto& jd = joints_[j];
    auto p = t.link_of_name.find(jd.parent);
    auto c = t.link_of_name.find(jd.child);
    if (p == t.link_of_name.end())
      throw ModelError("joint '" + jd.name + "': parent link '" + jd.parent + "' does not exist");
    if (c == t.link_of_name.end())
      throw ModelError("joint '" + jd.name + "': child link '" + jd.child + "' does not exist");
    if (p->second == c->second) throw ModelError("joint '" + jd.name + "' connects link '" + jd.parent + "' to itself");
    if (t.parent_joint[c->second] >= 0)
      throw ModelError("link '" + jd.child + "' has two parent joints, '" + joints_[t.parent_joint[c->second]].name +
                       "' and '" + jd.name + "'");
    t.parent_joint[c->second] = j;
    t.child_joints[p->second].push_back(j);
  }
  std::vector<int> roots;
  for (int l = 0; l < n_links; ++l)
    if (t.parent_joint[l] < 0) roots.push_back(l);
  if (roots.empty()) {
    // Every link has a parent: walking up from any link must revisit one; name the joints of that loop.
    std::vector<bool> seen(links_.size(), false);
    int l = 0;
    while (!seen[l]) {
      seen[l] = true;
      l = t.link_of_name.at(joints_[t.parent_joint[l]].parent);
    }
    std::string names;
    const int start = l;
    do {
      names += (names.empty() ? "'" : ", '") + joints_[t.parent_joint[l]].name + "'";
      l = t.link_of_name.at(joints_[t.parent_joint[l]].parent);
    } while (l != start);
    throw ModelError("the joints form a cycle (" + names + "): no link is without a parent");
  }
  if (roots.size() > 1) {
    std::string names;
    for (int r : roots) names += (names.empty() ? "'" : ", '") + links_[r].name + "'";
    throw ModelError("the model has " + std::to_string(roots.size()) + " root links (" + names +
                     "); exactly one link may lack a parent joint");
  }
  t.root = roots[0];
  return t;
}

// Numbers are finite; origins are proper rotations; movable axes are not zero; inertias physical
// unless the options say otherwise.
template <typename Scalar>
void ModelBuilder<Scalar>::checkValues(const BuildOptions& options) const {
  using std::isfinite;
  for (const auto& jd : joints_) {
    // A type cast from an integer: the algorithms would each read it differently (S = 0 here, a
    // revolute-z joint there).
    if (!isKnownJointType(jd.type))
      throw ModelError("joint '" + jd.name + "': unknown joint type " + std::to_string(static_cast<int>(jd.type)));
    if (!detail::isFinite(jd.origin)) throw ModelError("joint '" + jd.name + "': origin is not finite");
    const Matrix3<Scalar> rtr = jd.origin.rotation().transpose() * jd.origin.rotation();
    if (!((rtr - Matrix3<Scalar>::Identity()).cwiseAbs().maxCoeff() < Scalar(1e-6)) ||
        !(jd.origin.rotation().determinant() > Scalar(0)))
      throw ModelError("joint '" + jd.name + "': origin rotation is not a proper rotation matrix");
    if (!isfinite(jd.rotor_inertia) || jd.rotor_inertia < Scalar(0))
      throw ModelError("joint '" + jd.name + "': rotor inertia must be finite and non-negative");
    if (jd.type == JointType::Fixed && jd.rotor_inertia != Scalar(0))  // no body would carry it
      throw ModelError("joint '" + jd.name + "': a fixed joint has no rotor inertia (it moves nothing)");
    // Only randomConfiguration reads the limits, but a NaN or a lower above the upper is a broken
    // description (and would be ignored without a word there); infinite means unlimited.
    const JointLimits<Scalar>& lim = jd.limits;
    if (lim.lower != lim.lower || lim.upper != lim.upper || lim.velocity != lim.velocity || lim.effort != lim.effort)
      throw ModelError("joint '" + jd.name + "': a limit is NaN (an unlimited joint has infinite limits)");
    if (lim.lower > lim.upper) throw ModelError("joint '" + jd.name + "': the lower limit is above the upper one");
    if (lim.velocity < Scalar(0) || lim.effort < Scalar(0))
      throw ModelError("joint '" + jd.name + "': the velocity and effort limits must not be negative");
    if (jointVelocitySize(jd.type) == 1 || jd.type == JointType::Planar) {
      if (!jd.axis.allFinite()) throw ModelError("joint '" + jd.name + "': axis is not finite");
      if (!(jd.axis.norm() > Scalar(1e-12))) throw ModelError("joint '" + jd.name + "': axis is zero");
    }
  }
  for (const auto& ld : links_) {
    if (!detail::isFinite(ld.inertia)) throw ModelError("link '" + ld.name + "': inertia is not finite");
    if (options.require_physical_inertia && !isMassless(ld.inertia)) {
      if (const char* why = ld.inertia.whyNotPhysicallyValid())
        throw ModelError("link '" + ld.name + "': inertia is not physical (" + why +
                         "); BuildOptions::require_physical_inertia = false accepts it");
    }
  }
}

// Depth-first pre-order from the root, children in the order their joints were added, with an
// explicit stack (a recursive walk overflows the call stack on deep chains). Links the walk does not
// reach hang below a cycle.
template <typename Scalar>
std::vector<int> ModelBuilder<Scalar>::modelOrder(const Topology& t) const {
  const int n_links = static_cast<int>(links_.size());
  std::vector<int> order;
  order.reserve(links_.size());
  std::vector<bool> reached(links_.size(), false);
  std::vector<int> stack{t.root};
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    reached[l] = true;
    order.push_back(l);
    const auto& children = t.child_joints[l];
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(t.link_of_name.at(joints_[*it].child));
  }
  if (static_cast<int>(order.size()) != n_links) {
    for (int l = 0; l < n_links; ++l)
      if (!reached[l])
        throw ModelError("link '" + links_[l].name + "' is not connected to the root link '" + links_[t.root].name +
                         "' (the joints above it form a cycle)");
  }
  return order;
}

// The model's arrays in model order: links, joints, bodies (one per movable joint), the merged body
// inertias and the topology fingerprint.
template <typename Scalar>
Model<Scalar> ModelBuilder<Scalar>::fill(const Topology& t, const std::vector<int>& order) const {
  Model<Scalar> m;
  const int n_links = static_cast<int>(order.size());
  std::vector<int> new_link_of_old(links_.size(), -1);
  for (int nl = 0; nl < n_links; ++nl) new_link_of_old[order[nl]] = nl;
  m.link_body_.assign(n_links, kRootBody);
  m.link_parent_.assign(n_links, LinkIndex());
  m.link_parent_joint_.assign(n_links, JointIndex());
  m.child_count_.assign(n_links, 0);
  m.link_placement_.assign(n_links, Transform<Scalar>());
  for (int nl = 0; nl < n_links; ++nl) {
    const int l = order[nl];
    m.links_.push_back(links_[l]);
    m.link_index_[links_[l].name] = LinkIndex(nl);
    if (t.parent_joint[l] < 0) continue;  // the root
    JointDescription<Scalar> jd = joints_[t.parent_joint[l]];
    if (jointVelocitySize(jd.type) == 1 || jd.type == JointType::Planar) {
      // The norm of an axis such as (0, 0, 1e200) overflows, and normalize() would then turn it into
      // zero: such an axis is scaled by its largest entry first (only then, so that the axes of a
      // model rebuilt from its own joints keep their bits).
      using std::isfinite;
      if (!isfinite(jd.axis.norm())) jd.axis /= jd.axis.cwiseAbs().maxCoeff();
      jd.axis.normalize();
    }
    const JointIndex nj(static_cast<int>(m.joints_.size()));
    m.joint_index_[jd.name] = nj;
    m.link_parent_joint_[nl] = nj;
    const LinkIndex parent_link(new_link_of_old[t.link_of_name.at(jd.parent)]);
    m.link_parent_[nl] = parent_link;
    ++m.child_count_[parent_link];
    const BodyIndex parent_body = m.link_body_[parent_link];
    const Transform<Scalar> placement_in_parent_body = m.link_placement_[parent_link] * jd.origin;
    if (isMovable(jd.type)) {
      if (jd.type == JointType::Floating && parent_link != m.rootLink())
        throw ModelError("joint '" + jd.name + "': a floating joint must hang from the root link '" +
                         m.links_[0].name + "', not from '" + jd.parent + "'");
      if (jointVelocitySize(jd.type) > 1 && jd.rotor_inertia != Scalar(0))
        throw ModelError("joint '" + jd.name + "': a rotor inertia applies to one-DoF joints only, not to a " +
                         jointTypeName(jd.type) + " joint");
      m.joint_body_.push_back(BodyIndex(m.dof()));
      m.joint_q_index_.push_back(m.nq_);
      ++m.movable_joint_count_;
      addBodiesOfJoint(m, jd, nj, LinkIndex(nl), parent_body, placement_in_parent_body);
      m.link_body_[nl] = BodyIndex(m.dof() - 1);
    } else {
      m.link_body_[nl] = parent_body;
      m.link_placement_[nl] = placement_in_parent_body;
      m.joint_body_.push_back(BodyIndex());
      m.joint_q_index_.push_back(-1);
    }
    m.joints_.push_back(jd);
  }
  for (LinkIndex nl(0); nl < n_links; ++nl) {
    const BodyIndex b = m.link_body_[nl];
    if (b != kRootBody) m.body_inertia_[b] += m.links_[nl].inertia.transformed(m.link_placement_[nl]);
  }
  // Subtrees: in pre-order the links below l are [l, end(l)).
  m.link_subtree_end_.resize(n_links);
  for (int nl = 0; nl < n_links; ++nl) m.link_subtree_end_[nl] = LinkIndex(nl + 1);
  for (int nl = n_links - 1; nl > 0; --nl) {
    LinkIndex& end = m.link_subtree_end_[m.link_parent_[nl]];
    if (m.link_subtree_end_[nl] > end) end = m.link_subtree_end_[nl];
  }
  std::uint64_t hash = 14695981039346656037ull;
  hash = detail::fingerprintMix(hash, static_cast<std::uint64_t>(n_links));
  hash = detail::fingerprintMix(hash, static_cast<std::uint64_t>(m.dof()));
  for (int b = 0; b < m.dof(); ++b) {
    hash = detail::fingerprintMix(hash, static_cast<std::uint64_t>(m.parent_[b].value() + 1));
    hash = detail::fingerprintMix(hash, static_cast<std::uint64_t>(m.joint_type_[b]));
  }
  m.fingerprint_ = hash;
  return m;
}

// The bodies of one movable joint (model/joint_kind.hpp): one for a one-DoF joint, then one per further
// velocity coordinate, each the child of the one before. Only the first has the joint's placement.
template <typename Scalar>
void ModelBuilder<Scalar>::addBodiesOfJoint(Model<Scalar>& m, const JointDescription<Scalar>& jd, JointIndex joint,
                                            LinkIndex link, BodyIndex parent_body, const Transform<Scalar>& placement) {
  const BodyIndex first(m.dof());
  auto add = [&](JointType one_dof_type, const Vector3<Scalar>& axis, BodyPlacement rule, int q_index) {
    const BodyIndex body(m.dof());
    m.parent_.push_back(body == first ? parent_body : BodyIndex(body.value() - 1));
    m.body_joint_.push_back(joint);
    m.body_link_.push_back(link);
    m.joint_type_.push_back(jd.type);
    m.joint_kind_.push_back(jointKindOf(one_dof_type, axis));
    m.body_placement_.push_back(rule);
    m.body_q_index_.push_back(q_index);
    m.subspace_entry_.push_back(jointKindSubspaceIndex(m.joint_kind_.back()));
    m.joint_axis_.push_back(axis);
    m.motion_subspace_.push_back(jointMotionSubspace(one_dof_type, axis));
    m.tree_placement_.push_back(body == first ? placement : Transform<Scalar>());
    m.body_inertia_.push_back(RigidBodyInertia<Scalar>());
    m.rotor_inertia_.push_back(jd.rotor_inertia);
  };
  const Vector3<Scalar> e[3] = {Vector3<Scalar>::UnitX(), Vector3<Scalar>::UnitY(), Vector3<Scalar>::UnitZ()};
  switch (jd.type) {
    case JointType::Floating:
      for (int k = 0; k < 6; ++k)
        add(k < 3 ? JointType::Prismatic : JointType::Revolute, e[k % 3],
            k == 0 ? BodyPlacement::FreeFlyer : BodyPlacement::SameAsParent, k == 0 ? m.nq_ : -1);
      m.nq_ += 7;
      break;
    case JointType::Spherical:
      for (int k = 0; k < 3; ++k)
        add(JointType::Revolute, e[k], k == 0 ? BodyPlacement::Spherical : BodyPlacement::SameAsParent,
            k == 0 ? m.nq_ : -1);
      m.nq_ += 4;
      break;
    case JointType::Planar: {
      // Two directions spanning the plane: x and y for a normal ±z, else a right-handed pair (u, n × u).
      const Vector3<Scalar>& n = jd.axis;
      Vector3<Scalar> u = e[0], w = e[1];
      if (!(n[0] == Scalar(0) && n[1] == Scalar(0))) {
        using std::abs;
        const int least = abs(n[0]) <= abs(n[1]) ? (abs(n[0]) <= abs(n[2]) ? 0 : 2) : (abs(n[1]) <= abs(n[2]) ? 1 : 2);
        u = n.cross(e[least]).normalized();
        w = n.cross(u);
      }
      add(JointType::Prismatic, u, BodyPlacement::OneDof, m.nq_);
      add(JointType::Prismatic, w, BodyPlacement::OneDof, m.nq_ + 1);
      add(JointType::Revolute, n, BodyPlacement::OneDof, m.nq_ + 2);
      m.nq_ += 3;
      break;
    }
    default:
      add(jd.type, jd.axis, BodyPlacement::OneDof, m.nq_);
      m.nq_ += 1;
  }
}

// A joint that moves only massless links (zero inertia) makes the mass matrix singular at every
// configuration (D = 0 in the articulated sweep). (Non-physical inertias that merely make it
// indefinite somewhere are caught at run time: InputError::IndefiniteMassMatrix.)
template <typename Scalar>
void ModelBuilder<Scalar>::checkEveryJointMovesMass(const Model<Scalar>& m) {
  std::vector<char> moves_inertia(m.dof(), 0);
  for (LinkIndex l(0); l < m.linkCount(); ++l)
    if (m.link_body_[l] != kRootBody && !isMassless(m.links_[l].inertia)) moves_inertia[m.link_body_[l]] = 1;
  for (BodyIndex b(m.dof() - 1); b >= 0; --b)
    if (moves_inertia[b] && m.parent_[b] != kRootBody) moves_inertia[m.parent_[b]] = 1;
  for (BodyIndex b(0); b < m.dof(); ++b)
    if (!moves_inertia[b] && !(m.rotor_inertia_[b] > Scalar(0)))
      throw ModelError("joint '" + m.joint(m.jointOfBody(b)).name +
                       "' moves no mass (everything below it is massless and it has no rotor inertia), "
                       "so the mass matrix would be singular");
}

}  // namespace vereshchagin
