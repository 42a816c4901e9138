// vereshchagin.Model: loading (the C++ loader's validation and messages), names and indices, chains
// and subtrees, fk, jacobian, rnea, crba, aba, and pickling.
//
// Pickling serialises the model's own description (links with their inertias, joints with their
// origins, axes, limits and rotor inertias, in model order) and rebuilds it with ModelBuilder, as
// withRotorInertias does: no file is needed on the other side (a Dask worker on another machine), and
// the triples the model stores (mass, centre of mass, inertia about it) survive bit for bit.

#include <cmath>

#include "common.hpp"

namespace vereshchagin::python {

namespace {

constexpr int kPickleVersion = 1;

std::string inertiaHint(const std::string& message) {
  return message.find("not physical") == std::string::npos
             ? message
             : message + " (Python: Model.from_urdf(..., allow_nonphysical_inertia=True))";
}

/// A URDF document rather than a path: its first non-blank character is '<'.
bool looksLikeXml(const std::string& s) {
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
    return c == '<';
  }
  return false;
}

/// "fixed", "floating" or "planar".
RootJoint rootJointArg(const std::string& name, const char* field) {
  if (const std::optional<RootJoint> root = rootJointFromName(name)) return *root;
  throwValue(std::string(field) + ": unknown root joint '" + name + "' (expected fixed, floating or planar)");
}

ModelPtr fromUrdf(py::handle source, bool allow_nonphysical_inertia, py::handle rotor_inertia,
                  const std::string& root_joint) {
  UrdfOptions options;
  options.build.require_physical_inertia = !allow_nonphysical_inertia;
  options.root_joint = rootJointArg(root_joint, "root_joint");
  if (!rotor_inertia.is_none()) {
    if (!py::isinstance<py::dict>(rotor_inertia))
      throw py::type_error("rotor_inertia: expected a dict {joint name: inertia}, got " +
                           std::string(Py_TYPE(rotor_inertia.ptr())->tp_name));
    for (const auto& item : rotor_inertia.cast<py::dict>()) {
      const std::string joint = py::str(item.first);
      const double d = numberArg(item.second, "rotor_inertia['" + joint + "']");
      if (!std::isfinite(d)) throwValue("rotor_inertia['" + joint + "']: not a finite number (" + numberText(d) + ")");
      options.rotor_inertia[joint] = d;
    }
  }
  bool is_path = true;
  std::string text;
  if (py::isinstance<py::str>(source)) {
    text = source.cast<std::string>();
    is_path = !looksLikeXml(text);
  } else if (py::hasattr(source, "__fspath__")) {
    text = py::str(py::module_::import("os").attr("fspath")(source));
  } else {
    throw py::type_error("source: expected a URDF path (str or os.PathLike) or a URDF document (str), got " +
                         std::string(Py_TYPE(source.ptr())->tp_name));
  }
  const std::string name = is_path ? text : "<string>";
  try {
    Model<double> model = is_path ? loadUrdfFile(text, options) : loadUrdfString(text, options);
    return std::make_shared<PyModel>(std::move(model), name, options.build.require_physical_inertia);
  } catch (const UrdfError& e) {
    if (is_path && e.message() == "file not found") {  // (a path that cannot be accessed is not that)
      PyErr_SetString(PyExc_FileNotFoundError, e.what());  // "<path>: file not found"
      throw py::error_already_set();
    }
    throwValue(inertiaHint(e.what()));
  } catch (const ModelError& e) {
    throwValue(inertiaHint(name + ": " + e.what()));
  }
}

/// A part of `m` (chain or subtree) that remembers where it came from.
ModelPtr derived(const PyModel& m, Model<double> part, std::string description) {
  auto out = std::make_shared<PyModel>(std::move(part), m.source, m.physical);
  out->description = std::move(description);
  // The links of every model it was cut from, so that a link of the file is "not part of" a part of
  // a part too, not "unknown".
  auto links = m.parent_links ? std::make_shared<std::set<std::string>>(*m.parent_links)
                              : std::make_shared<std::set<std::string>>();
  for (LinkIndex l(0); l < m.model.linkCount(); ++l) links->insert(m.model.linkName(l));
  out->parent_links = std::move(links);
  return out;
}

std::string linkName(const PyModel& m, const std::string& name, const char* field) {
  if (!m.model.hasLink(name)) throwKey(std::string(field) + ": unknown link '" + name + "' (not in " + m.source + ")");
  return name;
}

ModelPtr chain(const PyModel& m, const std::string& root, const std::string& tip) {
  linkName(m, root, "root");
  linkName(m, tip, "tip");
  try {
    return derived(m, extractChain(m.model, root, tip, m.buildOptions()), "the chain '" + root + "' -> '" + tip + "'");
  } catch (const ModelError& e) {
    throwValue(std::string("tip: ") + e.what());
  }
}

ModelPtr subtree(const PyModel& m, const std::string& root) {
  linkName(m, root, "root");
  try {
    return derived(m, extractSubtree(m.model, root, m.buildOptions()), "the tree below '" + root + "'");
  } catch (const ModelError& e) {
    throwValue(std::string("root: ") + e.what());
  }
}

/// The model on another root joint (the task file's "base"): model/root_joint.hpp.
ModelPtr onBase(const PyModel& m, const std::string& base) {
  const RootJoint root = rootJointArg(base, "base");
  if (root == RootJoint::Fixed) return derived(m, m.model, m.description);
  try {
    return derived(m, withRootJoint(m.model, root, m.buildOptions()), m.description + " on a " + base + " base");
  } catch (const ModelError& e) {
    throwValue(std::string("base: ") + e.what());
  }
}

// --- numpy out ------------------------------------------------------------------------------------------

py::array_t<double> toArray(const VectorX<double>& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> toArray(const MatrixX<double>& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  double* out = a.mutable_data();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out[i * m.cols() + j] = m(i, j);
  return a;
}

void writePose(const Transform<double>& x, double* out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = x.rotation()(i, j);
    out[4 * i + 3] = x.translation()[i];
  }
  out[12] = out[13] = out[14] = 0.0;
  out[15] = 1.0;
}

StatusContext contextOf(const PyModel& m) {
  StatusContext c;
  c.model = &m;
  return c;
}

// --- algorithms ---------------------------------------------------------------------------------------------

py::array_t<double> integrateOf(PyModel& m, py::handle q_obj, py::handle v_obj, double dt) {
  const DoubleArray q = vectorArg(q_obj, "q", m.model.nq(), configurationWhat(m.model));
  const DoubleArray v = vectorArg(v_obj, "v", m.model.nv(), velocityWhat(m.model));
  if (!std::isfinite(dt)) throwValue("dt: not a finite number (" + numberText(dt) + ")");
  VectorX<double> out(m.model.nq());
  const Status s = integrate(m.model, mapVector(q), mapVector(v), dt, out);
  StatusContext c = contextOf(m);
  c.q = q.data();
  c.qd = v.data();
  c.names.qd = "v";
  if (!s.ok()) throwStatus(s, c);
  return toArray(out);
}

py::array_t<double> differenceOf(PyModel& m, py::handle q0_obj, py::handle q1_obj) {
  const DoubleArray q0 = vectorArg(q0_obj, "q0", m.model.nq(), configurationWhat(m.model));
  const DoubleArray q1 = vectorArg(q1_obj, "q1", m.model.nq(), configurationWhat(m.model));
  VectorX<double> out(m.model.nv());
  const Status s = difference(m.model, mapVector(q0), mapVector(q1), out);
  if (!s.ok()) {
    // The Status does not say which configuration is wrong: the message names the one that is.
    StatusContext c = contextOf(m);
    const bool first = !detail::checkConfigurationVector(m.model, mapVector(q0)).ok();
    c.q = first ? q0.data() : q1.data();
    c.names.q = first ? "q0" : "q1";
    throwStatus(s, c);
  }
  return toArray(out);
}

py::array_t<double> fk(PyModel& m, py::handle q_obj, py::handle link) {
  const DoubleArray q = vectorArg(q_obj, "q", m.model.nq(), configurationWhat(m.model));
  const Status s = forwardKinematics(m.model, m.ws, mapVector(q));
  StatusContext c = contextOf(m);
  c.q = q.data();
  if (!s.ok()) throwStatus(s, c);
  if (!link.is_none()) {
    py::array_t<double> pose({4, 4});
    writePose(linkPose(m.model, m.ws, resolveLink(m, link, "link")), pose.mutable_data());
    return pose;
  }
  const int links = m.model.linkCount();
  py::array_t<double> poses({links, 4, 4});
  for (LinkIndex l(0); l < links; ++l) writePose(linkPose(m.model, m.ws, l), poses.mutable_data() + 16 * l);
  return poses;
}

py::array_t<double> jacobian(PyModel& m, py::handle q_obj, py::handle link, const std::string& frame) {
  const DoubleArray q = vectorArg(q_obj, "q", m.model.nq(), configurationWhat(m.model));
  const LinkIndex l = resolveLink(m, link, "link");
  const ReferenceFrame f = frameFromName(frame, "frame");
  StatusContext c = contextOf(m);
  c.q = q.data();
  Status s = forwardKinematics(m.model, m.ws, mapVector(q));
  if (!s.ok()) throwStatus(s, c);
  MatrixX<double> j(6, m.model.dof());
  s = linkJacobian(m.model, m.ws, l, f, j);
  if (!s.ok()) throwStatus(s, c);
  return toArray(j);
}

py::array_t<double> rneaOf(PyModel& m, py::handle q_obj, py::handle qd_obj, py::handle qdd_obj, py::handle gravity,
                           py::handle wrenches) {
  const int n = m.model.dof();
  const DoubleArray q = vectorArg(q_obj, "q", m.model.nq(), configurationWhat(m.model));
  const DoubleArray qd = vectorArg(qd_obj, "qd", n, velocityWhat(m.model));
  const DoubleArray qdd = vectorArg(qdd_obj, "qdd", n, velocityWhat(m.model));
  const Vector3<double> g = gravityArg(gravity);
  ResolvedInputs inputs;
  inputs.update(m, py::none(), wrenches);
  VectorX<double> tau(n);
  const Status s = rnea(m.model, m.ws, mapVector(q), mapVector(qd), mapVector(qdd), g, inputs.wrenches(), tau);
  StatusContext c = contextOf(m);
  c.q = q.data();
  c.qd = qd.data();
  c.qdd = qdd.data();
  c.gravity = g;
  if (!s.ok()) throwStatus(s, c);
  return toArray(tau);
}

py::array_t<double> crbaOf(PyModel& m, py::handle q_obj) {
  const int n = m.model.dof();
  const DoubleArray q = vectorArg(q_obj, "q", m.model.nq(), configurationWhat(m.model));
  MatrixX<double> mass(n, n);
  const Status s = crba(m.model, m.ws, mapVector(q), mass);
  StatusContext c = contextOf(m);
  c.q = q.data();
  if (!s.ok()) throwStatus(s, c);
  return toArray(mass);
}

py::array_t<double> abaOf(PyModel& m, py::handle q_obj, py::handle qd_obj, py::handle tau_obj, py::handle gravity,
                          py::handle wrenches) {
  const int n = m.model.dof();
  const DoubleArray q = vectorArg(q_obj, "q", m.model.nq(), configurationWhat(m.model));
  const DoubleArray qd = vectorArg(qd_obj, "qd", n, velocityWhat(m.model));
  const DoubleArray tau = vectorArg(tau_obj, "tau", n, velocityWhat(m.model));
  const Vector3<double> g = gravityArg(gravity);
  ResolvedInputs inputs;
  inputs.update(m, py::none(), wrenches);
  VectorX<double> qdd(n);
  const Status s = aba(m.model, m.ws, mapVector(q), mapVector(qd), mapVector(tau), g, inputs.wrenches(), qdd);
  StatusContext c = contextOf(m);
  c.q = q.data();
  c.qd = qd.data();
  c.tau = tau.data();
  c.gravity = g;
  if (!s.ok()) throwStatus(s, c);
  return toArray(qdd);
}

// --- pickling --------------------------------------------------------------------------------------------

template <typename Matrix>
py::list flat(const Matrix& m) {  // row-major
  py::list out;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.append(m(i, j));
  return out;
}

template <int Rows, int Cols>
Eigen::Matrix<double, Rows, Cols> unflat(py::handle list) {
  const auto values = list.cast<std::vector<double>>();
  if (values.size() != static_cast<std::size_t>(Rows * Cols)) throwValue("Model pickle: wrong array length");
  Eigen::Matrix<double, Rows, Cols> m;
  for (int i = 0; i < Rows; ++i)
    for (int j = 0; j < Cols; ++j) m(i, j) = values[static_cast<std::size_t>(i * Cols + j)];
  return m;
}

py::tuple getState(const PyModel& m) {
  py::list links, joints;
  for (const auto& l : m.model.linkDescriptions())
    links.append(py::make_tuple(l.name, l.inertia.mass(), flat(l.inertia.com()), flat(l.inertia.inertiaAboutCom())));
  for (const auto& j : m.model.jointDescriptions())
    joints.append(py::make_tuple(j.name, jointTypeName(j.type), j.parent, j.child, flat(j.origin.rotation()),
                                 flat(j.origin.translation()), flat(j.axis),
                                 py::make_tuple(j.limits.lower, j.limits.upper, j.limits.velocity, j.limits.effort),
                                 j.rotor_inertia));
  py::object parents = py::none();
  if (m.parent_links) parents = py::cast(std::vector<std::string>(m.parent_links->begin(), m.parent_links->end()));
  return py::make_tuple(kPickleVersion, m.source, m.physical, m.description, parents, links, joints);
}

ModelPtr setState(const py::tuple& t) {
  if (t.size() != 7 || t[0].cast<int>() != kPickleVersion)
    throwValue("Model pickle: not a vereshchagin.Model state of version " + std::to_string(kPickleVersion));
  ModelBuilder<double> builder;
  for (const auto& item : t[5].cast<py::list>()) {
    const auto l = item.cast<py::tuple>();
    builder.addLink(l[0].cast<std::string>(),
                    RigidBodyInertia<double>(l[1].cast<double>(), unflat<3, 1>(l[2]), unflat<3, 3>(l[3])));
  }
  for (const auto& item : t[6].cast<py::list>()) {
    const auto j = item.cast<py::tuple>();
    JointDescription<double> d;
    d.name = j[0].cast<std::string>();
    const std::string type = j[1].cast<std::string>();
    bool known = false;
    for (JointType jt : {JointType::Revolute, JointType::Continuous, JointType::Prismatic, JointType::Fixed,
                         JointType::Floating, JointType::Planar, JointType::Spherical})
      if (type == jointTypeName(jt)) {
        d.type = jt;
        known = true;
      }
    if (!known) throwValue("Model pickle: unknown joint type '" + type + "'");
    d.parent = j[2].cast<std::string>();
    d.child = j[3].cast<std::string>();
    d.origin = Transform<double>(unflat<3, 3>(j[4]), unflat<3, 1>(j[5]));
    d.axis = unflat<3, 1>(j[6]);
    const auto limits = j[7].cast<py::tuple>();
    d.limits.lower = limits[0].cast<double>();
    d.limits.upper = limits[1].cast<double>();
    d.limits.velocity = limits[2].cast<double>();
    d.limits.effort = limits[3].cast<double>();
    d.rotor_inertia = j[8].cast<double>();
    builder.addJoint(d);
  }
  const bool physical = t[2].cast<bool>();
  BuildOptions build;
  build.require_physical_inertia = physical;
  try {
    auto m = std::make_shared<PyModel>(builder.build(build), t[1].cast<std::string>(), physical);
    m->description = t[3].cast<std::string>();
    if (!t[4].is_none()) {
      const auto names = t[4].cast<std::vector<std::string>>();
      m->parent_links = std::make_shared<std::set<std::string>>(names.begin(), names.end());
    }
    return m;
  } catch (const ModelError& e) {
    throwValue(std::string("Model pickle: ") + e.what());
  }
}

}  // namespace

void bindModel(py::module_& m) {
  const py::tuple default_gravity = py::make_tuple(0.0, 0.0, -9.81);
  py::class_<PyModel, ModelPtr>(m, "Model",
                                "A validated robot model (links, joints, bodies). Make one with Model.from_urdf.")
      .def_static("from_urdf", &fromUrdf, py::arg("source"), py::kw_only(), py::arg("allow_nonphysical_inertia") = false,
                  py::arg("rotor_inertia") = py::none(), py::arg("root_joint") = "fixed",
                  "Loads a URDF file (a path) or document (a string starting with '<'), with the C++ loader's "
                  "validation and messages. rotor_inertia: {joint name: armature inertia}. root_joint: 'fixed', "
                  "'floating' (a free-flyer) or 'planar': how the URDF's root link is attached to the world.")
      .def_property_readonly("dof", [](const PyModel& p) { return p.model.dof(); },
                             "number of velocity coordinates (len(qd), len(tau)); len(q) is nq")
      .def_property_readonly("nq", [](const PyModel& p) { return p.model.nq(); }, "len(q) (quaternions included)")
      .def_property_readonly("nv", [](const PyModel& p) { return p.model.nv(); }, "len(qd), len(qdd), len(tau)")
      .def_property_readonly("configuration_names", [](const PyModel& p) { return p.model.configurationNames(); },
                             "the entries of q ('root_joint.qw', ...)")
      .def_property_readonly("movable_joint_names", [](const PyModel& p) { return p.model.movableJointNames(); },
                             "the movable joints, a multi-DoF joint once (the entries of rank_by_joint)")
      .def("neutral_configuration", [](const PyModel& p) { return toArray(neutralConfiguration(p.model)); },
           "q = 0 with every quaternion (1, 0, 0, 0)")
      .def("random_configuration",
           [](const PyModel& p, unsigned seed) {
             std::mt19937 rng(seed);
             return toArray(randomConfiguration(p.model, rng));
           },
           py::arg("seed") = 0u, "a random q (within limits; uniform quaternions), reproducible from the seed")
      .def("integrate", &integrateOf, py::arg("q"), py::arg("v"), py::arg("dt") = 1.0,
           "q moved along the constant velocity v for dt (exact on SE(3) and SO(3); quaternions stay unit)")
      .def("difference", &differenceOf, py::arg("q0"), py::arg("q1"),
           "the velocity that integrate carries from q0 to q1 in unit time")
      .def_property_readonly("link_count", [](const PyModel& p) { return p.model.linkCount(); })
      .def_property_readonly("joint_count", [](const PyModel& p) { return p.model.jointCount(); },
                             "every joint, movable and fixed")
      .def_property_readonly("link_names",
                             [](const PyModel& p) {
                               std::vector<std::string> names;
                               for (LinkIndex l(0); l < p.model.linkCount(); ++l) names.push_back(p.model.linkName(l));
                               return names;
                             },
                             "every link, in model order (the rows of fk and of link_accelerations)")
      .def_property_readonly("joint_names", [](const PyModel& p) { return p.model.jointNames(); },
                             "the movable joints in the order of q")
      .def_property_readonly("root_link", [](const PyModel& p) { return p.model.rootLinkName(); })
      .def_property_readonly("tip_links",
                             [](const PyModel& p) {
                               std::vector<std::string> names;
                               for (LinkIndex l : p.model.tipLinks()) names.push_back(p.model.linkName(l));
                               return names;
                             })
      .def_property_readonly("total_mass", [](const PyModel& p) { return p.model.totalMass(); })
      .def_property_readonly("source", [](const PyModel& p) { return p.source; }, "the URDF path, or '<string>'")
      .def(
          "link_index", [](const PyModel& p, py::handle name) { return resolveLink(p, name, "link").value(); },
          py::arg("name"))
      .def(
          "link_name",
          [](const PyModel& p, py::handle index) { return p.model.linkName(resolveLink(p, index, "link")); },
          py::arg("index"))
      .def(
          "joint_index",
          [](const PyModel& p, const std::string& name) {
            JointIndex j;
            try {
              j = p.model.jointIndex(name);
            } catch (const ModelError&) {
              throwKey("joint: unknown joint '" + name + "' (not in " + p.source + ")");
            }
            const BodyIndex b = p.model.bodyOfJoint(j);
            if (!b.isValid()) throwKey("joint: joint '" + name + "' is fixed (it has no entry in q)");
            // Its entry of q, which on a floating or planar base is not its entry of qd (the body).
            return p.model.configurationIndexOfJoint(j);
          },
          py::arg("name"), "the (first) entry of q that a movable joint moves")
      .def("chain", &chain, py::arg("root"), py::arg("tip"),
           "The chain root -> tip as a new model (the task file's root and tip).")
      .def("on_base", &onBase, py::arg("base"),
           "The model with its root link attached to the world by 'fixed', 'floating' or 'planar' (the task "
           "file's base key): a new link 'world' and joint 'root_joint'.")
      .def("subtree", &subtree, py::arg("root"), "Everything below root as a new model (the task file's root alone).")
      .def("fk", &fk, py::arg("q"), py::arg("link") = py::none(),
           "Pose of a link in the root frame (4 x 4), or of every link ((link_count, 4, 4), model order).")
      .def("jacobian", &jacobian, py::arg("q"), py::arg("link"), py::arg("frame"),
           "The 6 x dof geometric Jacobian of a link in frame 'base', 'link' or 'base_aligned' ([linear; angular]).")
      .def("rnea", &rneaOf, py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("gravity") = default_gravity,
           py::arg("wrenches") = py::none(), "Inverse dynamics: the joint torques that realise qdd.")
      .def("crba", &crbaOf, py::arg("q"), "The joint-space mass matrix M(q), rotor inertias included.")
      .def("aba", &abaOf, py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("gravity") = default_gravity,
           py::arg("wrenches") = py::none(), "Forward dynamics: qdd for the torques tau.")
      .def("__repr__",
           [](const PyModel& p) {
             return "<vereshchagin.Model " + p.source + (p.description.empty() ? "" : ", " + p.description) + ": " +
                    std::to_string(p.model.dof()) + " dof, " + std::to_string(p.model.linkCount()) + " links>";
           })
      .def(py::pickle(&getState, &setState));
}

}  // namespace vereshchagin::python
