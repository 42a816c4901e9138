// The URDF loader: the only translation unit that includes urdfdom (and its TinyXML).
//
// Steps: (1) TinyXML reads the document once, for a precise XML error, for the text urdfdom must not
// see (a '%': checkNoPercentSign), and for the file order of the robot-level <link> and <joint>
// elements (urdfdom keeps both in std::maps, i.e. sorted by name);
// (2) urdfdom parses the URDF while a console_bridge handler captures its error messages (urdfdom
// reports some defects, e.g. a mass of "inf", only as a log message and still returns a model);
// (3) every urdfdom link and joint becomes a LinkDescription / JointDescription, joints in file order,
// so that ModelBuilder's depth-first pre-order takes children in file order; (4) ModelBuilder
// validates and builds. Every error is a UrdfError "<source>: <message>".

#include "vereshchagin/io/urdf.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "vereshchagin/spatial/rotation.hpp"

namespace vereshchagin {
namespace {

const char* const kStringSource = "<string>";

// ---------------------------------------------------------------------------------------------------
// console_bridge capture

/// Receives urdfdom's console_bridge messages while a parse runs: errors are kept for our exception,
/// everything else goes on to the handler that was installed before (so warnings still show where the
/// user expects them). Allocated once and never freed: console_bridge remembers the previous handler
/// and could hand this pointer back later (restorePreviousOutputHandler), so it must never dangle.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void start() {
    errors_.clear();
    forward_ = console_bridge::getOutputHandler();
    level_before_ = console_bridge::getLogLevel();
    // Errors must reach us even if the user silenced console_bridge (level NONE).
    if (level_before_ > console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
    capturing_ = true;
    console_bridge::useOutputHandler(this);
  }
  void stop() {
    console_bridge::useOutputHandler(forward_);
    console_bridge::setLogLevel(level_before_);
    capturing_ = false;
  }
  const std::vector<std::string>& errors() const { return errors_; }

  void log(const std::string& text, console_bridge::LogLevel level, const char* filename, int line) override {
    if (capturing_ && level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors_.push_back(trimmed(text));
    } else if (forward_ != nullptr && forward_ != this && level >= level_before_) {
      forward_->log(text, level, filename, line);
    }
  }

 private:
  static std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return std::string();
    return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
  }

  std::vector<std::string> errors_;
  console_bridge::OutputHandler* forward_ = nullptr;
  console_bridge::LogLevel level_before_ = console_bridge::CONSOLE_BRIDGE_LOG_WARN;
  bool capturing_ = false;
};

/// The handler is process-global state of console_bridge: parses are serialised here.
std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}
CapturingHandler& capturingHandler() {
  static CapturingHandler* h = new CapturingHandler;  // intentionally never deleted (see above)
  return *h;
}

struct ParseResult {
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;  // urdfdom's error messages (and an exception's text, if any)
};

ParseResult parseWithUrdfdom(const std::string& xml) {
  std::lock_guard<std::mutex> lock(parseMutex());
  CapturingHandler& handler = capturingHandler();
  handler.start();
  ParseResult result;
  try {
    result.model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    result.model.reset();
    handler.stop();
    result.errors = handler.errors();
    result.errors.push_back(e.what());
    return result;
  }
  handler.stop();
  result.errors = handler.errors();
  return result;
}

std::string joined(const std::vector<std::string>& messages) {
  std::string s;
  for (const auto& m : messages) {
    if (m.empty()) continue;
    if (!s.empty()) s += "; ";
    s += m;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------------
// File order of the robot-level elements

struct ElementOrder {
  std::vector<std::string> links;
  std::vector<std::string> joints;
  std::vector<std::pair<std::string, std::string>> joint_links;  ///< per joint: (parent, child) as written
};

/// The <parent link=".."/> or <child link=".."/> of a joint element ("" when absent: urdfdom reports it).
std::string linkOf(const TiXmlElement& joint, const char* role) {
  const TiXmlElement* e = joint.FirstChildElement(role);
  const char* link = e != nullptr ? e->Attribute("link") : nullptr;
  return link != nullptr ? std::string(link) : std::string();
}

/// Joints that close a loop (a joint whose parent is its child, or a cycle of joints) are rejected
/// here, before urdfdom sees them: urdfdom builds its link tree from shared pointers, and a loop of
/// them is never freed (it leaks the whole loop). Other topology errors are the model builder's.
void checkNoLoops(const std::string& source, const ElementOrder& order) {
  std::map<std::string, std::size_t> parent_joint;  // child link -> its first parent joint
  for (std::size_t j = 0; j < order.joints.size(); ++j) {
    const auto& [parent, child] = order.joint_links[j];
    if (!parent.empty() && parent == child)
      throw UrdfError(source, "joint '" + order.joints[j] + "' connects link '" + parent + "' to itself");
    if (child.empty()) continue;
    // (urdfdom leaks the tree when a second parent closes a loop: refused here, with the builder's words)
    const auto [it, first] = parent_joint.emplace(child, j);
    if (!first)
      throw UrdfError(source, "link '" + child + "' has two parent joints, '" + order.joints[it->second] + "' and '" +
                                  order.joints[j] + "'");
  }
  // Walk up from every link; a walk that meets a link of its own path has found a cycle.
  std::map<std::string, int> state;  // 1: on the current path, 2: done (leads to a root)
  for (const auto& start : parent_joint) {
    std::vector<std::string> path;
    std::string link = start.first;
    while (state[link] == 0) {
      state[link] = 1;
      path.push_back(link);
      auto up = parent_joint.find(link);
      if (up == parent_joint.end()) break;
      link = order.joint_links[up->second].first;
      if (state[link] == 1) {
        std::string names;
        std::string l = link;
        do {
          const std::size_t j = parent_joint.at(l);
          names += (names.empty() ? "'" : ", '") + order.joints[j] + "'";
          l = order.joint_links[j].first;
        } while (l != link);
        throw UrdfError(source, "the joints " + names + " form a cycle: no link of it has a path to the root");
      }
    }
    for (const auto& l : path) state[l] = 2;
  }
}

/// urdfdom words some of its error messages by passing the document's own text as the printf format of
/// console_bridge (a malformed number, a material's name), so a '%' there is a format directive: "%n"
/// in a bad number makes it write through a garbage pointer (found by the URDF fuzzer). Refused here,
/// before urdfdom sees the document: any attribute of `e` (and of its descendants, `deep`) except a
/// mesh's or texture's file name, which urdfdom only stores. A number never holds a '%'.
void checkNoPercentSign(const std::string& source, const TiXmlElement& e, bool deep) {
  for (const TiXmlAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::strcmp(a->Name(), "filename") == 0 || std::strchr(a->Value(), '%') == nullptr) continue;
    throw UrdfError(source, "line " + std::to_string(e.Row()) + ": <" + e.ValueStr() + "> " + a->Name() + "=\"" +
                                a->Value() + "\": a '%' is not allowed here (urdfdom would read it as a printf directive)");
  }
  if (!deep) return;
  for (const TiXmlElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
    checkNoPercentSign(source, *c, true);
}

/// Parses the document with TinyXML (the library urdfdom itself uses): throws on malformed XML with
/// the position of the error and on a '%' where urdfdom would format it, and returns the names of
/// <robot>'s <link> and <joint> children in file order. Nested elements of the same name (e.g.
/// <transmission><joint name=...>) are not robot-level joints and are not listed, exactly as urdfdom
/// ignores them.
ElementOrder scanElementOrder(const std::string& source, const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    std::ostringstream os;
    // TinyXML calls a document without any element "empty", also when it holds other text.
    if (doc.ErrorId() == TiXmlBase::TIXML_ERROR_DOCUMENT_EMPTY && xml.find_first_not_of(" \t\r\n") != std::string::npos)
      throw UrdfError(source, "not an XML document: no element found (is this a URDF file?)");
    os << "XML parse error: " << doc.ErrorDesc();
    if (doc.ErrorRow() > 0) os << " (line " << doc.ErrorRow() << ", column " << doc.ErrorCol() << ")";
    throw UrdfError(source, os.str());
  }
  ElementOrder order;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return order;  // urdfdom reports the missing <robot> element
  checkNoPercentSign(source, *robot, false);
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->ValueStr();
    if (tag == "link" || tag == "joint" || tag == "material") checkNoPercentSign(source, *e, true);
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;  // urdfdom reports it
    if (tag == "link") order.links.emplace_back(name);
    if (tag == "joint") {
      order.joints.emplace_back(name);
      order.joint_links.emplace_back(linkOf(*e, "parent"), linkOf(*e, "child"));
    }
  }
  return order;
}

// ---------------------------------------------------------------------------------------------------
// urdfdom → descriptions

Vector3<double> toVector(const urdf::Vector3& v) { return Vector3<double>(v.x, v.y, v.z); }

/// The rotation urdfdom parsed. urdfdom turns <origin rpy> into a unit quaternion (it keeps nothing
/// else); the matrix of that quaternion is R = Rz(yaw) Ry(pitch) Rx(roll) to rounding, which the tests
/// check against rotationRollPitchYaw. (urdfdom's Rotation::getRPY is not used: near pitch = ±π/2 it
/// snaps the angles, which would change the rotation by up to ~5e-3 rad.)
Matrix3<double> toRotation(const urdf::Rotation& r) { return rotationFromQuaternion(r.w, r.x, r.y, r.z); }

Transform<double> toTransform(const urdf::Pose& p) { return Transform<double>(toRotation(p.rotation), toVector(p.position)); }

RigidBodyInertia<double> toInertia(const urdf::Link& link) {
  if (!link.inertial) return RigidBodyInertia<double>();  // no <inertial>: a massless frame
  const urdf::Inertial& in = *link.inertial;
  Matrix3<double> i_urdf;
  i_urdf << in.ixx, in.ixy, in.ixz,
            in.ixy, in.iyy, in.iyz,
            in.ixz, in.iyz, in.izz;
  // <inertial><origin> places the COM and turns the axes in which <inertia> is written.
  const Matrix3<double> r = toRotation(in.origin.rotation);
  Matrix3<double> i_com = r * i_urdf * r.transpose();
  i_com = (0.5 * (i_com + i_com.transpose())).eval();
  return RigidBodyInertia<double>(in.mass, toVector(in.origin.position), i_com);
}

JointDescription<double> toJointDescription(const std::string& source, const urdf::Joint& j) {
  JointDescription<double> d;
  d.name = j.name;
  d.parent = j.parent_link_name;
  d.child = j.child_link_name;
  switch (j.type) {
    case urdf::Joint::REVOLUTE: d.type = JointType::Revolute; break;
    case urdf::Joint::CONTINUOUS: d.type = JointType::Continuous; break;
    case urdf::Joint::PRISMATIC: d.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED: d.type = JointType::Fixed; break;
    case urdf::Joint::PLANAR: d.type = JointType::Planar; break;
    case urdf::Joint::FLOATING: d.type = JointType::Floating; break;
    default:
      throw UrdfError(source, "unsupported joint type on joint '" + j.name + "'");
  }
  if (j.mimic)
    throw UrdfError(source, "mimic joints are not supported: joint '" + j.name + "' mimics '" + j.mimic->joint_name +
                                "' (give it its own coordinate, or remove the <mimic> element)");
  d.origin = toTransform(j.parent_to_joint_origin_transform);
  // urdfdom already applied the default (1, 0, 0); a planar joint's axis is its plane's normal.
  if (isMovable(d.type)) d.axis = toVector(j.axis);
  if (j.limits) {
    if (d.type == JointType::Revolute || d.type == JointType::Prismatic) {
      d.limits.lower = j.limits->lower;
      d.limits.upper = j.limits->upper;
    }
    if (isMovable(d.type)) {
      d.limits.velocity = j.limits->velocity;
      d.limits.effort = j.limits->effort;
    }
  }
  return d;
}

Model<double> buildModel(const std::string& source, const std::string& xml, const UrdfOptions& options) {
  const ElementOrder order = scanElementOrder(source, xml);
  checkNoLoops(source, order);
  const ParseResult parsed = parseWithUrdfdom(xml);
  if (!parsed.model) {
    const std::string why = joined(parsed.errors);
    throw UrdfError(source, "URDF parse error: " + (why.empty() ? std::string("urdfdom rejected the document") : why));
  }
  if (!parsed.errors.empty())  // urdfdom returned a model but reported defects (it zeroes what it could not read)
    throw UrdfError(source, "URDF error: " + joined(parsed.errors) +
                                " (urdfdom would go on with the unreadable values set to zero)");
  const urdf::ModelInterface& urdf_model = *parsed.model;

  // Links and joints in file order; anything the scan missed (there should be nothing) after them.
  std::vector<std::string> link_names, joint_names;
  std::set<std::string> seen;
  for (const auto& n : order.links)
    if (urdf_model.links_.count(n) && seen.insert("l:" + n).second) link_names.push_back(n);
  for (const auto& kv : urdf_model.links_)
    if (seen.insert("l:" + kv.first).second) link_names.push_back(kv.first);
  for (const auto& n : order.joints)
    if (urdf_model.joints_.count(n) && seen.insert("j:" + n).second) joint_names.push_back(n);
  for (const auto& kv : urdf_model.joints_)
    if (seen.insert("j:" + kv.first).second) joint_names.push_back(kv.first);

  std::vector<JointDescription<double>> joints;
  for (const auto& n : joint_names) joints.push_back(toJointDescription(source, *urdf_model.joints_.at(n)));

  for (const auto& entry : options.rotor_inertia) {
    const std::string& name = entry.first;
    const double d = entry.second;
    auto it = std::find_if(joints.begin(), joints.end(), [&name](const JointDescription<double>& j) { return j.name == name; });
    if (it == joints.end())
      throw UrdfError(source, "rotor inertia given for joint '" + name + "', which is not a joint of this URDF");
    if (!isMovable(it->type))
      throw UrdfError(source, "rotor inertia given for joint '" + name + "', which is fixed (it has no coordinate)");
    if (jointVelocitySize(it->type) > 1)
      throw UrdfError(source, "rotor inertia given for joint '" + name + "', which is " + jointTypeName(it->type) +
                                  " (rotor inertias apply to one-DoF joints)");
    it->rotor_inertia = d;
  }

  ModelBuilder<double> builder;
  for (const auto& n : link_names) builder.addLink(n, toInertia(*urdf_model.links_.at(n)));
  for (const auto& j : joints) builder.addJoint(j);
  try {
    return withRootJoint(builder.build(options.build), options.root_joint, options.build);
  } catch (const UrdfError&) {
    throw;
  } catch (const ModelError& e) {
    throw UrdfError(source, e.what());
  }
}

}  // namespace

Model<double> loadUrdfString(const std::string& xml, const UrdfOptions& options) {
  return buildModel(kStringSource, xml, options);
}

Model<double> loadUrdfFile(const std::string& path, const UrdfOptions& options) {
  // The file system would read the path only up to the NUL, which is another file.
  const std::size_t nul = path.find('\0');
  if (nul != std::string::npos) throw UrdfError(path.substr(0, nul) + "\\0...", "the path contains a NUL character");
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  // A path that cannot be looked at (a directory without permission, a name too long) is not "not found".
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw UrdfError(path, "cannot access the file (" + ec.message() + ")");
  if (!std::filesystem::exists(status)) throw UrdfError(path, "file not found");
  if (std::filesystem::is_directory(status)) throw UrdfError(path, "is a directory, not a URDF file");
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) throw UrdfError(path, std::string("cannot open the file for reading (") + std::strerror(errno) + ")");
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw UrdfError(path, "error while reading the file");
  return buildModel(path, contents.str(), options);
}

}  // namespace vereshchagin
