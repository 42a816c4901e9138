// Reading task files and writing result files (docs/task-format.md).
//
// The task is parsed with a SAX handler that builds the document itself, so that it can reject what
// a DOM parse would accept silently or report without naming the field: a key given twice (the last
// one would win) and a number too large for a double (nlohmann says "number overflow" but not
// where). Everything else is checked on the document, field by field, with the field's path in every
// message.

#include "task_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_error.hpp"
#include "text_util.hpp"

namespace vereshchagin::cli {

namespace {

using Json = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Parsing

/// A token for a message: at most 40 characters.
std::string shorten(const std::string& token) { return token.size() <= 40 ? token : token.substr(0, 37) + "..."; }

/// Builds the document like nlohmann's DOM parser while tracking the path of the value being read.
class CheckedSax {
 public:
  explicit CheckedSax(Json& root) : root_(root) {}

  bool null() { return value(Json(nullptr)); }
  bool boolean(bool v) { return value(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return value(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(Json(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t& text) {
    if (!std::isfinite(v)) return fail(path(), "not a finite number (" + shorten(text) + ")");
    return value(Json(v));
  }
  bool string(Json::string_t& v) { return value(Json(v)); }
  bool binary(Json::binary_t& /*v*/) { return fail(path(), "unexpected binary value"); }
  bool start_object(std::size_t /*elements*/) { return open(Json::object(), false); }
  bool key(Json::string_t& k) {
    Level& top = levels_.back();
    top.key = k;
    if (!top.keys.insert(k).second) return fail(path(), "given twice (a key may appear only once)");
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t /*elements*/) { return open(Json::array(), true); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t /*position*/, const std::string& token, const nlohmann::detail::exception& ex) {
    if (ex.id == 406) return fail(path(), "not a finite number (" + shorten(token) + ")");  // number overflow
    std::string what = ex.what();
    if (const std::size_t at = what.find("parse error "); at != std::string::npos) {
      what = what.substr(at + 12);  // "at line L, column C: <explanation>"
    } else if (const std::size_t bracket = what.find("] "); bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    return fail("", "invalid JSON " + what);
  }

  /// After a failed parse: the field ("" for syntax errors) and what is wrong.
  const std::string& errorField() const { return error_field_; }
  const std::string& errorMessage() const { return error_message_; }

 private:
  struct Level {
    Json* container;
    bool array;
    std::string key;             // objects: the key being read
    std::set<std::string> keys;  // objects: the keys seen so far
  };

  bool fail(const std::string& field, const std::string& message) {
    error_field_ = field;
    error_message_ = message;
    return false;
  }
  // Pointers to open containers stay valid: a container only grows while it is the innermost one.
  Json* insert(Json&& v) {
    if (levels_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Level& top = levels_.back();
    if (top.array) {
      top.container->push_back(std::move(v));
      return &top.container->back();
    }
    Json& slot = (*top.container)[top.key];
    slot = std::move(v);
    return &slot;
  }
  bool value(Json&& v) {
    insert(std::move(v));
    return true;
  }
  bool open(Json&& container, bool array) {
    Json* c = insert(std::move(container));
    levels_.push_back(Level{c, array, std::string(), {}});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return true;
  }
  // The path of the value being read, e.g. "constraints[0].directions[2]".
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const Level& l = levels_[i];
      if (l.array) {
        const bool innermost = i + 1 == levels_.size();  // its element is not inserted yet
        p += "[" + std::to_string(l.container->size() - (innermost ? 0 : 1)) + "]";
      } else {
        p += (p.empty() ? "" : ".") + l.key;
      }
    }
    return p;
  }

  Json& root_;
  std::vector<Level> levels_;
  std::string error_field_, error_message_;
};

// ---------------------------------------------------------------------------------------------
// Checking

std::string typeName(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return v.empty() ? "an empty array" : "an array of " + std::to_string(v.size());
    case Json::value_t::object: return "an object";
    default: return "an unexpected value";
  }
}

std::string member(const std::string& parent, const std::string& key) { return parent.empty() ? key : parent + "." + key; }
std::string element(const std::string& parent, std::size_t index) { return parent + "[" + std::to_string(index) + "]"; }

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& text) const { failInput(source_, field, text); }

  /// Every key is one of `allowed` or starts with '_' (a comment).
  void onlyKnownKeys(const Json& object, const std::string& field, std::initializer_list<const char*> allowed) const {
    for (const auto& item : object.items()) {
      const std::string& key = item.key();
      if (!key.empty() && key[0] == '_') continue;
      bool known = false;
      std::string list, suggestion;
      for (const char* a : allowed) {
        known = known || key == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
        if (suggestion.empty() && editDistance(key, a) <= 2) suggestion = a;
      }
      if (known) continue;
      fail(member(field, key.empty() ? "\"\"" : key), "unknown field" + (suggestion.empty() ? std::string() : " (did you mean '" + suggestion + "'?)") +
                                   "; expected one of " + list + " (keys starting with '_' are comments)");
    }
  }
  const Json* optional(const Json& object, const char* key) const {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  const Json& required(const Json& object, const std::string& field, const char* key, const std::string& why = "") const {
    const Json* v = optional(object, key);
    if (v == nullptr) fail(field, std::string("missing field '") + key + "'" + (why.empty() ? "" : " (" + why + ")"));
    return *v;
  }
  const Json& object(const Json& v, const std::string& field, const std::string& what) const {
    if (!v.is_object()) fail(field, "expected an object (" + what + "), got " + typeName(v));
    return v;
  }
  std::string string(const Json& v, const std::string& field, const std::string& what) const {
    if (!v.is_string()) fail(field, "expected a string (" + what + "), got " + typeName(v));
    return v.get<std::string>();
  }
  double number(const Json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "expected a number, got " + typeName(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(field, "not a finite number");
    return x;
  }
  /// An array of numbers; `count` < 0: any length.
  std::vector<double> numbers(const Json& v, const std::string& field, int count, const std::string& what = "") const {
    const std::string expected = count < 0 ? "an array of numbers" : "an array of " + cli::count(count, "number");
    if (!v.is_array()) fail(field, "expected " + expected + (what.empty() ? "" : " (" + what + ")") + ", got " + typeName(v));
    if (count >= 0 && v.size() != static_cast<std::size_t>(count))
      fail(field, "expected " + cli::count(count, "number") + ", got " + std::to_string(v.size()) +
                      (what.empty() ? "" : " (" + what + ")"));
    std::vector<double> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], element(field, i)));
    return out;
  }
  ReferenceFrame frame(const Json& v, const std::string& field) const {
    const std::string name = string(v, field, "a frame: base, link or base_aligned");
    for (ReferenceFrame f : {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned})
      if (name == referenceFrameName(f)) return f;
    fail(field, "unknown frame '" + name + "' (expected base, link or base_aligned)");
  }

 private:
  std::string source_;
};

const char* const kNoDefaultFrame = "every spatial vector names its frame: base, link or base_aligned";

Vector6<double> toVector6(const std::vector<double>& v) { return Eigen::Map<const Vector6<double>>(v.data()); }

TaskWrench readWrench(const Checker& c, const Json& v, const std::string& field) {
  c.object(v, field, "a wrench: link, frame, wrench");
  c.onlyKnownKeys(v, field, {"link", "frame", "wrench"});
  TaskWrench w;
  w.link = c.string(c.required(v, field, "link"), member(field, "link"), "a link name");
  w.frame = c.frame(c.required(v, field, "frame", kNoDefaultFrame), member(field, "frame"));
  w.wrench = toVector6(c.numbers(c.required(v, field, "wrench"), member(field, "wrench"), 6, "[fx, fy, fz, nx, ny, nz]"));
  return w;
}

TaskConstraint readConstraint(const Checker& c, const Json& v, const std::string& field) {
  c.object(v, field, "a constraint: link, frame, directions, acceleration_energy, acceleration");
  c.onlyKnownKeys(v, field, {"link", "frame", "directions", "acceleration_energy", "acceleration"});
  TaskConstraint s;
  s.link = c.string(c.required(v, field, "link"), member(field, "link"), "a link name");
  s.frame = c.frame(c.required(v, field, "frame", kNoDefaultFrame), member(field, "frame"));
  const std::string dir_field = member(field, "directions");
  const Json& dirs = c.required(v, field, "directions");
  if (!dirs.is_array()) c.fail(dir_field, "expected an array of directions (6-number columns of A), got " + typeName(dirs));
  if (dirs.empty()) c.fail(dir_field, "expected at least one direction (a constraint needs one row or more), got none");
  s.directions.setZero(6, static_cast<Eigen::Index>(dirs.size()));
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const std::string col_field = element(dir_field, k);
    s.directions.col(static_cast<Eigen::Index>(k)) = toVector6(c.numbers(dirs[k], col_field, 6, "[fx, fy, fz, nx, ny, nz]"));
    if (s.directions.col(static_cast<Eigen::Index>(k)).isZero(0.0))
      c.fail(col_field, "zero direction (a constraint direction must be a non-zero unit force)");
  }
  const std::vector<double> b = c.numbers(c.required(v, field, "acceleration_energy"), member(field, "acceleration_energy"),
                                          static_cast<int>(dirs.size()), "one per direction");
  s.acceleration_energy = Eigen::Map<const VectorX<double>>(b.data(), static_cast<Eigen::Index>(b.size()));
  if (const Json* kind = c.optional(v, "acceleration")) {
    const std::string name = c.string(*kind, member(field, "acceleration"), "spatial or classical");
    if (name == "spatial") {
      s.kind = AccelerationKind::Spatial;
    } else if (name == "classical") {
      s.kind = AccelerationKind::Classical;
    } else {
      c.fail(member(field, "acceleration"), "unknown acceleration '" + name + "' (expected spatial or classical)");
    }
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Writing

Json array(const VectorX<double>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i] == 0.0 ? 0.0 : v[i]);  // -0 as 0
  return a;
}

/// Like dump(2), but arrays of numbers and strings on one line: "[0.0, 1.5, -2.0]".
void writePretty(const Json& v, std::string& out, int indent) {
  auto scalar = [](const Json& x) { return x.dump(-1, ' ', false, Json::error_handler_t::replace); };
  const std::string inner(static_cast<std::size_t>(indent + 2), ' '), outer(static_cast<std::size_t>(indent), ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    std::size_t k = 0;
    for (const auto& item : v.items()) {
      out += inner + scalar(Json(item.key())) + ": ";
      writePretty(item.value(), out, indent + 2);
      out += ++k < v.size() ? ",\n" : "\n";
    }
    out += outer + "}";
  } else if (v.is_array() && !v.empty()) {
    bool flat = true;
    for (const auto& e : v) flat = flat && !e.is_structured();
    if (flat) {
      out += "[";
      for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + scalar(v[k]);
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t k = 0; k < v.size(); ++k) {
      out += inner;
      writePretty(v[k], out, indent + 2);
      out += k + 1 < v.size() ? ",\n" : "\n";
    }
    out += outer + "]";
  } else {
    out += scalar(v);
  }
}
Json array(const Vector6<double>& v) { return array(VectorX<double>(v)); }

}  // namespace

Task parseTask(const std::string& text, const std::string& source) {
  Json doc;
  CheckedSax sax(doc);
  if (!Json::sax_parse(text, &sax, Json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false))
    failInput(source, sax.errorField(), sax.errorMessage());

  const Checker c(source);
  Task task;
  task.source = source;
  if (!doc.is_object()) c.fail("", "expected a JSON object (the task) at the top level, got " + typeName(doc));
  c.onlyKnownKeys(doc, "",
                  {"root", "tip", "base", "gravity", "q", "qd", "tau", "rotor_inertia", "external_wrenches", "constraints", "policy"});
  if (const Json* v = c.optional(doc, "root")) task.root = c.string(*v, "root", "a link name");
  if (const Json* v = c.optional(doc, "tip")) task.tip = c.string(*v, "tip", "a link name");
  if (const Json* v = c.optional(doc, "base")) {
    const std::string name = c.string(*v, "base", "fixed, floating or planar");
    task.base = rootJointFromName(name);
    if (!task.base) c.fail("base", "unknown base '" + name + "' (expected fixed, floating or planar)");
  }
  if (const Json* v = c.optional(doc, "gravity")) {
    const std::vector<double> g = c.numbers(*v, "gravity", 3, "[gx, gy, gz] in the root frame");
    task.gravity = Vector3<double>(g[0], g[1], g[2]);
  }
  if (const Json* v = c.optional(doc, "q")) task.q = c.numbers(*v, "q", -1);
  if (const Json* v = c.optional(doc, "qd")) task.qd = c.numbers(*v, "qd", -1);
  if (const Json* v = c.optional(doc, "tau")) task.tau = c.numbers(*v, "tau", -1);
  if (const Json* v = c.optional(doc, "rotor_inertia")) {
    task.rotor_inertia = c.numbers(*v, "rotor_inertia", -1);
    for (std::size_t i = 0; i < task.rotor_inertia->size(); ++i)
      if ((*task.rotor_inertia)[i] < 0.0) c.fail(element("rotor_inertia", i), "a rotor inertia must not be negative");
  }
  if (const Json* v = c.optional(doc, "external_wrenches")) {
    if (!v->is_array()) c.fail("external_wrenches", "expected an array of wrenches, got " + typeName(*v));
    for (std::size_t k = 0; k < v->size(); ++k)
      task.external_wrenches.push_back(readWrench(c, (*v)[k], element("external_wrenches", k)));
  }
  if (const Json* v = c.optional(doc, "constraints")) {
    if (!v->is_array()) c.fail("constraints", "expected an array of constraints, got " + typeName(*v));
    for (std::size_t k = 0; k < v->size(); ++k)
      task.constraints.push_back(readConstraint(c, (*v)[k], element("constraints", k)));
  }
  if (const Json* v = c.optional(doc, "policy")) {
    const std::string name = c.string(*v, "policy", "svd, ldlt or rrqr");
    task.policy = policyKindFromName(name);
    if (!task.policy) c.fail("policy", "unknown policy '" + name + "' (expected svd, ldlt or rrqr)");
  }
  return task;
}

Task readTaskFile(const std::string& path) {
  if (path == "-") {
    std::ostringstream text;
    text << std::cin.rdbuf();
    return parseTask(text.str(), "<stdin>");
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) failInput(path, "", "is a directory, not a task file");
  std::ifstream in(path, std::ios::binary);
  if (!in) failInput(path, "", std::string("cannot open the task file (") + std::strerror(errno) + ")");
  std::string text;
  try {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {
    failInput(path, "", std::string("cannot read the task file (") + e.what() + ")");
  }
  if (in.bad()) failInput(path, "", "cannot read the task file");
  return parseTask(text, path);
}

std::string resultToJson(const SolveResult& r) {
  Json j;
  j["joints"] = r.joints;
  j["policy"] = r.policy;
  j["qdd"] = array(r.qdd);
  j["tau_constraint"] = array(r.tau_constraint);
  j["tau_command"] = array(r.tau_command);
  j["nu"] = array(r.nu);
  Json wrenches = Json::array();
  for (const auto& w : r.constraint_wrenches)
    wrenches.push_back(Json{{"link", w.link}, {"frame", w.frame}, {"wrench", array(w.wrench)}});
  j["constraint_wrenches"] = std::move(wrenches);
  // Appended to the ordered map's storage directly: its operator[] searches the keys linearly, which
  // is quadratic in the number of links (link names are unique, so nothing is lost).
  Json accelerations = Json::object();
  auto& entries = accelerations.get_ref<Json::object_t&>();
  entries.reserve(r.link_accelerations.size());
  for (const auto& [link, a] : r.link_accelerations) entries.emplace_back(link, array(a));
  j["link_accelerations"] = std::move(accelerations);

  const SolveResult::Singularity& s = r.singularity;
  Json sing;
  sing["constraints"] = s.constraints;
  sing["rank"] = s.rank;
  sing["status"] = s.status;
  sing["singular_values"] = array(s.singular_values);
  sing["condition_number"] = s.condition_number;
  Json combinations = Json::array();
  for (Eigen::Index k = 0; k < s.lost_combinations.cols(); ++k)
    combinations.push_back(array(VectorX<double>(s.lost_combinations.col(k))));
  sing["lost_combinations"] = std::move(combinations);
  Json lost = Json::array();
  for (const auto& d : s.lost_directions)
    lost.push_back(Json{{"direction", d.direction},
                        {"constraint", d.constraint},
                        {"link", d.link},
                        {"frame", d.frame},
                        {"wrench", array(d.wrench)},
                        {"in_words", d.in_words}});
  sing["lost_directions"] = std::move(lost);
  sing["unmet"] = array(s.unmet);
  sing["rank_by_joint"] = s.rank_by_joint;
  // Extensions (not in task-format.md's list; nothing above is renamed).
  sing["singular_values_source"] = s.singular_values_from_policy ? "policy" : "recomputed";
  sing["inverse_effective_masses"] = array(s.inverse_effective_masses);
  Json words = Json::array();
  for (const auto& w : s.lost_in_words) {
    Json basis = Json::array();
    for (Eigen::Index k = 0; k < w.basis.cols(); ++k) basis.push_back(array(Vector6<double>(w.basis.col(k))));
    words.push_back(Json{{"constraint", w.constraint}, {"link", w.link}, {"frame", w.frame}, {"lost", w.words},
                         {"axis_aligned", w.axis_aligned}, {"basis", std::move(basis)}});
  }
  sing["lost_in_words"] = std::move(words);
  sing["thresholds"] = Json{{"lost", s.threshold_lost}, {"near_singular", s.threshold_near_singular}};
  j["singularity"] = std::move(sing);
  // Extensions, only for a model with multi-DoF joints or a moving base: fixed-base results keep
  // exactly their fields.
  if (r.base != "fixed" || r.movable_joints.size() != r.joints.size() || r.configuration_names != r.joints) {
    j["base"] = r.base;
    j["configuration"] = r.configuration_names;
    j["movable_joints"] = r.movable_joints;
  }
  std::string out;
  writePretty(j, out, 0);
  return out + "\n";
}

}  // namespace vereshchagin::cli
